#pragma once
// The plane and its frames (CONVENTIONS.md, SAE J670), written once for every module: the vector
// type, the rotation Rot(ψ) between a vehicle frame B and the earth frame W, the planar cross
// products, the unset marker and standard gravity. Header-only and allocation-free: the
// trajectory's right-hand side and the impulse solve use it.
//
// Frames and signs. Earth frame W: X, Y horizontal, Z down. Vehicle frame B: origin at the CG, x
// forward, y right, z down. An angle ψ (a heading, a steer angle, a mounting yaw) turns from x
// towards y, clockwise seen from above, and
//   Rot(ψ) = [[cos ψ, −sin ψ], [sin ψ, cos ψ]]
// takes the components of a vector in the turned frame to the components in the frame it was
// turned from: v_W = Rot(ψ)·v_B for a vehicle with heading ψ (Box2D's b2Rot is the same matrix).
#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace crashfit::geom {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// The value of a field that has no default and must be given. It is NaN, so a field left unset is
// refused as non-finite rather than silently taken as some number.
inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

// Neither NaN nor ±inf, in every component: how inputs and results are checked.
inline bool finite(double x) { return std::isfinite(x); }
inline bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
inline bool finite(const Mat2& m) { return m.allFinite(); }

// Standard gravity, 9.80665 m/s² exactly (CGPM 1901): turns a weight into a mass and gives the
// static wheel loads.
inline constexpr double kStandardGravity_mps2 = 9.80665;

// cos ψ and sin ψ of a rotation by ψ (Box2D's b2Rot), computed once and applied to many vectors.
struct Rot {
  double c = 1.0;
  double s = 0.0;
};
inline Rot rot(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

// Rot(ψ)·v = (c·v_x − s·v_y, s·v_x + c·v_y).
inline Vec2 rotate(const Rot& r, const Vec2& v) { return Vec2(r.c * v.x() - r.s * v.y(), r.s * v.x() + r.c * v.y()); }
// Rot(ψ)ᵀ·v = (c·v_x + s·v_y, −s·v_x + c·v_y), the inverse rotation.
inline Vec2 unrotate(const Rot& r, const Vec2& v) { return Vec2(r.c * v.x() + r.s * v.y(), -r.s * v.x() + r.c * v.y()); }

// The components in W of a vector given in B, for a vehicle with heading ψ: v_W = Rot(ψ)·v_B.
inline Vec2 to_W(double heading_rad, const Vec2& v_B) { return rotate(rot(heading_rad), v_B); }
// The components in B of a vector given in W: v_B = Rot(ψ)ᵀ·v_W.
inline Vec2 to_B(double heading_rad, const Vec2& v_W) { return unrotate(rot(heading_rad), v_W); }
// A point of the vehicle frame placed in W: x_W = Rot(ψ)·p_B + r_W, r_W the CG position.
inline Vec2 point_to_W(const Vec2& p_B, const Vec2& r_W, double heading_rad) { return to_W(heading_rad, p_B) + r_W; }

// The unit vector at an angle from x towards y: (cos ψ, sin ψ) = Rot(ψ)·x̂.
inline Vec2 direction(double angle_rad) { return Vec2(std::cos(angle_rad), std::sin(angle_rad)); }

// Planar cross product, z component (z down): a × b = a_x·b_y − a_y·b_x (the paper's eq. 66).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// ω × r for a yaw rate ω about z: ω·(−r_y, r_x) (the paper's eq. 63).
inline Vec2 omega_cross(double omega, const Vec2& r) { return omega * Vec2(-r.y(), r.x()); }

}  // namespace crashfit::geom

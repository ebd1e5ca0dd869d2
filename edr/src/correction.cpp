// The paper's closed-form correction of an off-axis EDR Δv to the CG (Scurlock, Rich & Poe,
// "Corrections to Off-Axis Δv Measurements from Event Data Recorders"). Equation numbers below
// are the paper's. Everything is SI and in the vehicle frames of CONVENTIONS.md (x forward,
// y right, z down; a × b = a_x·b_y − a_y·b_x; ω × r = ω·(−r_y, r_x)).
//
// correct() does no heap allocation: only fixed-size Eigen types and std::optional.
#include "edr/correction.h"

#include <cmath>
#include <limits>

namespace crashfit::edr {
namespace {

using geom::cross;  // eq. (66)

bool normal_positive(double x) { return x >= std::numeric_limits<double>::min() && x <= std::numeric_limits<double>::max(); }

// Euclidean length from the sum of squares sq = |v|². The square root of sq is exact enough
// wherever sq is a normal number (lengths from 1e-154 to 1e154); only outside that range does it
// underflow or overflow, and there std::hypot's scaling is used. std::hypot everywhere cost 3 of
// every 10 ns of a correction.
double length(const Vec2& v, double sq) { return normal_positive(sq) ? std::sqrt(sq) : std::hypot(v.x(), v.y()); }
double length(const Vec2& v) { return length(v, v.squaredNorm()); }

using geom::finite;

// A unit vector along v, or nullopt when v has no direction (zero or not finite).
std::optional<Vec2> unit(const Vec2& v) {
  const double n = length(v);
  if (!(n > 0.0) || !finite(n)) return std::nullopt;
  return Vec2(v / n);
}

// k² = I/m, the radius of gyration squared (text after eq. 61).
double k_squared(const BodyParams& b) { return b.yaw_inertia_kgm2 / b.mass_kg; }

bool valid_body(const BodyParams& b) {
  return finite(b.mass_kg) && b.mass_kg > 0.0 && finite(b.yaw_inertia_kgm2) && b.yaw_inertia_kgm2 > 0.0 &&
         finite(b.r_P_m) && finite(k_squared(b)) && k_squared(b) > 0.0;
}

// eqs. (86) and (92) for one body: the signed lever arm h = (r_P × Δv)/|Δv| and γ = k²/(k² + h²),
// with 1/γ = 1 + h²/k² beside it (the factor eqs. 101 and 103 use). With s = |Δv|² and
// q = (r_P × Δv)²/k², h²/k² = q/s, so γ = s/(s + q) and 1/γ = 1 + q/s: the three divisions are
// independent and none waits for |Δv|'s square root but h's. Where s is not a normal number h is
// formed first (and is 0 for a zero Δv).
struct LeverArm {
  double h = 0;
  double gamma = 1;
  double inv_gamma = 1;
};
[[gnu::always_inline]] inline LeverArm lever_arm(double rP_cross_dv, double dv_sq, double dv_mag, double inv_k_sq) {
  if (normal_positive(dv_sq)) {
    const double q = rP_cross_dv * rP_cross_dv * inv_k_sq;
    return {rP_cross_dv / dv_mag, dv_sq / (dv_sq + q), 1.0 + q / dv_sq};
  }
  const double h = dv_mag > 0.0 ? rP_cross_dv / dv_mag : 0.0;
  const double inv_gamma = 1.0 + h * h * inv_k_sq;
  return {h, 1.0 / inv_gamma, inv_gamma};
}

// eq. (67): Δω = (r_P × Δv_CG)/k².
double delta_omega(const Vec2& dv_cg, const Vec2& r_P, double k_sq) { return cross(r_P, dv_cg) / k_sq; }

// eqs. (71) and (74) with 1/k² given: R = [[a, b], [c, d]] with
//   a = 1 + r_Py·r_Ay/k², b = −r_Px·r_Ay/k², c = −r_Py·r_Ax/k², d = 1 + r_Px·r_Ax/k².
Mat2 reading_matrix_inv_k_sq(const Vec2& r_P_m, const Vec2& r_BA_m, double inv_k_sq) {
  Mat2 R;
  R << 1.0 + r_P_m.y() * r_BA_m.y() * inv_k_sq, -r_P_m.x() * r_BA_m.y() * inv_k_sq,  //
      -r_P_m.y() * r_BA_m.x() * inv_k_sq, 1.0 + r_P_m.x() * r_BA_m.x() * inv_k_sq;
  return R;
}

bool corrected_finite(const Corrected& c) {
  return finite(c.dv_1_mps) && finite(c.dv_1_mag_mps) && finite(c.domega_1_radps) && finite(c.pdof_1_rad) &&
         finite(c.lever_arm_1_m) && finite(c.gamma_1) && finite(c.dv_2_in_1_mps) && finite(c.dv_2_mps) &&
         finite(c.dv_2_mag_mps) && finite(c.domega_2_radps) && finite(c.pdof_2_rad) && finite(c.lever_arm_2_m) &&
         finite(c.gamma_2) && finite(c.closing_speed_pdof_mps) && finite(c.closing_speed_pdof_one_dv_mps) &&
         finite(c.sensitivity);
}

}  // namespace

// singular_det_R = 0.01: a reading error is amplified by up to ~1/|R| (eqs. 124-125), i.e. more
// than ~100x; warn_det_R = 0.25: more than ~4x.
CorrectionDef correction_defaults() { return CorrectionDef{}; }

Mat2 reading_matrix(const Vec2& r_P_m, const Vec2& r_BA_m, double k_sq_m2) {
  return reading_matrix_inv_k_sq(r_P_m, r_BA_m, 1.0 / k_sq_m2);
}

CorrectionResult correct(const CorrectionInput& in, const CorrectionDef& def) {
  return correct(in, def, geom::rot(in.heading_2_in_1_rad), PdofAngles::Compute);
}

// eqs. (67)-(105) for one EDR: R (71), |R| (79), Δv_CG = R⁻¹·Δv_A (78, 81-82), Δω1 (67),
// PDOF (83-84), lever arm (86, signed), γ (92), vehicle 2 from momentum (102) rotated into its
// own frame (Appendix 2), the closing-velocity component along the PDOF (101 and 103-105) and the
// error amplification of an additive reading offset (124-125).
//
// Cost: no division waits for more than one other. 1/k² = m/I and 1/|R| = I/(I + m·r_P·r_A) come
// straight from the inputs (beside the k² = I/m that the validity check and the R0-line distance
// use, and m1/m2 and 1/(1 + ε)); Δv_CG is then multiplications, and each body's h, γ and 1/γ are
// three independent divisions (lever_arm). The only transcendental functions are two square roots
// (|r_P|, |Δv1|) and, when asked, the two atan2 of the PDOF angles; vehicle 2's cosine and sine
// come from the caller.
CorrectionResult correct(const CorrectionInput& in, const CorrectionDef& def, const geom::Rot& rot_2_in_1,
                         PdofAngles angles) {
  CorrectionResult out;
  if (!valid_body(in.body_1) || !valid_body(in.body_2) || !finite(in.heading_2_in_1_rad) ||
      !finite(in.restitution) || in.restitution < 0.0 || in.restitution > 1.0 || !finite(in.r_BA_m) ||
      !finite(in.dv_1A_mps)) {
    out.status = CorrectionStatus::InvalidInput;
    return out;
  }

  const Vec2& r_P = in.body_1.r_P_m;
  const Vec2& r_A = in.r_BA_m;
  const double m1 = in.body_1.mass_kg, m2 = in.body_2.mass_kg;
  const double I1 = in.body_1.yaw_inertia_kgm2;
  const double k1_sq = k_squared(in.body_1);
  const double inv_k1_sq = m1 / I1;  // 1/k² = m/I, not 1/(I/m): one division less on the path

  out.R = reading_matrix_inv_k_sq(r_P, r_A, inv_k1_sq);  // eq. (71)
  // eq. (79): |R| = ad − bc = 1 + (r_P·r_A)/k². The second form is the same number without the
  // cancellation of ad − bc near the R0 line.
  const double rP_dot_rA = r_P.dot(r_A);
  out.det_R = 1.0 + rP_dot_rA * inv_k1_sq;
  // Distance of A from the R0 line r_P·r_A = −k² (eq. 106): |r_P·r_A + k²|/|r_P|.
  const double r_P_len = length(r_P);
  out.has_r0_line = r_P_len > 0.0;
  out.distance_to_r0_line_m = out.has_r0_line ? std::abs(rP_dot_rA + k1_sq) / r_P_len : 0.0;
  if (!finite(out.R) || !finite(out.det_R) || !finite(out.distance_to_r0_line_m)) {
    out = CorrectionResult{};
    out.status = CorrectionStatus::InvalidInput;
    return out;
  }

  const double abs_det = std::abs(out.det_R);
  if (abs_det <= def.singular_det_R || abs_det == 0.0) {
    out.status = CorrectionStatus::Singular;
    return out;
  }

  const double a = out.R(0, 0), b = out.R(0, 1), c = out.R(1, 0), d = out.R(1, 1);
  // eq. (78): R⁻¹ = (1/|R|)·[[d, −b], [−c, a]]; eqs. (81)-(82): Δv_CG = R⁻¹·Δv_A. The one division
  // by |R|, as 1/|R| = k²/(k² + r_P·r_A) = I/(I + m·r_P·r_A) (eq. 79), straight from the inputs.
  const double inv_det = I1 / (I1 + m1 * rP_dot_rA);

  Corrected r;
  const Vec2& dv_A = in.dv_1A_mps;
  r.dv_1_mps = Vec2((d * dv_A.x() - b * dv_A.y()) * inv_det, (a * dv_A.y() - c * dv_A.x()) * inv_det);
  const double dv_1_sq = r.dv_1_mps.squaredNorm();
  r.dv_1_mag_mps = length(r.dv_1_mps, dv_1_sq);
  if (!finite(r.dv_1_mps) || !finite(r.dv_1_mag_mps)) {
    out = CorrectionResult{};
    out.status = CorrectionStatus::InvalidInput;
    return out;
  }
  if (r.dv_1_mag_mps == 0.0) {
    out.status = CorrectionStatus::NoImpulse;
    return out;
  }

  // Vehicle 1. eq. (66): r_P × Δv_CG, shared by eq. (67) and eq. (86).
  const double rP_cross_dv_1 = cross(r_P, r.dv_1_mps);
  r.domega_1_radps = rP_cross_dv_1 * inv_k1_sq;  // eq. (67)
  const LeverArm arm_1 = lever_arm(rP_cross_dv_1, dv_1_sq, r.dv_1_mag_mps, inv_k1_sq);  // eqs. (86), (92)
  r.lever_arm_1_m = arm_1.h;
  r.gamma_1 = arm_1.gamma;
  const double inv_gamma_1 = arm_1.inv_gamma;

  // Vehicle 2: eq. (102) m1·Δv1 = −m2·Δv2, then Appendix 2's M = Rot(θ2)ᵀ into vehicle 2's frame:
  // x' = cos θ2·v_x + sin θ2·v_y, y' = −sin θ2·v_x + cos θ2·v_y.
  const double mass_ratio = m1 / m2;
  r.dv_2_in_1_mps = -mass_ratio * r.dv_1_mps;
  r.dv_2_mps = geom::unrotate(rot_2_in_1, r.dv_2_in_1_mps);
  r.dv_2_mag_mps = mass_ratio * r.dv_1_mag_mps;  // a rotation keeps the length
  const Vec2& r_2P = in.body_2.r_P_m;
  const double inv_k2_sq = m2 / in.body_2.yaw_inertia_kgm2;
  const double r2P_cross_dv_2 = cross(r_2P, r.dv_2_mps);  // eq. (66)
  r.domega_2_radps = r2P_cross_dv_2 * inv_k2_sq;          // eq. (67)
  const LeverArm arm_2 =
      lever_arm(r2P_cross_dv_2, r.dv_2_mps.squaredNorm(), r.dv_2_mag_mps, inv_k2_sq);  // eqs. (86), (92)
  r.lever_arm_2_m = arm_2.h;
  r.gamma_2 = arm_2.gamma;
  const double inv_gamma_2 = arm_2.inv_gamma;

  // eq. (101): |v_rel,i·Δv̂1| = (|Δv1|/γ1 + |Δv2|/γ2)/(1 + ε).
  const double inv_one_plus_eps = 1.0 / (1.0 + in.restitution);
  r.closing_speed_pdof_mps = (r.dv_1_mag_mps * inv_gamma_1 + r.dv_2_mag_mps * inv_gamma_2) * inv_one_plus_eps;
  // eq. (105): the same from vehicle 1's Δv alone, m1·|Δv1|·(1/(γ1·m1) + 1/(γ2·m2))/(1 + ε), i.e.
  // eq. (103)'s |Δv1|·(1/γ1 + (m1/m2)/γ2)/(1 + ε).
  r.closing_speed_pdof_one_dv_mps = r.dv_1_mag_mps * (inv_gamma_1 + mass_ratio * inv_gamma_2) * inv_one_plus_eps;

  // eqs. (124)-(125): an offset δ on both reading components moves Δv_CG by δ·((d−b), (a−c))/|R|.
  r.sensitivity = Vec2((d - b) * inv_det, (a - c) * inv_det);

  // eqs. (83)-(84): the PDOF, the direction of Δv_CG (of J = m·Δv_CG), as an angle from +x.
  switch (angles) {
    case PdofAngles::Compute:
      r.pdof_1_rad = std::atan2(r.dv_1_mps.y(), r.dv_1_mps.x());
      r.pdof_2_rad = std::atan2(r.dv_2_mps.y(), r.dv_2_mps.x());
      break;
    case PdofAngles::Skip: break;
  }

  if (!corrected_finite(r)) {  // only reachable by overflow from absurd inputs
    out = CorrectionResult{};
    out.status = CorrectionStatus::InvalidInput;
    return out;
  }
  out.corrected = r;
  out.status = abs_det < def.warn_det_R ? CorrectionStatus::NearSingular : CorrectionStatus::Ok;
  return out;
}

// eq. (76) (equivalently eq. 68): Δv_A = R·Δv_CG.
Vec2 reading_at(const Vec2& dv_cg_mps, const Vec2& r_P_m, const Vec2& r_BA_m, double k_sq_m2) {
  return reading_matrix(r_P_m, r_BA_m, k_sq_m2) * dv_cg_mps;
}

// eqs. (106)-(107): r_P·r_A = −k², a line perpendicular to r_P whose point nearest the CG is
// −k²·r_P/|r_P|² and whose direction is (−r_Py, r_Px)/|r_P| (the slope −r_Px/r_Py of eq. 107).
R0Line r0_line(const Vec2& r_P_m, double k_sq_m2) {
  R0Line line;
  const double n = length(r_P_m);
  if (!(n > 0.0) || !finite(n)) return line;
  line.point_m = (-k_sq_m2 / (n * n)) * r_P_m;
  line.direction = Vec2(-r_P_m.y(), r_P_m.x()) / n;
  if (!finite(line.point_m)) return R0Line{};  // |r_P|² underflow: treat as r_P = 0
  return line;
}

// eqs. (113)-(114): the point with Δv_CG + Δω × r = 0, i.e. r = (−Δv_y/Δω, Δv_x/Δω), Δω from
// eq. (67). Eq. (117) shows it lies on the R0 line.
std::optional<Vec2> r0_point(const Vec2& dv_cg_mps, const Vec2& r_P_m, double k_sq_m2) {
  const double domega = delta_omega(dv_cg_mps, r_P_m, k_sq_m2);
  if (domega == 0.0 || !finite(domega)) return std::nullopt;
  const Vec2 p(-dv_cg_mps.y() / domega, dv_cg_mps.x() / domega);
  if (!finite(p)) return std::nullopt;
  return p;
}

// Appendix 2: v_c = v_c,PDOF/|cos φ| with cos φ = Δv̂1·v̂_rel (the closing direction), taken as
// |u·w|/(|u|·|w|), so that the two directions need not be unit vectors: one division for the
// cosine where the product of the lengths is a normal number, the unit vectors outside that range.
std::optional<double> closing_speed_along(double closing_speed_pdof_mps, const Vec2& dv_1_hat,
                                          const Vec2& closing_dir_1) {
  const double nu = length(dv_1_hat);
  const double nw = length(closing_dir_1);
  if (!(nu > 0.0) || !finite(nu) || !(nw > 0.0) || !finite(nw) || !finite(closing_speed_pdof_mps)) return std::nullopt;
  const double norms = nu * nw;
  const double dot = dv_1_hat.dot(closing_dir_1);
  const bool scaled = normal_positive(norms) && finite(dot);
  const double cos_phi = scaled ? std::abs(dot) / norms : std::abs((dv_1_hat / nu).dot(closing_dir_1 / nw));
  if (cos_phi < kDirectionTolerance) return std::nullopt;
  return closing_speed_pdof_mps / cos_phi;
}

namespace {

// Appendix 1's coefficients of A·x + B·y = C: A = −v̂1i·Δv̂1, B = v̂2i·Δv̂1.
struct AmbiguityCoefficients {
  double A = 0;
  double B = 0;
};
std::optional<AmbiguityCoefficients> coefficients(const ClosingAmbiguity& g) {
  const auto dv1 = unit(g.dv_1_hat);
  const auto v1i = unit(g.v_1i_hat);
  const auto v2i = unit(g.v_2i_hat);
  if (!dv1 || !v1i || !v2i || !finite(g.C_mps)) return std::nullopt;
  return AmbiguityCoefficients{-v1i->dot(*dv1), v2i->dot(*dv1)};
}

}  // namespace

// Appendix 1, "one vehicle initially at rest": vehicle 2 at rest (y = 0) gives x = C/A; vehicle 1
// at rest (x = 0) gives y = C/B (the paper's "C/R" is a typo for C/B).
std::optional<PreImpactSpeeds> speeds_one_at_rest(const ClosingAmbiguity& g, int vehicle_at_rest) {
  if (vehicle_at_rest != 1 && vehicle_at_rest != 2) return std::nullopt;
  const auto k = coefficients(g);
  if (!k) return std::nullopt;
  const double divisor = vehicle_at_rest == 2 ? k->A : k->B;
  if (std::abs(divisor) < kDirectionTolerance) return std::nullopt;
  const double speed = g.C_mps / divisor;
  if (!finite(speed) || speed < 0.0) return std::nullopt;
  PreImpactSpeeds s;
  (vehicle_at_rest == 2 ? s.speed_1_mps : s.speed_2_mps) = speed;
  return s;
}

// Appendix 1, "known vehicle departure angle": with θ_ki = acos|v̂ki·v̂kf| and
// β_ki = acos|v̂kf·Δv̂k| the law of sines gives |v_ki| = |Δv_k|·|sin β_ki|/|sin θ_ki|; the other
// speed then follows from A·x + B·y = C (the paper's "C/R − (A/R)·x" is a typo for
// C/B − (A/B)·x). |sin(acos|u·v|)| = |u × v| for unit vectors, which is what is computed.
std::optional<PreImpactSpeeds> speeds_known_departure(const ClosingAmbiguity& g, int known,
                                                      const Vec2& v_f_hat) {
  if (known != 1 && known != 2) return std::nullopt;
  const auto k = coefficients(g);
  const auto vf = unit(v_f_hat);
  const auto vi = unit(known == 1 ? g.v_1i_hat : g.v_2i_hat);
  const auto dv = unit(known == 1 ? g.dv_1_hat : g.dv_2_hat);
  const double dv_mag = known == 1 ? g.dv_1_mag_mps : g.dv_2_mag_mps;
  if (!k || !vf || !vi || !dv || !finite(dv_mag) || dv_mag < 0.0) return std::nullopt;

  const double sin_theta = std::abs(cross(*vi, *vf));  // |sin θ_ki|
  const double sin_beta = std::abs(cross(*vf, *dv));   // |sin β_ki|
  if (sin_theta < kDirectionTolerance) return std::nullopt;  // no turn: the triangle is degenerate
  const double speed_known = dv_mag * sin_beta / sin_theta;

  const double divisor = known == 1 ? k->B : k->A;
  if (std::abs(divisor) < kDirectionTolerance) return std::nullopt;
  const double speed_other = (g.C_mps - (known == 1 ? k->A : k->B) * speed_known) / divisor;
  if (!finite(speed_known) || !finite(speed_other) || speed_other < 0.0) return std::nullopt;

  PreImpactSpeeds s;
  s.speed_1_mps = known == 1 ? speed_known : speed_other;
  s.speed_2_mps = known == 1 ? speed_other : speed_known;
  return s;
}

}  // namespace crashfit::edr

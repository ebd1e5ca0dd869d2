// The frames of CONVENTIONS.md: Rot(ψ) turns from x towards y (clockwise seen from above, z down),
// to_W and to_B are inverse, and the planar cross products are those of the paper's eqs. (63), (66).
#include "geom/frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/conversions.h"

namespace crashfit::geom {
namespace geom_frames_test {

using crashfit::test::kPi;

TEST(Frames, RotationSense) {
  // A vehicle heading +90° (along +Y) has its x axis along +Y and its y axis (right) along −X.
  const Vec2 r_W(10.0, -3.0);
  const Vec2 x_axis = point_to_W(Vec2(1, 0), r_W, kPi / 2) - r_W;
  const Vec2 y_axis = point_to_W(Vec2(0, 1), r_W, kPi / 2) - r_W;
  EXPECT_NEAR((x_axis - Vec2(0, 1)).norm(), 0.0, 1e-15);   // measured 0
  EXPECT_NEAR((y_axis - Vec2(-1, 0)).norm(), 0.0, 1e-15);  // measured 0
  // Heading 0 is a pure translation, exactly.
  EXPECT_EQ(point_to_W(Vec2(1.5, -0.25), r_W, 0.0), Vec2(11.5, -3.25));
  // The direction of an angle is the rotated x axis.
  EXPECT_EQ(direction(0.7), to_W(0.7, Vec2(1, 0)));
}

TEST(Frames, ToBUndoesToW) {
  for (const double psi : {-3.0, -kPi / 2, -0.3, 0.0, 0.7, kPi, 2.5, 40.0}) {
    const Vec2 v_B(1.25, -0.5);
    const Vec2 v_W = to_W(psi, v_B);
    EXPECT_NEAR((to_B(psi, v_W) - v_B).norm(), 0.0, 1e-15) << psi;  // measured <= 2.2e-16
    EXPECT_NEAR(v_W.norm(), v_B.norm(), 1e-15) << psi;                // a rotation keeps lengths
    // rotate and unrotate with the same Rot are the same pair.
    EXPECT_EQ(rotate(rot(psi), v_B), v_W);
    EXPECT_EQ(unrotate(rot(psi), v_W), to_B(psi, v_W));
    // Rot(a)·Rot(b) = Rot(a + b).
    EXPECT_NEAR((to_W(psi, to_W(0.4, v_B)) - to_W(psi + 0.4, v_B)).norm(), 0.0, 1e-14) << psi;
  }
}

TEST(Frames, CrossProducts) {
  // a × b with z down: x̂ × ŷ = +1 (the turn from x towards y is positive).
  EXPECT_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
  EXPECT_EQ(cross(Vec2(0, 1), Vec2(1, 0)), -1.0);
  EXPECT_EQ(cross(Vec2(2, 3), Vec2(4, 6)), 0.0);  // parallel
  // ω × r is r turned by +90° and scaled by ω, and r × (ω × r) = ω·|r|².
  const Vec2 r(1.5, -0.75);
  const double omega = 2.0;
  EXPECT_EQ(omega_cross(omega, r), Vec2(1.5, 3.0));
  EXPECT_NEAR((omega_cross(omega, r) - omega * to_W(kPi / 2, r)).norm(), 0.0, 1e-15);  // measured 2.2e-16
  EXPECT_DOUBLE_EQ(cross(r, omega_cross(omega, r)), omega * r.squaredNorm());
  EXPECT_EQ(omega_cross(omega, r).dot(r), 0.0);
}

}  // namespace geom_frames_test
}  // namespace crashfit::geom

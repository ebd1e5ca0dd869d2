// Tests of edr/correction, the paper's Appendix 1 (Scurlock, Rich & Poe): the speeds of both
// vehicles from the closing speed along the PDOF when one is at rest or a departure direction is
// known, and the closing speed along a direction. The value this code measured is written beside
// each tolerance.
#include "edr/correction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/support/correction_cases.h"

namespace edr_correction_appendix1_test {

using namespace crashfit::edr;
using namespace crashfit::edr::correction_cases;

// ---- 4. Appendix 1 ----------------------------------------------------------------------------
TEST(EdrCorrectionAppendix1, ChevyAtRestGivesTheBuickSpeed) {
  const CorrectionResult r = correct(edr_A(), correction_defaults());
  ASSERT_TRUE(r.corrected.has_value());
  const Corrected& c = *r.corrected;
  ClosingAmbiguity g;
  g.C_mps = c.closing_speed_pdof_mps;
  g.dv_1_hat = c.dv_1_mps / c.dv_1_mag_mps;
  g.dv_2_hat = -g.dv_1_hat;  // eq. (102)
  g.v_1i_hat = Vec2(1.0, 0.0);                                   // irrelevant: the Chevy is at rest
  g.v_2i_hat = Vec2(std::cos(kTheta2), std::sin(kTheta2));       // the Buick moves along its heading
  g.dv_1_mag_mps = c.dv_1_mag_mps;
  g.dv_2_mag_mps = c.dv_2_mag_mps;

  const auto s = speeds_one_at_rest(g, 1);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->speed_1_mps, 0.0);
  EXPECT_NEAR(mph(s->speed_2_mps), 25.818, 0.0005);  // 25.818258
  const auto vc = closing_speed_along(c.closing_speed_pdof_mps, g.dv_1_hat, appendix2_closing_dir());
  ASSERT_TRUE(vc.has_value());
  EXPECT_NEAR(s->speed_2_mps, *vc, 1e-12);

  // Vehicle 2 at rest instead: x = C/A with A = −v̂1i·Δv̂1 = −0.255 < 0, a negative speed: refused.
  EXPECT_FALSE(speeds_one_at_rest(g, 2).has_value());
  // A mover perpendicular to Δv̂1 gives no information.
  ClosingAmbiguity perp = g;
  perp.v_2i_hat = Vec2(-g.dv_1_hat.y(), g.dv_1_hat.x());
  EXPECT_FALSE(speeds_one_at_rest(perp, 1).has_value());
  EXPECT_FALSE(speeds_one_at_rest(g, 0).has_value());
  EXPECT_FALSE(speeds_one_at_rest(g, 3).has_value());
}

// A synthetic two-moving-vehicle collision built from a known momentum exchange.
struct Synthetic {
  ClosingAmbiguity g;
  Vec2 v_1f_hat, v_2f_hat;
  double speed_1 = 0, speed_2 = 0;
};
Synthetic make_synthetic(double m1, double m2, const Vec2& v1i, const Vec2& v2i, const Vec2& dv1) {
  Synthetic s;
  const Vec2 dv2 = -(m1 / m2) * dv1;  // eq. (102)
  const Vec2 v1f = v1i + dv1, v2f = v2i + dv2;
  const Vec2 dv1_hat = dv1.normalized();
  s.g.dv_1_hat = dv1_hat;
  s.g.dv_2_hat = dv2.normalized();
  s.g.v_1i_hat = v1i.normalized();
  s.g.v_2i_hat = v2i.normalized();
  s.g.dv_1_mag_mps = dv1.norm();
  s.g.dv_2_mag_mps = dv2.norm();
  s.g.C_mps = -(v1i - v2i).dot(dv1_hat);  // the closing component along Δv̂1 (Appendix 1, P = CG)
  s.v_1f_hat = v1f.normalized();
  s.v_2f_hat = v2f.normalized();
  s.speed_1 = v1i.norm();
  s.speed_2 = v2i.norm();
  return s;
}

TEST(EdrCorrectionAppendix1, KnownDepartureRecoversBothSpeeds) {
  // Vehicle 1 at 12 m/s straight ahead; vehicle 2 at 15 m/s coming from the right (heading −100°
  // in vehicle 1's frame); vehicle 1 pushed 5 m/s towards −70°. C = 8.886 m/s > 0 (a real contact).
  const double m1 = 1284.6, m2 = 1703.2;
  const Synthetic s = make_synthetic(m1, m2, Vec2(12.0, 0.0), 15.0 * Vec2(std::cos(-100 * kDeg), std::sin(-100 * kDeg)),
                                     5.0 * Vec2(std::cos(-70 * kDeg), std::sin(-70 * kDeg)));
  ASSERT_GT(s.g.C_mps, 0.0);
  for (int known : {1, 2}) {
    SCOPED_TRACE(known);
    const auto v = speeds_known_departure(s.g, known, known == 1 ? s.v_1f_hat : s.v_2f_hat);
    ASSERT_TRUE(v.has_value());
    std::printf("[ measured ] known departure of vehicle %d: errors %.2e, %.2e m/s\n", known, v->speed_1_mps - 12.0,
                v->speed_2_mps - 15.0);
    EXPECT_NEAR(v->speed_1_mps, 12.0, 1e-12);  // measured errors 0 and -3.6e-15
    EXPECT_NEAR(v->speed_2_mps, 15.0, 1e-12);  // measured errors -1.8e-15 and -1.8e-15
  }
  // No turn for the known vehicle: the law-of-sines triangle is degenerate.
  EXPECT_FALSE(speeds_known_departure(s.g, 1, s.g.v_1i_hat).has_value());
  EXPECT_FALSE(speeds_known_departure(s.g, 3, s.v_1f_hat).has_value());
}

TEST(EdrCorrectionAppendix1, KnownDepartureRandomCollisions) {
  Uniform U(31337);
  int tested = 0;
  double max_err = 0;
  for (int i = 0; i < 5000; ++i) {
    const double m1 = U(800, 3000), m2 = U(800, 3000);
    const double a1 = U(-kPi, kPi), a2 = U(-kPi, kPi), ad = U(-kPi, kPi);
    const Vec2 v1i = U(2, 40) * Vec2(std::cos(a1), std::sin(a1));
    const Vec2 v2i = U(2, 40) * Vec2(std::cos(a2), std::sin(a2));
    const Vec2 dv1 = U(1, 15) * Vec2(std::cos(ad), std::sin(ad));
    const Synthetic s = make_synthetic(m1, m2, v1i, v2i, dv1);
    if (s.g.C_mps <= 0.0) continue;  // not a closing contact
    const double A = -s.g.v_1i_hat.dot(s.g.dv_1_hat), B = s.g.v_2i_hat.dot(s.g.dv_1_hat);
    const double sin1 = std::abs(cross(s.g.v_1i_hat, s.v_1f_hat)), sin2 = std::abs(cross(s.g.v_2i_hat, s.v_2f_hat));
    for (int known : {1, 2}) {
      // Keep the cases the method is conditioned for: a visible turn and a usable divisor.
      if ((known == 1 ? sin1 : sin2) < 0.05 || std::abs(known == 1 ? B : A) < 0.05) continue;
      const auto v = speeds_known_departure(s.g, known, known == 1 ? s.v_1f_hat : s.v_2f_hat);
      ASSERT_TRUE(v.has_value()) << "case " << i << " known " << known;
      max_err = std::max({max_err, std::abs(v->speed_1_mps - s.speed_1) / s.speed_1,
                          std::abs(v->speed_2_mps - s.speed_2) / s.speed_2});
      ++tested;
    }
  }
  std::printf("[ measured ] Appendix 1 known departure: %d cases, max rel. error %.2e\n", tested, max_err);
  EXPECT_GT(tested, 1000);
  EXPECT_LE(max_err, 1e-9);  // measured 7.1e-14 over 4320 cases
}


TEST(EdrCorrectionClosingSpeed, AlongADirection) {
  // |cos φ| = 1: the component is the speed; perpendicular: no information.
  EXPECT_NEAR(*closing_speed_along(10.0, Vec2(0, -1), Vec2(0, 1)), 10.0, 1e-15);
  EXPECT_NEAR(*closing_speed_along(10.0, Vec2(1, 0), Vec2(1, 1).normalized()), 10.0 * std::sqrt(2.0), 1e-14);
  EXPECT_FALSE(closing_speed_along(10.0, Vec2(1, 0), Vec2(0, 1)).has_value());
  EXPECT_FALSE(closing_speed_along(10.0, Vec2(1, 0), Vec2(1e-12, 1)).has_value());
  EXPECT_FALSE(closing_speed_along(10.0, Vec2(0, 0), Vec2(0, 1)).has_value());
}

}  // namespace edr_correction_appendix1_test

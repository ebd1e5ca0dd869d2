// Tests of edr/correction where the correction breaks down (Scurlock, Rich & Poe, eqs. 106-125):
// the Chevy's R0 line, the statuses of a zero reading, of an EDR near the R0 line and of invalid
// input (a status, never a NaN). The value this code measured is written beside each tolerance.
#include "edr/correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/support/correction_cases.h"

namespace edr_correction_status_test {

using namespace crashfit::edr;
using namespace crashfit::edr::correction_cases;

// ---- 5. The Chevy's R0 line ---------------------------------------------------------------------
TEST(EdrCorrectionR0Line, ChevyCrossesTheCentreLineBehindTheFrontAxle) {
  const BodyParams c = chevy();
  const double k1 = k_sq(c);
  const R0Line line = r0_line(c.r_P_m, k1);
  EXPECT_NEAR(line.point_m.dot(c.r_P_m), -k1, 1e-14);  // eq. (106)
  const double t = -line.point_m.y() / line.direction.y();
  const Vec2 crossing = line.point_m + t * line.direction;
  EXPECT_NEAR(crossing.y(), 0.0, 1e-15);
  // x = −k²/r_Px = k²/8.2 ft.
  EXPECT_NEAR(ft(crossing.x()), k1 / (8.2 * kFt) / kFt, 1e-12);
  EXPECT_NEAR(ft(crossing.x()), 2.545, 0.0005);  // 2.544693 ft = 30.54 in ahead of the CG
  // The CG is 107 in·1026/2832 = 38.765 in behind the front axle (rear axle weight 1026 lbf of
  // 2832), so the R0 line crosses the centre line 8.23 in behind the front axle; the paper says
  // "about 9 inches".
  const double cg_behind_front_axle_in = 107.0 * 1026.0 / 2832.0;
  const double behind_axle_in = cg_behind_front_axle_in - crossing.x() / kIn;
  EXPECT_GT(behind_axle_in, 7.0);  // measured 8.2285 in
  EXPECT_LT(behind_axle_in, 10.0);
  // An EDR at the crossing point is singular.
  CorrectionInput in = edr_A();
  in.r_BA_m = crossing;
  const CorrectionResult r = correct(in, correction_defaults());
  EXPECT_EQ(r.status, CorrectionStatus::Singular);
  EXPECT_NEAR(r.det_R, 0.0, 1e-15);  // measured 2.2e-16
  EXPECT_TRUE(all_finite(r));
  // The distance field is the EDR's distance from the line: EDR D, |R| = 0.9332.
  const CorrectionResult d = correct(edr_D(), correction_defaults());
  EXPECT_NEAR(d.distance_to_r0_line_m, std::abs(d.det_R) * k1 / c.r_P_m.norm(), 1e-14);
  EXPECT_NEAR(d.det_R, 0.9332, 0.00005);  // 0.933185
}

TEST(EdrCorrectionR0Line, NoLineForACentralImpulse) {
  EXPECT_EQ(r0_line(Vec2::Zero(), 2.0).direction, Vec2::Zero());
  EXPECT_EQ(r0_line(Vec2::Zero(), 2.0).point_m, Vec2::Zero());
  EXPECT_FALSE(r0_point(Vec2(1.0, -3.0), Vec2::Zero(), 2.0).has_value());
  // Δω = 0 also when Δv is along r_P.
  EXPECT_FALSE(r0_point(Vec2(2.0, 1.0), Vec2(-4.0, -2.0), 2.0).has_value());

  CorrectionInput in = edr_A();
  in.body_1.r_P_m = Vec2::Zero();
  const CorrectionResult r = correct(in, correction_defaults());
  ASSERT_EQ(r.status, CorrectionStatus::Ok);
  EXPECT_FALSE(r.has_r0_line);
  EXPECT_EQ(r.R, Mat2::Identity());
  EXPECT_EQ(r.det_R, 1.0);
  ASSERT_TRUE(r.corrected.has_value());
  EXPECT_EQ(r.corrected->dv_1_mps, in.dv_1A_mps);
  EXPECT_EQ(r.corrected->domega_1_radps, 0.0);
  EXPECT_EQ(r.corrected->lever_arm_1_m, 0.0);
  EXPECT_EQ(r.corrected->gamma_1, 1.0);
  EXPECT_TRUE(all_finite(r));
}


// ---- 6. Statuses -----------------------------------------------------------------------------
TEST(EdrCorrectionStatus, NoImpulseForAZeroReading) {
  const CorrectionResult r = correct(appendix2_input(-7.8, -1.5, 0.0, 0.0), correction_defaults());
  EXPECT_EQ(r.status, CorrectionStatus::NoImpulse);
  EXPECT_FALSE(r.corrected.has_value());
  EXPECT_NEAR(r.det_R, 3.960, 0.0005);  // 3.960249: R and |R| still filled
  EXPECT_TRUE(all_finite(r));
  // A denormal-sized reading still has a direction and gives finite results.
  const CorrectionResult tiny = correct(appendix2_input(-7.8, -1.5, 1e-300, -1e-300), correction_defaults());
  EXPECT_EQ(tiny.status, CorrectionStatus::Ok);
  EXPECT_TRUE(all_finite(tiny));
}

TEST(EdrCorrectionStatus, SingularAndNearSingularThresholds) {
  const CorrectionDef def = correction_defaults();
  EXPECT_EQ(def.singular_det_R, 0.01);
  EXPECT_EQ(def.warn_det_R, 0.25);

  // Put EDR A's reading at a point where |R| = s·|r_P|/k² for an offset s from the R0 line.
  const CorrectionInput base = edr_A();
  const double k1 = k_sq(base.body_1);
  const Vec2& rP = base.body_1.r_P_m;
  const R0Line line = r0_line(rP, k1);
  auto at_det = [&](double det, double along) {
    CorrectionInput in = base;
    in.r_BA_m = line.point_m + along * line.direction + (det * k1 / rP.norm()) * rP.normalized();
    return in;
  };
  for (double along : {-1.0, 0.0, 0.7}) {
    for (double det : {0.1, -0.1, 0.2, -0.24}) {
      const CorrectionResult r = correct(at_det(det, along), def);
      EXPECT_EQ(r.status, CorrectionStatus::NearSingular) << det;
      EXPECT_NEAR(r.det_R, det, 1e-12);
      EXPECT_NEAR(r.distance_to_r0_line_m, std::abs(det) * k1 / rP.norm(), 1e-12);
      ASSERT_TRUE(r.corrected.has_value());
      EXPECT_TRUE(all_finite(r));
    }
    for (double det : {0.0, 1e-9, -1e-9, 0.005, -0.0099}) {
      const CorrectionResult r = correct(at_det(det, along), def);
      EXPECT_EQ(r.status, CorrectionStatus::Singular) << det;
      EXPECT_FALSE(r.corrected.has_value());
      EXPECT_TRUE(all_finite(r));
    }
    for (double det : {0.3, -0.3, 2.0, -2.0}) {
      const CorrectionResult r = correct(at_det(det, along), def);
      EXPECT_EQ(r.status, CorrectionStatus::Ok) << det;
      EXPECT_TRUE(all_finite(r));
    }
  }
  // Boundaries: |R| equal to singular_det_R is refused; equal to warn_det_R is not flagged.
  const CorrectionResult a = correct(edr_A(), def);
  CorrectionDef at_singular = def;
  at_singular.singular_det_R = std::abs(a.det_R);
  at_singular.warn_det_R = 10.0;
  EXPECT_EQ(correct(edr_A(), at_singular).status, CorrectionStatus::Singular);
  CorrectionDef at_warn = def;
  at_warn.warn_det_R = std::abs(a.det_R);
  EXPECT_EQ(correct(edr_A(), at_warn).status, CorrectionStatus::Ok);
  at_warn.warn_det_R = std::nextafter(std::abs(a.det_R), 100.0);
  EXPECT_EQ(correct(edr_A(), at_warn).status, CorrectionStatus::NearSingular);
  // A zero threshold still refuses |R| = 0 exactly.
  CorrectionDef zero;
  zero.singular_det_R = 0.0;
  zero.warn_det_R = 0.0;
  CorrectionInput on_line = base;
  on_line.r_BA_m = line.point_m;
  const CorrectionResult z = correct(on_line, zero);
  if (z.det_R == 0.0) {
    EXPECT_EQ(z.status, CorrectionStatus::Singular);
  }
  EXPECT_TRUE(all_finite(z));
}

TEST(EdrCorrectionStatus, InvalidInputIsAStatusNotANaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<CorrectionInput> bad;
  {
    CorrectionInput in = edr_A(); in.body_1.mass_kg = 0.0; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.body_2.mass_kg = -1.0; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.body_1.yaw_inertia_kgm2 = 0.0; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.body_2.yaw_inertia_kgm2 = nan; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.dv_1A_mps.x() = nan; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.r_BA_m.y() = inf; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.body_2.r_P_m.x() = nan; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.heading_2_in_1_rad = inf; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.restitution = -0.1; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.restitution = 1.5; bad.push_back(in);
  }
  {
    CorrectionInput in = edr_A(); in.dv_1A_mps = Vec2(1e308, -1e308); bad.push_back(in);  // overflows
  }
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const CorrectionResult r = correct(bad[i], correction_defaults());
    EXPECT_EQ(r.status, CorrectionStatus::InvalidInput) << i;
    EXPECT_FALSE(r.corrected.has_value()) << i;
    EXPECT_TRUE(all_finite(r)) << i;
  }
}

}  // namespace edr_correction_status_test

// The error of the instantaneous correction (eq. 55) against the rotation during the pulse, beside
// the continuous one (eqs. 49-50), for the IPTM 2018 test 3 impact (tests/support/iptm_impact.h).
#include "sim/approximation_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/iptm_impact.h"

namespace crashfit::sim {
namespace sim_approximation_error_test {

// eq. (55)'s error grows with the rotation during the pulse and vanishes with it; the continuous
// correction stays exact.
TEST(ApproximationError, InstantaneousErrorGrowsWithTheRotation) {
  const scenario::EdrSpec& e = test::iptm_impact().edr("A");
  FiniteImpactDef def = finite_impact_defaults();
  def.sample_period_s = def.duration_s / 2000;
  const ApproximationErrorSweep s =
      approximation_error_sweep(test::iptm_impact().input, def, 0, e.r_BA_m, e.mounting_yaw_rad, {0.001, 0.01, 0.05, 0.1, 0.121, 0.2});
  ASSERT_EQ(s.status, FiniteImpactStatus::Ok) << s.message;
  ASSERT_EQ(s.points.size(), 6u);
  for (std::size_t k = 1; k < s.points.size(); ++k) {
    EXPECT_GT(s.points[k].rotation_rad, s.points[k - 1].rotation_rad);
    EXPECT_GT(s.points[k].error_instantaneous_mps, s.points[k - 1].error_instantaneous_mps);
  }
  // 4.6e-10 .. 9.0e-8 of |Δv_CG| = 2.97 m/s
  for (const ApproximationErrorPoint& p : s.points) EXPECT_LT(p.error_continuous_mps / p.dv_cg_true_mps.norm(), 1e-6);
  // The rotation is Δω·T/2 when the yaw rate rises with the share of the impulse delivered
  // (∫₀ᵀ f dt = T/2 for the haversine's f = t/T − sin(2πt/T)/(2π)); the lever arm turning with the
  // Chevy moves it by the rotation's square: measured 0.10°, 1.02°, 5.12°, 10.29°, 12.47°, 20.76°,
  // ratios 0.9999 .. 0.9921. (T = 121 ms is where that closed form gives about the IPTM Chevy's
  // measured 12.3°; its rotation is asserted through the closed form, not against 12.3°.)
  double previous_gap = 0.0;
  for (const ApproximationErrorPoint& p : s.points) {
    const double ratio = p.rotation_rad / (p.domega_radps * p.duration_s / 2);
    EXPECT_NEAR(ratio, 1.0, 0.01);
    EXPECT_GE(1.0 - ratio, previous_gap);  // the departure grows with the rotation
    previous_gap = 1.0 - ratio;
  }
  // Linear in the rotation for small rotations, and → 0.
  EXPECT_NEAR(s.points[0].error_instantaneous_mps / s.points[1].error_instantaneous_mps, 0.1, 0.005);  // 0.0998
  EXPECT_LT(s.points[0].error_instantaneous_mps / s.points[0].dv_cg_true_mps.norm(), 0.005);  // 0.0037
  // At the IPTM rotation the instantaneous correction is off by a large share of |Δv_CG|.
  EXPECT_GT(s.points[4].error_instantaneous_mps / s.points[4].dv_cg_true_mps.norm(), 0.4);  // 0.463 (1.376 m/s)
}

}  // namespace sim_approximation_error_test
}  // namespace crashfit::sim

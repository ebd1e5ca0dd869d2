// The pulse an EDR records during a finite impact: the round trip through the paper's continuous-time
// correction (eqs. 49-50) back to the simulated Δv_CG, and through the CSV writer and reader. The
// case is IPTM 2018 test 3 (tests/support/iptm_impact.h).
#include "sim/synthetic_pulse.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/iptm_impact.h"

namespace crashfit::sim {
namespace sim_synthetic_pulse_test {

// The round trip: finite impact -> the synthetic pulse of EDR A (trunk, far from the CG, module
// along −y) -> the continuous-time correction (eqs. 49-50) -> the simulated Δv_CG.
TEST(SyntheticPulse, RoundTripThroughTheContinuousCorrection) {
  const FiniteImpactResult r = test::iptm_finite_impact(0.1, 2.5e-5);  // 40 kHz
  ASSERT_EQ(r.status, FiniteImpactStatus::Ok) << r.message;
  edr::PulseDef no_filter = edr::pulse_defaults();
  no_filter.cfc_hz = 0.0;
  const Vec2 truth = dv_cg_B0(r, 0);
  EXPECT_LT((truth - test::iptm_impact().stage.result.body_1.dv_B_mps).norm(), 1e-9);  // the impulse model's Δv_CG
  for (const char* id : {"A", "B", "C", "D"}) {
    const scenario::EdrSpec& e = test::iptm_impact().edr(id);
    const edr::Pulse p = synthetic_pulse(r, 0, e.r_BA_m, e.mounting_yaw_rad, true, "synthetic");
    const edr::PulseAnalysis a = edr::analyse_pulse(p, e.r_BA_m, e.mounting_yaw_rad, no_filter);
    ASSERT_TRUE(a.dv_cg_continuous_mps);
    EXPECT_LT((*a.dv_cg_continuous_mps - truth).norm() / truth.norm(), 1e-6) << id;  // A 1.1e-8 (3.3e-8 m/s), B 1.0e-8, C 3.5e-9, D 2.7e-9
    EXPECT_NEAR(*a.rotation_rad, r.rotation_rad[0], 1e-7) << id;
  }
  // The Buick's own EDR, at its CG: the earth-frame integral is its Δv_CG.
  const edr::Pulse p2 = synthetic_pulse(r, 1, Vec2::Zero(), 0.0, true, "synthetic");
  const edr::PulseAnalysis a2 = edr::analyse_pulse(p2, Vec2::Zero(), 0.0, no_filter);
  EXPECT_LT((*a2.dv_cg_continuous_mps - dv_cg_B0(r, 1)).norm() / dv_cg_B0(r, 1).norm(), 1e-6);  // 2e-11
}

// The synthetic pulse goes through the CSV writer and reader without a change.
TEST(SyntheticPulse, CsvRoundTrip) {
  const FiniteImpactResult r = test::iptm_finite_impact(0.1, 1e-3);
  const scenario::EdrSpec& e = test::iptm_impact().edr("A");
  const edr::Pulse p = synthetic_pulse(r, 0, e.r_BA_m, e.mounting_yaw_rad, true, "synthetic");
  const edr::Pulse q = edr::parse_pulse_csv(edr::pulse_csv(p), "synthetic.csv");
  ASSERT_EQ(q.t_s.size(), 101u);
  for (std::size_t k = 0; k < q.t_s.size(); ++k) {
    EXPECT_EQ(q.t_s[k], p.t_s[k]);
    EXPECT_EQ(q.ax_M_mps2[k], p.ax_M_mps2[k]);
    EXPECT_EQ(q.ay_M_mps2[k], p.ay_M_mps2[k]);
    EXPECT_EQ(q.yaw_rate_radps[k], p.yaw_rate_radps[k]);
  }
}

}  // namespace sim_synthetic_pulse_test
}  // namespace crashfit::sim

// The impulse-momentum impact (sim/impulse.h) against the paper's EDR correction (edr/correction.h)
// and the IPTM 2018 test 3: an ideal EDR reading synthesised from the simulated impact is corrected
// back to the simulated Δv and Δω, and the IPTM test's impact is set beside the paper's
// measurements. Every tolerance has the worst value measured beside it.
#include "sim/impulse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "edr/correction.h"
#include "geom/frames.h"
#include "tests/support/impulse_cases.h"

namespace crashfit::sim {
namespace sim_impulse_edr_test {

using namespace impulse_cases;

// Round trip through the paper's correction: simulate, synthesise the EDR reading at random points
// A of body 1 (Δv_A = Δv_CG + Δω × r_A, eq. 55, in B1), correct it (eqs. 67-105) and recover the
// simulated Δv_CG and Δω. With the isotropic model eq. (98) holds exactly, so eq. (101) must give
// the simulated |v_rel,i·Δv̂1|.
TEST(Impulse, RoundTripThroughEdrCorrection) {
  std::mt19937_64 rng(11);
  Worst dv_err, dw_err, dv2_err, closing_err;
  int checked = 0, closing_checked = 0;
  const edr::CorrectionDef cdef = edr::correction_defaults();
  for (const ImpactModel model : kModels) {
    for (int i = 0; i < 5000; ++i) {
      Case c = random_case(rng, model);
      make_closing(c);
      const ImpactResult r = solve_impact(c.in, c.def);
      if (r.status != ImpactStatus::Ok) continue;
      const double psi1 = c.in.state_1.heading_rad, psi2 = c.in.state_2.heading_rad;
      edr::CorrectionInput ci;
      ci.body_1 = {c.in.body_1.mass_kg, c.in.body_1.yaw_inertia_kgm2,
                   geom::to_B(psi1, c.in.contact.p_W_m - c.in.state_1.r_W_m)};
      ci.body_2 = {c.in.body_2.mass_kg, c.in.body_2.yaw_inertia_kgm2,
                   geom::to_B(psi2, c.in.contact.p_W_m - c.in.state_2.r_W_m)};
      ci.heading_2_in_1_rad = psi2 - psi1;
      ci.restitution = c.def.restitution;
      for (int k = 0; k < 3; ++k) {
        ci.r_BA_m = Vec2(uniform(rng, -2.5, 2.5), uniform(rng, -1, 1));
        const Vec2& dv = r.body_1.dv_B_mps;
        const double dw = r.body_1.dyaw_rate_radps;
        ci.dv_1A_mps = dv + dw * Vec2(-ci.r_BA_m.y(), ci.r_BA_m.x());  // eqs. (55), (63)
        const edr::CorrectionResult cr = edr::correct(ci, cdef);
        if (!cr.corrected) continue;  // EDR on the R0 line (|R| <= 0.01): no correction exists
        ++checked;
        const edr::Corrected& x = *cr.corrected;
        // Relative to |Δv_CG|, and Δω to |Δω| + |Δv_CG|/(1 m) (Δω → 0 for an impulse through the CG).
        // Rounding in the reading is amplified by up to ~1/|R| <= 100 (eqs. 124-125).
        dv_err.see((x.dv_1_mps - dv).norm() / dv.norm());
        dw_err.see(std::abs(x.domega_1_radps - dw) / (std::abs(dw) + dv.norm() / 1.0));
        dv2_err.see((x.dv_2_mps - r.body_2.dv_B_mps).norm() / r.body_2.dv_B_mps.norm());
        if (model == ImpactModel::Isotropic) {
          const double simulated = std::abs(r.v_rel_closing_W_mps.dot(r.body_1.dv_W_mps.normalized()));
          closing_err.see(std::abs(x.closing_speed_pdof_mps - simulated) / simulated);
          closing_err.see(std::abs(x.closing_speed_pdof_one_dv_mps - simulated) / simulated);
          ++closing_checked;
        }
      }
    }
  }
  record("edr: dv_CG (B1), relative", dv_err.value, 1e-9);
  record("edr: domega_1, relative", dw_err.value, 1e-9);
  record("edr: dv_2 (B2, eq. 102), relative", dv2_err.value, 1e-9);
  record("edr: eq. 101/105 closing speed, rel.", closing_err.value, 1e-9);
  EXPECT_GT(checked, 20000);
  EXPECT_GT(closing_checked, 5000);
  EXPECT_LT(dv_err.value, 1e-9);       // measured 2.9e-13
  EXPECT_LT(dw_err.value, 1e-9);       // measured 1.2e-13
  EXPECT_LT(dv2_err.value, 1e-9);      // measured 2.9e-13
  EXPECT_LT(closing_err.value, 1e-9);  // measured 1.0e-13
}

TEST(Impulse, IptmTest3) {
  const ImpactInput in = iptm_input();
  ImpactSpec def = impact_defaults();
  def.restitution = 0.15;

  for (const ImpactModel model : {ImpactModel::FullImpact, ImpactModel::Isotropic}) {
    def.model = model;
    const ImpactResult r = solve_impact(in, def);
    ASSERT_EQ(r.status, ImpactStatus::Ok);
    const Vec2 dv = r.body_1.dv_B_mps / kMph;
    const double dw = r.body_1.dyaw_rate_radps / kDeg;
    const Vec2 dv2 = r.body_2.dv_B_mps / kMph;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "Chevy dv_B (%.3f, %.3f) mph |dv| %.3f mph, domega %.2f deg/s, PDOF %.1f deg (%d o'clock); "
                  "Buick dv_B (%.3f, %.3f) mph, domega %.2f deg/s; mu0 %.4f; closing %.2f mph; "
                  "separation (n %.3f, t %.3f) mph; energy lost %.0f J; EES Chevy %.2f, Buick %.2f mph",
                  dv.x(), dv.y(), dv.norm(), dw, r.body_1.pdof_rad / kDeg, r.body_1.pdof_clock, dv2.x(), dv2.y(),
                  r.body_2.dyaw_rate_radps / kDeg, r.critical_ratio.value_or(0), -r.closing_n_mps / kMph,
                  r.separation_n_mps / kMph, r.separation_t_mps / kMph, r.energy_lost_J,
                  r.body_1.ees_mps / kMph, r.body_2.ees_mps / kMph);
    RecordProperty(model == ImpactModel::FullImpact ? "iptm_full_impact" : "iptm_isotropic", buf);
    std::printf("  IPTM test 3, %s, e = 0.15: %s\n", model_name(model), buf);

    // models.md: (1.62, −6.45) mph and 203.5 deg/s from an independent implementation.
    EXPECT_NEAR(dv.x(), 1.62, 0.02);   // measured 1.618 (both models: v_rel,i is along n here)
    EXPECT_NEAR(dv.y(), -6.45, 0.02);  // measured −6.452
    EXPECT_NEAR(dw, 203.5, 0.5);       // measured 203.54
    EXPECT_FALSE(r.sliding);
  }
  const char* measured =
      "accelerometer (global) (1.31, -6.14) mph; accelerometer (local) (1.04, -6.30) mph; Table 5 EDR-corrected "
      "A (1.62, -6.17), B (1.83, -5.85), C (0.64, -5.07), D (1.76, -6.45) mph; rate gyro peak 204.5 deg/s";
  RecordProperty("iptm_paper_measurements", measured);
  std::printf("  IPTM test 3, paper: %s\n", measured);
}

// The paper's Appendix 2 corrects EDR A's reading; here the reading an ideal EDR A would have
// recorded in the simulated impact is corrected back, and eq. (101) gives the simulated closing
// speed along the PDOF (27 mph·|Δv̂1·ŷ|).
TEST(Impulse, IptmRoundTripAtEdrA) {
  const ImpactInput in = iptm_input();
  ImpactSpec def = impact_defaults();
  def.model = ImpactModel::Isotropic;
  def.restitution = 0.15;
  const ImpactResult r = solve_impact(in, def);
  ASSERT_EQ(r.status, ImpactStatus::Ok);
  edr::CorrectionInput ci;
  ci.body_1 = {in.body_1.mass_kg, in.body_1.yaw_inertia_kgm2, Vec2(-8.2 * kFt, 1.46 * kFt)};
  ci.body_2 = {in.body_2.mass_kg, in.body_2.yaw_inertia_kgm2, Vec2(84.56 * kIn, 1.3 * kFt)};
  ci.heading_2_in_1_rad = -90 * kDeg;
  ci.restitution = 0.15;
  ci.r_BA_m = Vec2(-7.8 * kFt, -1.5 * kFt);
  ci.dv_1A_mps = edr::reading_at(r.body_1.dv_B_mps, ci.body_1.r_P_m, ci.r_BA_m,
                                 in.body_1.yaw_inertia_kgm2 / in.body_1.mass_kg);
  const edr::CorrectionResult cr = edr::correct(ci, edr::correction_defaults());
  ASSERT_TRUE(cr.corrected.has_value());
  const double dv_err = (cr.corrected->dv_1_mps - r.body_1.dv_B_mps).norm();
  const double simulated = std::abs(r.v_rel_closing_W_mps.dot(r.body_1.dv_W_mps.normalized()));
  const double closing_err = std::abs(cr.corrected->closing_speed_pdof_mps / simulated - 1.0);
  record("IPTM EDR A: |dv_CG error|, m/s", dv_err, 1e-12);
  record("IPTM EDR A: eq. 101 closing, relative", closing_err, 1e-12);
  EXPECT_LT(dv_err, 1e-12);       // measured 8.9e-16
  EXPECT_LT(closing_err, 1e-12);  // measured 2.2e-16
  char buf[200];
  std::snprintf(buf, sizeof buf, "ideal EDR A reading (%.2f, %.2f) mph; eq. 101 closing along PDOF %.3f mph",
                ci.dv_1A_mps.x() / kMph, ci.dv_1A_mps.y() / kMph, cr.corrected->closing_speed_pdof_mps / kMph);
  RecordProperty("iptm_edr_a", buf);
  std::printf("  IPTM test 3, isotropic: %s (paper's EDR A read (5.09, -24.19) mph)\n", buf);
}

}  // namespace sim_impulse_edr_test
}  // namespace crashfit::sim

// report::run_case (report/case_run.h): the case's stages in order, each the same function the
// single commands call, so the page shows what `crashfit simulate`, `mc` and `fit` give; the
// options turn the posterior off or pick a fit variant; bad options are InputErrors.
#include "report/case_run.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/event.h"
#include "tests/support/iptm.h"
#include "units/input_error.h"

namespace crashfit::report {
namespace report_case_run_test {

// The bundled IPTM test with small budgets (the stages, not the figures, are under test here).
scenario::Scenario small_iptm() {
  scenario::Scenario s = test::iptm_scenario();
  s.uncertainty->trials = 2000;
  s.fit->max_evaluations = 40;
  s.fit->profile = scenario::FitProfileMode::None;
  return s;
}

TEST(CaseRun, RunsEveryStageInOrderWithTheCommandsFunctions) {
  const scenario::Scenario s = small_iptm();
  CaseRunDef def = case_run_defaults();
  def.posterior_draws = 0;
  std::vector<std::string> stages;
  const CaseRun run = run_case(s, def, [&](const std::string& what) { stages.push_back(what); });
  const CaseResults& c = run.results;
  EXPECT_EQ(c.scenario, &s);
  ASSERT_TRUE(c.correction.has_value());
  ASSERT_TRUE(c.monte_carlo.has_value());
  ASSERT_TRUE(c.fit.has_value());
  EXPECT_FALSE(c.posterior.has_value()) << "posterior_draws = 0 leaves the posterior out";
  EXPECT_TRUE(c.maps.has_value()) << run.maps_skipped;  // the IPTM test has an accelerometer at the CG
  // The event stage is sim::simulate_event itself: the same rest poses to the bit.
  const sim::EventResult alone = sim::simulate_event(s);
  ASSERT_EQ(c.event.vehicles.size(), alone.vehicles.size());
  for (std::size_t i = 0; i < alone.vehicles.size(); ++i) {
    EXPECT_EQ(c.event.vehicles[i].trajectory.rest_position_W_m, alone.vehicles[i].trajectory.rest_position_W_m);
    EXPECT_EQ(c.event.vehicles[i].trajectory.rest_heading_rad, alone.vehicles[i].trajectory.rest_heading_rad);
  }
  // The stages as they start: event, Monte Carlo, maps, then the fit's own progress.
  ASSERT_GE(stages.size(), 4u);
  EXPECT_EQ(stages[0], "the impact and the trajectories to rest");
  EXPECT_EQ(stages[1], "the Monte Carlo, 2000 trials per EDR and corridor");
  EXPECT_EQ(stages[2], "the EDR position maps");
  EXPECT_EQ(stages[3].rfind("the fit, ", 0), 0u) << stages[3];
  EXPECT_LE(c.fit->result.evaluations, 40);
}

TEST(CaseRun, AnUnknownFitVariantIsAnInputError) {
  const scenario::Scenario s = small_iptm();
  CaseRunDef def = case_run_defaults();
  def.fit_variant = "no-such-variant";
  EXPECT_THROW(run_case(s, def), InputError);
}

TEST(CaseRun, DefaultsAreTheDocumentedOnes) {
  const CaseRunDef d = case_run_defaults();
  EXPECT_EQ(d.fit_variant, "");
  EXPECT_FALSE(d.posterior_draws.has_value());
  EXPECT_EQ(d.crashfit_version, "");
}

}  // namespace report_case_run_test
}  // namespace crashfit::report

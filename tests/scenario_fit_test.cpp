// [fit] (scenario/src/fit.cpp): parameters with their bounds and priors, targets with their
// tolerances in the unit their kind implies, the algorithm settings and the variants, read in SI;
// each mistake refused at its key. (Which combinations make a fit: optimizer/src/fit_problem.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_fit_test {

using namespace fixture;

const std::string kFit = R"(
[fit]
global = "MLSL"
local = "LN_SBPLX"
profile = "fixed"
max_evaluations = 500
global_share = 0.25

[[fit.parameters]]
parameter = "speed"
vehicle = "a"
initial = "20 mph"
bounds = ["10 mph", "30 mph"]

[[fit.parameters]]
parameter = "restitution"
initial = 0.15
bounds = [0.0, 0.5]
prior = "normal"
prior_mean = 0.2
prior_sd = 0.05
prior_source = "crash tests"

[[fit.parameters]]
parameter = "steer"
vehicle = "a"
wheel = "front"
initial = "0 deg"
bounds = ["-10 deg", "10 deg"]

[[fit.targets]]
target = "bound"
vehicle = "a"
quantity = "time_to_rest"
upper = "3 s"
tolerance = "0.1 s"

[[fit.targets]]
target = "impact_point"
vehicle = "a"
crush = "contact"
point = "max_crush"
tolerance = "2 in"

[fit.variants.lab]
description = "with the rate gyro"

[[fit.variants.lab.targets]]
target = "domega"
vehicle = "b"
domega = "100 deg/s"
tolerance = "10 deg/s"
)";

TEST(Fit, ParametersTargetsSettingsAndVariantsInSi) {
  const Scenario s = parse_scenario(kBase + kFit, "test.toml");
  ASSERT_TRUE(s.fit);
  const FitSpec& f = *s.fit;
  EXPECT_EQ(f.global, FitGlobalAlgorithm::Mlsl);
  EXPECT_EQ(f.local, FitLocalAlgorithm::Sbplx);
  EXPECT_EQ(f.profile, FitProfileMode::Fixed);
  EXPECT_EQ(f.max_evaluations, 500);
  EXPECT_EQ(f.global_share, 0.25);
  ASSERT_EQ(f.parameters.size(), 3u);
  EXPECT_EQ(f.parameters[0].kind, FitParameterKind::Speed);
  expect_rel(f.parameters[0].initial, 20 * kMph_mps, "speed initial");
  expect_rel(f.parameters[0].upper, 30 * kMph_mps, "speed upper");
  EXPECT_EQ(f.parameters[0].prior.kind, FitPriorKind::Uniform);
  EXPECT_EQ(f.parameters[1].kind, FitParameterKind::Restitution);
  EXPECT_EQ(f.parameters[1].prior.kind, FitPriorKind::Normal);
  EXPECT_EQ(f.parameters[1].prior.mean, 0.2);
  EXPECT_EQ(f.parameters[1].prior.sd, 0.05);
  EXPECT_EQ(f.parameters[1].prior.source, "crash tests");
  EXPECT_EQ(f.parameters[2].wheel, kFitFrontWheels);
  expect_rel(f.parameters[2].lower, -10 * kDeg_rad, "steer lower");
  ASSERT_EQ(f.targets.size(), 2u);
  EXPECT_EQ(f.targets[0].kind, FitTargetKind::Bound);
  EXPECT_EQ(f.targets[0].quantity, FitBoundQuantity::TimeToRest);
  EXPECT_EQ(f.targets[0].upper, 3.0);
  EXPECT_FALSE(f.targets[0].lower.has_value());
  expect_rel(*f.targets[0].tolerance, 0.1, "bound tolerance in s");
  EXPECT_EQ(f.targets[1].point, CrushPoint::MaxCrush);
  expect_rel(*f.targets[1].tolerance, 2 * kIn_m, "impact point tolerance in m");
  ASSERT_EQ(f.variants.size(), 1u);
  EXPECT_EQ(f.variants[0].name, "lab");
  ASSERT_EQ(f.variants[0].targets.size(), 1u);
  expect_rel(*f.variants[0].targets[0].domega_radps, 100 * kDeg_rad, "variant domega");
  expect_rel(*f.variants[0].targets[0].tolerance, 10 * kDeg_rad, "variant tolerance in rad/s");
}

TEST(ScenarioErrors, Fit) {
  const std::string text = kBase + kFit;
  expect_error(with(text, "parameter = \"speed\"", "parameter = \"sped\""), line_starting(text, "parameter = \"speed\""),
               "fit.parameters[0].parameter", {"did you mean \"speed\"?"});
  expect_error(with(text, "point = \"max_crush\"", "point = \"middle\""), line_starting(text, "point ="), "fit.targets[1].point",
               {"expected one of \"centroid\", \"max_crush\""});
  expect_error(with(text, "prior_sd = 0.05\n", ""), line_starting(text, "[[fit.parameters]]") + 6, "fit.parameters[1].prior_sd",
               {"missing required key"});
  expect_error(with(text, "global_share = 0.25", "global_share = 1.5"), line_starting(text, "global_share"), "fit.global_share",
               {"(0, 1]"});
  expect_error(with(text, "max_evaluations = 500", "max_evaluations = 0"), line_starting(text, "max_evaluations"),
               "fit.max_evaluations", {"[1, 1000000]"});
  expect_error(with(text, "tolerance = \"0.1 s\"", "tolerance = \"0.1 m\""), line_starting(text, "tolerance = \"0.1 s\""),
               "fit.targets[0].tolerance", {"wrong dimension"});
  expect_error(with(text, "\n[[fit.variants.lab.targets]]", "\n[[fit.variants.other.targets]]"),
               line_starting(text, "[fit.variants.lab]"), "fit.variants.lab", {"the variant adds nothing"});
}

}  // namespace scenario_fit_test
}  // namespace crashfit::scenario

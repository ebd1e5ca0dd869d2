// [uncertainty.cuts] (scenario/src/cuts.cpp): the sampling ranges read in SI, the tolerances only
// when given, and each malformed range refused at its key with what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_cuts_test {

using namespace fixture;

const std::string kCuts = R"(
[uncertainty.cuts]
samples = 500
dv1 = ["2 mph", "12 mph"]
dv1_direction = ["-110 deg", "-50 deg"]
tolerance_displacement = "1 ft"
tolerance_rotation = "5 deg"
)";

TEST(Cuts, RangesAndTolerancesInSi) {
  const Scenario s = parse_scenario(kBase + kCuts, "test.toml");
  ASSERT_TRUE(s.uncertainty && s.uncertainty->cuts);
  const CutsSpec& c = *s.uncertainty->cuts;
  EXPECT_EQ(c.samples, 500u);
  expect_rel(c.dv1_mps[0], 2 * kMph_mps, "dv1 lo");
  expect_rel(c.dv1_mps[1], 12 * kMph_mps, "dv1 hi");
  expect_rel(c.dv1_direction_rad[0], -110 * kDeg_rad, "direction lo");
  expect_rel(c.dv1_direction_rad[1], -50 * kDeg_rad, "direction hi");
  expect_rel(*c.tolerance_displacement_m, kFt_m, "tolerance_displacement");
  expect_rel(*c.tolerance_rotation_rad, 5 * kDeg_rad, "tolerance_rotation");
  EXPECT_FALSE(c.domega2_radps.has_value());
  EXPECT_FALSE(c.tolerance_position_m.has_value());
  EXPECT_FALSE(c.tolerance_heading_rad.has_value());
}

TEST(ScenarioErrors, Cuts) {
  const std::string text = kBase + kCuts;
  const int dv1 = line_starting(text, "dv1 =");
  const int direction = line_starting(text, "dv1_direction");
  expect_error(with(text, "samples = 500", "samples = 0"), line_starting(text, "samples"), "uncertainty.cuts.samples",
               {"samples must lie from 1 to 10000000"});
  expect_error(with(text, "samples = 500", "samples = \"500\""), line_starting(text, "samples"), "uncertainty.cuts.samples",
               {"wrong type", "whole number"});
  expect_error(with(text, "[\"2 mph\", \"12 mph\"]", "[\"12 mph\", \"2 mph\"]"), dv1, "uncertainty.cuts.dv1", {"an empty range"});
  expect_error(with(text, "[\"2 mph\", \"12 mph\"]", "[\"-2 mph\", \"12 mph\"]"), dv1, "uncertainty.cuts.dv1", {"magnitude"});
  expect_error(with(text, "[\"2 mph\", \"12 mph\"]", "[\"2 mph\"]"), dv1, "uncertainty.cuts.dv1", {"[lo, hi]"});
  expect_error(with(text, "[\"-110 deg\", \"-50 deg\"]", "[\"-200 deg\", \"200 deg\"]"), direction,
               "uncertainty.cuts.dv1_direction", {"more than a full turn"});
  expect_error(with(text, "dv1_direction = [\"-110 deg\", \"-50 deg\"]\n", ""), line_starting(text, "[uncertainty.cuts]"),
               "uncertainty.cuts.dv1_direction", {"missing required key"});
  expect_error(with(text, "tolerance_rotation = \"5 deg\"", "tolerance_rotation = \"0 deg\""), line_starting(text, "tolerance_rotation"),
               "uncertainty.cuts.tolerance_rotation", {"must be positive"});
  expect_error(with(text, "samples = 500", "sample = 500"), line_starting(text, "samples"), "uncertainty.cuts.sample",
               {"unknown key", "did you mean \"samples\"?"});
}

}  // namespace scenario_cuts_test
}  // namespace crashfit::scenario

// [trajectory] (scenario/src/trajectory_settings.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_trajectory_settings_test {

using namespace fixture;

// [trajectory]: the given choices are read, the others stay unset.
TEST(InlineScenario, Trajectory) {
  const Scenario s = parse_scenario(with_trajectory(kBase), "test.toml");
  EXPECT_EQ(s.trajectory.tire_model, TireModel::Brush);
  EXPECT_EQ(s.trajectory.load_transfer, true);
  EXPECT_EQ(s.trajectory.rtol, 1e-7);
  EXPECT_EQ(s.trajectory.max_time_s, 20.0);
  EXPECT_FALSE(s.trajectory.atol.has_value());
}

TEST(ScenarioErrors, Trajectory) {
  const std::string text = with_trajectory(kBase);
  expect_error(with(text, "max_time = \"20 s\"", "max_time = \"20 m\""), line_starting(text, "max_time"), "trajectory.max_time",
               {"time"});
  expect_error(with(text, "tire_model = \"brush\"", "tire_model = \"magic\""), line_starting(text, "tire_model"),
               "trajectory.tire_model", {"\"linear\"", "\"brush\""});
}

}  // namespace scenario_trajectory_settings_test
}  // namespace crashfit::scenario

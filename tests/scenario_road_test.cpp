// [road] (scenario/src/road.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/mirror.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_road_test {

using namespace fixture;
using test::mirrored;

// [road]: the friction outside the zones, a zone and an obstacle, and the mirror image's zone.
TEST(InlineScenario, Road) {
  const Scenario s = parse_scenario(with_trajectory(kBase), "test.toml");
  ASSERT_TRUE(s.road);
  EXPECT_EQ(s.road->friction, 0.75);
  ASSERT_EQ(s.road->zones.size(), 1u);
  EXPECT_EQ(s.road->zones[0].friction, 0.4);
  EXPECT_EQ(s.road->zones[0].polygon_W_m.size(), 4u);
  expect_rel(s.road->zones[0].polygon_W_m[2].y(), 20.0, "zone vertex");
  ASSERT_EQ(s.road->obstacles.size(), 1u);
  // The mirror image flips polygons.
  const Scenario m = mirrored(s);
  expect_rel(m.road->zones[0].polygon_W_m[2].y(), -20.0, "mirrored zone vertex");
}

TEST(ScenarioErrors, Road) {
  const std::string text = with_trajectory(kBase);
  expect_error(with(text, "friction = 0.75", "friction = \"0.75\""), line_starting(text, "friction = 0.75"), "road.friction",
               {"bare number"});
  expect_error(with(text, "friction = 0.4", "friction = 0"), line_starting(text, "friction = 0.4"), "road.zones[0].friction",
               {"(0, 2]"});
  expect_error(with(text, ", [\"50 m\", \"20 m\"], [\"0 m\", \"20 m\"]", ""), line_starting(text, "polygon = [[\"0 m\", \"5 m\"]"),
               "road.zones[0].polygon", {"at least 3"});
}

}  // namespace scenario_road_test
}  // namespace crashfit::scenario

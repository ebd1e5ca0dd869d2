// [impact] (scenario/src/impact.cpp): fixed objects, departure directions, the impulse model's keys,
// a centroid taken from a crush profile, and the checks of restitution and the vehicle references.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/mirror.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_impact_test {

using namespace fixture;
using test::mirrored;

// The keys of [impact.object]: a wall's two points, a pole's diameter in the file's unit, a polygon
// taken from a [[road.obstacles]] entry by name.
TEST(InlineScenario, FixedObjects) {
  const std::string head = kHeaderAndCarA + R"(mass = "1500 kg"
length = "4.8 m"
wheelbase = "2.7 m"
cg_to_front_axle = "1.1 m"
yaw_inertia = "2500 kg*m^2"

[impact]
vehicle_1 = "a"
restitution = 0.1

[impact.object]
name = "o"
)";
  {
    const Scenario s = parse_scenario(head + "kind = \"wall\"\nline = [[\"2 m\", \"-1 m\"], [\"2 m\", \"1 m\"]]\n", "t.toml");
    EXPECT_EQ(s.impact->object->kind, FixedObjectKind::Wall);
    EXPECT_EQ(s.impact->object->a_W_m, Vec2(2, -1));
    EXPECT_EQ(s.impact->object->b_W_m, Vec2(2, 1));
    EXPECT_FALSE(s.impact->centroid_1_given);
  }
  {
    const Scenario s = parse_scenario(head + "kind = \"pole\"\ncenter = [\"2 m\", \"0 m\"]\ndiameter = \"12 in\"\n", "t.toml");
    EXPECT_NEAR(s.impact->object->diameter_m, 0.3048, 1e-15);
  }
  {
    const Scenario s = parse_scenario(head + "kind = \"polygon\"\nobstacle = \"pier\"\n\n[road]\nfriction = 0.7\n\n[[road.obstacles]]\n"
                                             "name = \"pier\"\npolygon = [[\"2 m\", \"0 m\"], [\"3 m\", \"0 m\"], [\"3 m\", \"1 m\"]]\n",
                                      "t.toml");
    ASSERT_EQ(s.impact->object->polygon_W_m.size(), 3u);
    EXPECT_EQ(s.impact->object->polygon_W_m[1], Vec2(3, 0));
    EXPECT_EQ(s.impact->object->obstacle, "pier");
  }
  EXPECT_THROW(parse_scenario(head + "kind = \"tree\"\n", "t.toml"), InputError);
  EXPECT_THROW(parse_scenario(head + "kind = \"pole\"\ncenter = [\"2 m\", \"0 m\"]\ndiameter = \"0 m\"\n", "t.toml"), InputError);
}

// Appendix 1's departure directions: optional angles, in each vehicle's own frame; a wrong
// dimension names the key.
TEST(InlineScenario, DepartureDirections) {
  const std::string text =
      with(kBase, "restitution = 0.15\n", "restitution = 0.15\ndeparture_1 = \"-30 deg\"\ndeparture_2 = \"0.2 rad\"\n");
  const Scenario s = parse_scenario(text, "test.toml");
  ASSERT_TRUE(s.impact->departure_1_rad && s.impact->departure_2_rad);
  expect_rel(*s.impact->departure_1_rad, -30 * kDeg_rad, "departure_1");
  expect_rel(*s.impact->departure_2_rad, 0.2, "departure_2");
  const Scenario m = mirrored(s);
  expect_rel(*m.impact->departure_1_rad, 30 * kDeg_rad, "mirrored departure_1");
  expect_error(with(text, "\"-30 deg\"", "\"-30 ft\""), line_starting(text, "departure_1"), "impact.departure_1",
               {"angle"});
}

// The impulse-model keys of [impact]: the model, its ratio and friction cap, the normal, and each
// vehicle's pre-impact motion; vehicle 2 may be placed by its centroid, and the relative heading
// may come from the motions.
const std::string kMotions = R"(model = "full"
friction = 0.6
normal = "-90 deg"

[impact.motion_1]
position = ["0 m", "0 m"]
heading = "10 deg"
speed = "0 mph"
yaw_rate = "0 deg/s"

[impact.motion_2]
heading = "-80 deg"
velocity = ["0 m/s", "-12 m/s"]
yaw_rate = "5 deg/s"
)";

std::string with_motions(const std::string& base) {
  return with(with(base, "heading_2_in_1 = \"-90 deg\"\n", ""), "restitution = 0.15\n", "restitution = 0.15\n" + kMotions);
}

TEST(InlineScenario, ImpulseModelKeys) {
  const Scenario s = parse_scenario(with_motions(kBase), "test.toml");
  const ImpactSpec& im = *s.impact;
  EXPECT_EQ(im.model, ImpactModel::FullImpact);
  EXPECT_EQ(im.friction_cap, 0.6);
  expect_rel(*im.normal_in_1_rad, -90 * kDeg_rad, "normal");
  ASSERT_TRUE(im.motion_1 && im.motion_2);
  EXPECT_TRUE(im.motion_1->position_W_m.has_value());
  EXPECT_FALSE(im.motion_2->position_W_m.has_value());
  expect_rel(im.heading_2_in_1_rad, -90 * kDeg_rad, "derived from the motions: -80 - 10");
  expect_rel(im.motion_2->v_W_mps.y(), -12.0, "velocity");
  expect_rel(im.motion_2->yaw_rate_radps, 5 * kDeg_rad, "yaw rate");
  const Scenario m = mirrored(s);
  expect_rel(m.impact->motion_2->v_W_mps.y(), 12.0, "mirrored velocity");
  expect_rel(*m.impact->normal_in_1_rad, 90 * kDeg_rad, "mirrored normal");
  // A speed is along the heading.
  const Scenario sp = parse_scenario(with(with_motions(kBase), "velocity = [\"0 m/s\", \"-12 m/s\"]", "speed = \"12 m/s\""), "test.toml");
  expect_rel(sp.impact->motion_2->v_W_mps.x(), 12.0 * std::cos(-80 * kDeg_rad), "speed along heading x");
  expect_rel(sp.impact->motion_2->v_W_mps.y(), 12.0 * std::sin(-80 * kDeg_rad), "speed along heading y");
  // "none" is an explicit absence of a friction cap.
  const Scenario none = parse_scenario(with(with_motions(kBase), "friction = 0.6", "friction = \"none\""), "test.toml");
  EXPECT_TRUE(std::isinf(*none.impact->friction_cap));
}

TEST(ScenarioErrors, ImpulseModelKeys) {
  const std::string text = with_motions(kBase);
  expect_error(with(text, "model = \"full\"", "model = \"pcrash\""), line_starting(text, "model"), "impact.model",
               {"\"full\"", "\"ratio\"", "\"isotropic\""});
  expect_error(with(text, "model = \"full\"", "model = \"ratio\""), line_starting(text, "[impact]"), "impact.impulse_ratio",
               {"P_t/P_n"});
  expect_error(with(text, "friction = 0.6", "friction = -0.1"), line_starting(text, "friction"), "impact.friction",
               {">= 0"});
  expect_error(with(text, "friction = 0.6", "friction = \"lots\""), line_starting(text, "friction"), "impact.friction",
               {"\"none\""});
  expect_error(with(text, "heading = \"10 deg\"\n", ""), line_starting(text, "[impact.motion_1]"), "impact.motion_1.heading",
               {"angle"});
  expect_error(with(text, "position = [\"0 m\", \"0 m\"]\n", ""), line_starting(text, "[impact.motion_1]"),
               "impact.motion_1.position", {"length"});
  expect_error(with(text, "velocity = [\"0 m/s\", \"-12 m/s\"]", "velocity = [\"0 m/s\", \"-12 m/s\"]\nspeed = \"3 m/s\""),
               line_starting(text, "velocity"), "impact.motion_2.velocity", {"both speed and velocity"});
  expect_error(with(text, "yaw_rate = \"5 deg/s\"", "yaw_rate = \"5 deg\""), line_starting(text, "yaw_rate = \"5"),
               "impact.motion_2.yaw_rate", {"angular rate"});
  // A given relative heading must agree with the motions.
  const std::string both = with(text, "restitution = 0.15\n", "restitution = 0.15\nheading_2_in_1 = \"-60 deg\"\n");
  expect_error(both, line_starting(both, "heading_2_in_1"), "impact.heading_2_in_1", {"disagrees"});
}

TEST(InlineScenario, CentroidFromCrushProfile) {
  const std::string text =
      with(kBase, "centroid_1 = [\"-8.2 ft\", \"1.46 ft\"]", "centroid_1 = { crush = \"contact\", point = \"max_crush\" }");
  const Scenario s = parse_scenario(text, "test.toml");
  ASSERT_TRUE(s.impact->centroid_1_crush);
  EXPECT_EQ(s.impact->centroid_1_crush->label, "contact");
  EXPECT_EQ(s.impact->centroid_1_crush->point, CrushPoint::MaxCrush);
  EXPECT_FALSE(s.impact->centroids_resolved);
  expect_error(with(text, "crush = \"contact\"", "crush = \"induced\""), line_starting(text, "centroid_1"),
               "impact.centroid_1", {"no crush profile labelled \"induced\"", "\"contact\""});
  expect_error(with(text, "point = \"max_crush\"", "point = \"middle\""), line_starting(text, "centroid_1"),
               "impact.centroid_1.point", {"\"max_crush\"", "\"centroid\""});
}

TEST(ScenarioErrors, RestitutionOutOfRange) {
  const std::string t1 = with(kBase, "restitution = 0.15", "restitution = 1.5");
  expect_error(t1, line_starting(t1, "restitution"), "impact.restitution",
               {"restitution must lie in [0, 1]", "1.5"});
  const std::string t2 = with(kBase, "restitution = 0.15", "restitution = -0.1");
  expect_error(t2, line_starting(t2, "restitution"), "impact.restitution", {"[0, 1]", "-0.1"});
  EXPECT_NO_THROW((void)parse_scenario(with(kBase, "restitution = 0.15", "restitution = 1"), "test.toml"));
  EXPECT_NO_THROW((void)parse_scenario(with(kBase, "restitution = 0.15", "restitution = 0"), "test.toml"));
}

TEST(ScenarioErrors, UnknownVehicleReferences) {
  const std::string t1 = with(kBase, "vehicle_2 = \"b\"", "vehicle_2 = \"bb\"");
  expect_error(t1, line_starting(t1, "vehicle_2"), "impact.vehicle_2",
               {"unknown vehicle \"bb\"", "\"a\", \"b\"", "did you mean \"b\"?"});
  const std::string t2 = with(kBase, "vehicle = \"a\"", "vehicle = \"chevy\"");
  expect_error(t2, line_starting(t2, "vehicle = "), "evidence.crush[0].vehicle",
               {"unknown vehicle \"chevy\""});
  const std::string t3 = with(kBase, "restitution = 0.15", "restitution = 0.15\nat_rest = \"z\"");
  expect_error(t3, line_starting(t3, "at_rest"), "impact.at_rest", {"unknown vehicle \"z\""});
}

TEST(ScenarioErrors, SameVehicleTwiceInImpact) {
  const std::string text = with(kBase, "vehicle_2 = \"b\"", "vehicle_2 = \"a\"");
  expect_error(text, line_starting(text, "vehicle_2"), "impact.vehicle_2",
               {"the same as vehicle_1", "two different vehicles"});
}

}  // namespace scenario_impact_test
}  // namespace crashfit::scenario

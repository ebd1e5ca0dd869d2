// [[vehicles]] (scenario/src/vehicles.cpp): mass from the axle weights, module-axes EDR readings
// rotated into vehicle axes, the wheels, and every check of the values that constrain each other.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <numbers>

#include "scenario/scenario.h"
#include "tests/support/mirror.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_vehicles_test {

using namespace fixture;
using test::mirrored;

// [vehicles.wheels]: what each wheel does after the impact, and its mirror image.
TEST(InlineScenario, Wheels) {
  const Scenario s = parse_scenario(with_trajectory(kBase), "test.toml");
  ASSERT_TRUE(s.vehicles[0].wheels);
  const auto& w = *s.vehicles[0].wheels;
  EXPECT_EQ(w[0].mode, WheelMode::FreeRolling);
  EXPECT_EQ(w[1].mode, WheelMode::Braked);
  EXPECT_EQ(w[1].brake_fraction, 0.3);
  expect_rel(w[1].steer_rad, 5 * kDeg_rad, "steer");
  EXPECT_EQ(w[2].mode, WheelMode::Locked);
  EXPECT_EQ(w[3].extra_drag, 0.2);
  EXPECT_FALSE(s.vehicles[1].wheels.has_value());
  // The mirror image swaps left and right wheels and flips steer angles.
  const Scenario m = mirrored(s);
  const auto& mw = *m.vehicles[0].wheels;
  EXPECT_EQ(mw[0].mode, WheelMode::Braked);
  expect_rel(mw[0].steer_rad, -5 * kDeg_rad, "mirrored steer");
  EXPECT_EQ(mw[3].mode, WheelMode::Locked);
}

TEST(ScenarioErrors, Wheels) {
  const std::string text = with_trajectory(kBase);
  expect_error(with(text, "rear_left = \"locked\"", "rear_left = \"skidding\""), line_starting(text, "rear_left"),
               "vehicles[0].wheels.rear_left", {"\"free\"", "\"locked\""});
  expect_error(with(text, "rear_left = \"locked\"\n", ""), line_starting(text, "[vehicles.wheels]"),
               "vehicles[0].wheels.rear_left", {"wheel state"});
  expect_error(with(text, "rear_left = \"locked\"", "rear_left = \"braked\""), line_starting(text, "rear_left"),
               "vehicles[0].wheels.rear_left", {"brake fraction"});
  expect_error(with(text, "brake = 0.3", "brake = 1.5"), line_starting(text, "front_right"),
               "vehicles[0].wheels.front_right.brake", {"(0, 1]"});
  expect_error(with(text, "front_left = \"free\"", "front_left = \"free\"\nmiddle = \"free\""), line_starting(text, "front_left") + 1,
               "vehicles[0].wheels.middle", {"unknown key"});
}

TEST(InlineScenario, MassFromAxleWeightsAlone) {
  const Scenario s = parse_scenario(with(kBase, "weight = \"2832 lbf\"\n", ""), "test.toml");
  expect_rel(s.vehicles[0].mass_kg, (1806.0 + 1026.0) * kLbf_N / kG, "mass = sum/g");
}

TEST(InlineScenario, ModuleAxesRotateIntoVehicleAxes) {
  // A trunk module mounted along −y (mounting yaw −90°) reads (24.19, 5.09) mph in its own
  // axes, which is (5.09, −24.19) mph in the vehicle's.
  const std::string text =
      with(kBase, "axes = \"vehicle\"\ndv = [\"5.09 mph\", \"-24.19 mph\"]",
           "axes = \"module\"\nmounting_yaw = \"-90 deg\"\ndv = [\"24.19 mph\", \"5.09 mph\"]");
  const Scenario s = parse_scenario(text, "test.toml");
  const EdrSpec& e = s.vehicles[0].edrs[0];
  EXPECT_EQ(e.axes, EdrAxes::Module);
  expect_rel(e.mounting_yaw_rad, -90 * kDeg_rad, "mounting yaw");
  expect_rel(e.dv_reading_mps.x(), 24.19 * kMph_mps, "reading x, as recorded");
  expect_rel(e.dv_reading_mps.y(), 5.09 * kMph_mps, "reading y, as recorded");
  EXPECT_NEAR(e.dv_A_B_mps.x(), 5.09 * kMph_mps, 1e-12);
  EXPECT_NEAR(e.dv_A_B_mps.y(), -24.19 * kMph_mps, 1e-12);

  // A cabin module along +y: module (−5.73, 0) is vehicle (0, −5.73).
  const Scenario s2 =
      parse_scenario(with(text, "mounting_yaw = \"-90 deg\"\ndv = [\"24.19 mph\", \"5.09 mph\"]",
                          "mounting_yaw = \"90 deg\"\ndv = [\"-5.73 mph\", \"0 mph\"]"),
                     "test.toml");
  EXPECT_NEAR(s2.vehicles[0].edrs[0].dv_A_B_mps.x(), 0.0, 1e-12);
  EXPECT_NEAR(s2.vehicles[0].edrs[0].dv_A_B_mps.y(), -5.73 * kMph_mps, 1e-12);
}

TEST(ScenarioErrors, MissingEdrReading) {
  const std::string text = with(kBase, "dv = [\"5.09 mph\", \"-24.19 mph\"]\n", "");
  expect_error(text, line_starting(text, "[[vehicles.edrs]]"), "vehicles[0].edrs[0].dv",
               {"missing EDR reading", "EDR \"A\"", "speeds", "mph"});
}

TEST(ScenarioErrors, NonPositiveMassAndLengths) {
  const std::string t1 = with(kBase, "mass = \"1700 kg\"", "mass = \"0 kg\"");
  expect_error(t1, line_starting(t1, "mass"), "vehicles[1].mass", {"mass must be positive", "\"0 kg\""});
  const std::string t2 = with(kBase, "weight = \"2832 lbf\"", "weight = \"-2832 lbf\"");
  expect_error(t2, line_starting(t2, "weight"), "vehicles[0].weight",
               {"weight must be positive", "\"-2832 lbf\""});
  const std::string t3 = with(kBase, "length = \"190 in\"", "length = \"-190 in\"");
  expect_error(t3, line_starting(t3, "length"), "vehicles[0].length",
               {"length must be positive", "\"-190 in\""});
  const std::string t4 = with(kBase, "length = \"23 in\"", "length = \"0 in\"");
  expect_error(t4, line_starting(t4, "length = \"0 in\""), "evidence.crush[0].length",
               {"crush length L must be positive", "\"0 in\""});
  const std::string t5 = with(kBase, "rear_axle_weight = \"1026 lbf\"", "rear_axle_weight = \"0 lbf\"");
  expect_error(t5, line_starting(t5, "rear_axle_weight"), "vehicles[0].rear_axle_weight",
               {"must be positive"});
  const std::string t6 = with(kBase, "\"16.5 in\", \"8 in\"]", "\"16.5 in\", \"-8 in\"]");
  expect_error(t6, line_starting(t6, "depths"), "evidence.crush[0].depths[2]",
               {"crush depth must be zero or positive", "\"-8 in\""});
}

TEST(ScenarioErrors, MassAndWeightChoices) {
  const std::string t1 = with(kBase, "mass = \"1700 kg\"", "mass = \"1700 kg\"\nweight = \"3700 lbf\"");
  expect_error(t1, line_starting(t1, "mass"), "vehicles[1].mass", {"both weight", "and mass", "exactly one"});
  const std::string t2 = with(kBase, "mass = \"1700 kg\"\n", "");
  expect_error(t2, 22, "vehicles[1]", {"missing mass", "weight", "mass"});
  const std::string t3 = with(kBase, "weight = \"2832 lbf\"", "weight = \"1284.6 kg\"");
  expect_error(t3, line_starting(t3, "weight"), "vehicles[0].weight",
               {"wrong dimension", "is a mass", "force", "lbf"});
}

TEST(ScenarioErrors, InconsistentAxleWeights) {
  const std::string text = with(kBase, "rear_axle_weight = \"1026 lbf\"", "rear_axle_weight = \"1126 lbf\"");
  expect_error(
      text, line_starting(text, "front_axle_weight"), "vehicles[0].front_axle_weight",
      {"inconsistent axle weights", "\"1806 lbf\"", "\"1126 lbf\"", "\"2832 lbf\"", "3.53 %", "within 1 %"});
  // Within 1 % is accepted: 2832 vs 2806 differ by 0.92 %.
  EXPECT_NO_THROW((void)parse_scenario(
      with(kBase, "rear_axle_weight = \"1026 lbf\"", "rear_axle_weight = \"1000 lbf\""), "test.toml"));
}

TEST(ScenarioErrors, CgPositionChoices) {
  const std::string t1 = with(kBase, "cg_to_front_axle = \"1.2 m\"", "cg_to_front_axle = \"3 m\"");
  expect_error(t1, line_starting(t1, "cg_to_front_axle"), "vehicles[1].cg_to_front_axle",
               {"CG outside the wheelbase", "\"3 m\"", "\"2.8 m\""});
  const std::string t2 = with(kBase, "cg_to_front_axle = \"1.2 m\"", "cg_to_front_axle = \"-0.1 m\"");
  expect_error(t2, line_starting(t2, "cg_to_front_axle"), "vehicles[1].cg_to_front_axle",
               {"CG outside the wheelbase"});
  const std::string t3 = with(kBase, "rear_axle_weight = \"1026 lbf\"\n", "");
  expect_error(t3, line_starting(t3, "front_axle_weight"), "vehicles[0].front_axle_weight",
               {"axle weights come in pairs", "rear_axle_weight is missing"});
  const std::string t4 =
      with(kBase, "length = \"190 in\"", "length = \"190 in\"\ncg_to_front_axle = \"38 in\"");
  expect_error(t4, line_starting(t4, "cg_to_front_axle"), "vehicles[0].cg_to_front_axle",
               {"both the axle weights and cg_to_front_axle"});
  const std::string t5 = with(kBase, "cg_to_front_axle = \"1.2 m\"\n", "");
  expect_error(t5, 22, "vehicles[1]", {"missing CG position", "cg_to_front_axle", "front_axle_weight"});
}

TEST(ScenarioErrors, WheelbaseNotShorterThanLength) {
  const std::string text = with(kBase, "wheelbase = \"107 in\"", "wheelbase = \"190 in\"");
  expect_error(text, line_starting(text, "wheelbase"), "vehicles[0].wheelbase",
               {"wheelbase \"190 in\" must be shorter than the length \"190 in\""});
}

TEST(ScenarioErrors, BodyPlacementAndTracks) {
  const std::string t1 =
      with(kBase, "length = \"190 in\"", "length = \"190 in\"\nfront_bumper_to_cg = \"200 in\"");
  expect_error(t1, line_starting(t1, "front_bumper_to_cg"), "vehicles[0].front_bumper_to_cg",
               {"must be less than the length", "\"200 in\""});
  const std::string t2 =
      with(kBase, "length = \"190 in\"",
           "length = \"190 in\"\nfront_bumper_to_cg = \"80 in\"\nfront_overhang = \"40 in\"");
  expect_error(t2, line_starting(t2, "front_bumper_to_cg"), "vehicles[0].front_bumper_to_cg",
               {"both front_overhang", "at most one"});
  const std::string t3 =
      with(kBase, "length = \"190 in\"", "length = \"190 in\"\nfront_bumper_to_cg = \"30 in\"");
  expect_error(t3, line_starting(t3, "front_bumper_to_cg"), "vehicles[0].front_bumper_to_cg",
               {"behind the front axle"});
  const std::string t4 = with(kBase, "width = \"1.8 m\"", "width = \"1.8 m\"\ntrack_front = \"1.9 m\"");
  expect_error(t4, line_starting(t4, "track_front"), "vehicles[1].track_front",
               {"track_front \"1.9 m\" must not exceed the width \"1.8 m\""});
  const std::string t5 = with(kBase, "width = \"1.8 m\"", "width = \"0 m\"");
  expect_error(t5, line_starting(t5, "width"), "vehicles[1].width", {"width must be positive"});
}

TEST(ScenarioErrors, EdrAxesAndMountingYaw) {
  // With axes = "vehicle" a mounting yaw records the module's orientation and leaves the reading
  // as it is.
  const std::string t1 = with(kBase, "axes = \"vehicle\"", "axes = \"vehicle\"\nmounting_yaw = \"-90 deg\"");
  const Scenario s1 = parse_scenario(t1, "test.toml");
  EXPECT_TRUE(s1.vehicles[0].edrs[0].mounting_known);
  expect_rel(s1.vehicles[0].edrs[0].mounting_yaw_rad, -90 * kDeg_rad, "mounting yaw");
  expect_rel(s1.vehicles[0].edrs[0].dv_A_B_mps.y(), -24.19 * kMph_mps, "reading not rotated");
  expect_error(with(t1, "\"-90 deg\"", "\"-90 mph\""), line_starting(t1, "mounting_yaw"), "vehicles[0].edrs[0].mounting_yaw",
               {"angle"});
  const std::string t2 = with(kBase, "axes = \"vehicle\"", "axes = \"module\"");
  expect_error(t2, line_starting(t2, "[[vehicles.edrs]]"), "vehicles[0].edrs[0].mounting_yaw",
               {"missing required key \"mounting_yaw\"", "axes = \"module\"", "deg"});
}

}  // namespace scenario_vehicles_test
}  // namespace crashfit::scenario

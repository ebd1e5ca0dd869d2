// [evidence] (scenario/src/evidence.cpp): every kind of evidence table is checked where it is read.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_evidence_test {

using namespace fixture;

TEST(ScenarioErrors, EvidenceTables) {
  const std::string good =
      with(kBase, "[[evidence.crush]]",
           "[[evidence.accelerometer]]\nid = \"cg\"\nvehicle = \"a\"\nposition = [\"0 ft\", \"0 ft\"]\nframe "
           "= \"local\"\n"
           "dv = [\"1 mph\", \"-6 mph\"]\nuncertainty = [\"0.3 mph\", \"0.2 mph\"]\nsource = \"lab\"\n\n"
           "[[evidence.impact_speed]]\nvehicle = \"b\"\nspeed = \"27 mph\"\nsource = \"GPS\"\n\n"
           "[[evidence.rest]]\nvehicle = \"a\"\nposition = [\"10 m\", \"-2 m\"]\nheading = \"45 "
           "deg\"\nsource = \"survey\"\n\n"
           "[[evidence.crush]]");
  const Scenario s = parse_scenario(good, "test.toml");
  ASSERT_EQ(s.evidence.accelerometers.size(), 1u);
  EXPECT_EQ(s.evidence.accelerometers[0].id, "cg");
  ASSERT_EQ(s.evidence.rests.size(), 1u);
  EXPECT_EQ(*s.evidence.rests[0].position_W_m, Vec2(10.0, -2.0));
  expect_rel(*s.evidence.rests[0].heading_rad, 45 * kDeg_rad, "rest heading");

  const std::string t1 =
      with(good, "uncertainty = [\"0.3 mph\", \"0.2 mph\"]", "uncertainty = [\"0.3 mph\", \"-0.2 mph\"]");
  expect_error(t1, line_starting(t1, "uncertainty"), "evidence.accelerometer[0].uncertainty[1]",
               {"uncertainty (±) must be zero or positive", "\"-0.2 mph\""});
  const std::string t2 = with(good, "frame = \"local\"", "frame = \"earth\"");
  expect_error(t2, line_starting(t2, "frame"), "evidence.accelerometer[0].frame", {"\"local\", \"global\""});
  const std::string t3 = with(good, "speed = \"27 mph\"", "speed = \"-27 mph\"");
  expect_error(t3, line_starting(t3, "speed"), "evidence.impact_speed[0].speed",
               {"impact speed must be zero or positive", "\"-27 mph\""});
  const std::string t4 = with(good, "heading = \"45 deg\"", "heading = \"45 deg/s\"");
  expect_error(t4, line_starting(t4, "heading = "), "evidence.rest[0].heading",
               {"wrong dimension", "angular rate", "angle"});
}

}  // namespace scenario_evidence_test
}  // namespace crashfit::scenario

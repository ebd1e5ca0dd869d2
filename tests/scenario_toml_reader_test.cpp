// The typed TOML reader (scenario/src/toml_reader.cpp): every kind of mistake in a value (unknown
// key, missing key, wrong type, missing or unknown unit, wrong dimension, non-finite number, invalid
// id or choice, wrong array length) is an InputError naming file, line, key, value and what was
// expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_toml_reader_test {

using namespace fixture;

TEST(ScenarioErrors, UnknownKeyWithSuggestion) {
  const std::string text = with(kBase, "length = \"190 in\"", "lenght = \"190 in\"");
  expect_error(text, line_starting(text, "lenght"), "vehicles[0].lenght",
               {"unknown key \"lenght\" in [[vehicles]]", "did you mean \"length\"?",
                "Allowed keys: id, name", "wheelbase", "yaw_inertia"});
}

TEST(ScenarioErrors, UnknownKeyWithoutSuggestion) {
  const std::string text = with(kBase, "restitution = 0.15", "restitution = 0.15\ncolour = \"red\"");
  try {
    (void)parse_scenario(text, "test.toml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "impact.colour");
    EXPECT_EQ(e.where().line, line_starting(text, "colour"));
    EXPECT_NE(e.message().find("unknown key \"colour\" in [impact]"), std::string::npos) << e.what();
    EXPECT_EQ(e.message().find("did you mean"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("restitution"), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrors, UnknownTableAndEdrKey) {
  const std::string t1 = with(kBase, "[[evidence.crush]]", "[[evidence.crushes]]");
  expect_error(t1, line_starting(t1, "[[evidence.crushes]]"), "evidence.crushes",
               {"unknown key \"crushes\" in [evidence]", "did you mean \"crush\"?"});
  const std::string t2 = with(kBase, "axes = \"vehicle\"", "axis = \"vehicle\"");
  expect_error(t2, line_starting(t2, "axis"), "vehicles[0].edrs[0].axis",
               {"unknown key \"axis\" in [[vehicles.edrs]]", "did you mean \"axes\"?"});
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  const std::string t1 = with(kBase, "wheelbase = \"107 in\"\n", "");
  expect_error(t1, 6, "vehicles[0].wheelbase",
               {"missing required key \"wheelbase\" in [[vehicles]]", "a length such as", kLengthUnits});
  const std::string t2 = with(kBase, "restitution = 0.15\n", "");
  expect_error(t2, line_starting(t2, "[impact]"), "impact.restitution",
               {"missing required key \"restitution\"", "bare number", "0.15"});
  const std::string t3 = with(kBase, "yaw_inertia = \"estimate\"\n", "");
  expect_error(t3, 6, "vehicles[0].yaw_inertia",
               {"missing required key \"yaw_inertia\"", "\"estimate\"", "slug*ft^2"});
  const std::string t4 = with(kBase, "seed = 1\n", "");
  expect_error(t4, 1, "scenario.seed", {"missing required key \"seed\"", "non-negative integer"});
  const std::string t5 = with(kBase, "source = \"hand\"\n", "");
  expect_error(t5, line_starting(t5, "[[evidence.crush]]"), "evidence.crush[0].source",
               {"missing required key \"source\" in [[evidence.crush]]"});
}

TEST(ScenarioErrors, BareNumberWhereAQuantityIsExpected) {
  const std::string text = with(kBase, "length = \"190 in\"", "length = 190");
  expect_error(
      text, line_starting(text, "length = 190"), "vehicles[0].length",
      {"missing unit: expected a length such as \"190 in\"", kLengthUnits, "got the bare number 190"});
}

TEST(ScenarioErrors, StringWithoutUnit) {
  const std::string text = with(kBase, "length = \"190 in\"", "length = \"190\"");
  expect_error(text, line_starting(text, "length"), "vehicles[0].length",
               {"missing unit", "\"190\"", kLengthUnits, "such as \"190 in\""});
}

TEST(ScenarioErrors, WrongTomlType) {
  const std::string t1 = with(kBase, "name = \"Car A\"", "name = true");
  expect_error(t1, line_starting(t1, "name = true"), "vehicles[0].name",
               {"wrong type", "string", "got the boolean true"});
  const std::string t2 = with(kBase, "length = \"190 in\"", "length = [\"190 in\"]");
  expect_error(t2, line_starting(t2, "length"), "vehicles[0].length",
               {"wrong type", "a length", "got an array"});
  const std::string t3 = with(kBase, "position = [\"-7.8 ft\", \"-1.5 ft\"]", "position = \"-7.8 ft\"");
  expect_error(t3, line_starting(t3, "position"), "vehicles[0].edrs[0].position",
               {"wrong type", "an array of two lengths [x, y]", "got the string \"-7.8 ft\""});
  const std::string t4 = with(kBase, "restitution = 0.15", "restitution = \"0.15\"");
  expect_error(t4, line_starting(t4, "restitution"), "impact.restitution",
               {"wrong type", "bare number (no quotes, no unit)", "\"0.15\""});
  const std::string t5 = "impact = 3\n" + kBase.substr(0, kBase.find("[impact]")) +
                         kBase.substr(kBase.find("[[evidence.crush]]"));
  expect_error(t5, 1, "impact", {"wrong type", "a table [impact]", "got the bare number 3"});
}

TEST(ScenarioErrors, UnknownUnit) {
  const std::string text = with(kBase, "length = \"190 in\"", "length = \"190 furlong\"");
  expect_error(text, line_starting(text, "length"), "vehicles[0].length",
               {"unknown unit \"furlong\"", "\"190 furlong\"", kLengthUnits});
  const std::string t2 = with(kBase, "weight = \"2832 lbf\"", "weight = \"2832 lb\"");
  expect_error(t2, line_starting(t2, "weight"), "vehicles[0].weight", {"unknown unit \"lb\"", "lbf"});
}

TEST(ScenarioErrors, WrongDimension) {
  const std::string text = with(kBase, "length = \"190 in\"", "length = \"190 mph\"");
  expect_error(text, line_starting(text, "length"), "vehicles[0].length",
               {"wrong dimension", "\"190 mph\" is a speed", "length", kLengthUnits});
  const std::string t2 =
      with(kBase, "dv = [\"5.09 mph\", \"-24.19 mph\"]", "dv = [\"5.09 mph\", \"-24.19 ft\"]");
  expect_error(t2, line_starting(t2, "dv"), "vehicles[0].edrs[0].dv[1]",
               {"wrong dimension", "\"-24.19 ft\" is a length", "speed", "mph"});
}

TEST(ScenarioErrors, UnitOnDimensionlessValue) {
  const std::string text = with(kBase, "restitution = 0.15", "restitution = \"0.15 mph\"");
  expect_error(text, line_starting(text, "restitution"), "impact.restitution",
               {"a unit on a dimensionless value", "\"0.15 mph\"", "bare number"});
}

TEST(ScenarioErrors, NotFinite) {
  const std::string t1 = with(kBase, "restitution = 0.15", "restitution = nan");
  expect_error(t1, line_starting(t1, "restitution"), "impact.restitution", {"not a finite number", "nan"});
  const std::string t2 = with(kBase, "length = \"190 in\"", "length = inf");
  expect_error(t2, line_starting(t2, "length"), "vehicles[0].length",
               {"not a finite number", "inf", "length"});
  const std::string t3 = with(kBase, "dv = [\"5.09 mph\"", "dv = [\"nan mph\"");
  expect_error(t3, line_starting(t3, "dv"), "vehicles[0].edrs[0].dv[0]",
               {"not finite", "\"nan mph\"", "speed"});
  const std::string t4 =
      with(kBase, "centroid_2 = [\"2 m\", \"0.3 m\"]", "centroid_2 = [\"2 m\", \"inf ft\"]");
  expect_error(t4, line_starting(t4, "centroid_2"), "impact.centroid_2[1]", {"not finite", "\"inf ft\""});
  const std::string t5 = with(kBase, "length = \"190 in\"", "length = \"1e400 in\"");
  expect_error(t5, line_starting(t5, "length"), "vehicles[0].length", {"not finite", "1e400"});
}

TEST(ScenarioErrors, InvalidIdAndChoice) {
  const std::string t1 = with(kBase, "id = \"a\"", "id = \"car a\"");
  expect_error(t1, 7, "vehicles[0].id", {"invalid id \"car a\"", "A-Z, a-z, 0-9, _ and -"});
  const std::string t2 = with(kBase, "units = \"si\"", "units = \"imperial\"");
  expect_error(t2, 3, "scenario.units", {"invalid value \"imperial\"", "\"us\", \"si\""});
  const std::string t3 = with(kBase, "side = \"right\"", "side = \"rightside\"");
  expect_error(t3, line_starting(t3, "side"), "evidence.crush[0].side",
               {"\"front\", \"rear\", \"left\", \"right\""});
  const std::string t4 = with(kBase, "seed = 1", "seed = -1");
  expect_error(t4, 4, "scenario.seed", {"non-negative integer", "-1"});
  const std::string t5 = with(kBase, "seed = 1", "seed = 1.5");
  expect_error(t5, 4, "scenario.seed", {"non-negative integer", "1.5"});
}

TEST(ScenarioErrors, ArraysOfTheWrongLength) {
  const std::string t1 = with(kBase, "position = [\"-7.8 ft\", \"-1.5 ft\"]", "position = [\"-7.8 ft\"]");
  expect_error(t1, line_starting(t1, "position"), "vehicles[0].edrs[0].position",
               {"wrong number of entries", "an array of two lengths [x, y]", "got an array of 1 entry"});
  const std::string t2 = with(kBase, "centroid_1 = [\"-8.2 ft\", \"1.46 ft\"]",
                              "centroid_1 = [\"-8.2 ft\", \"1.46 ft\", \"0 ft\"]");
  expect_error(t2, line_starting(t2, "centroid_1"), "impact.centroid_1",
               {"wrong number of entries", "got an array of 3 entries"});
  const std::string t3 = with(kBase, "depths = [\"13 in\", \"16.5 in\", \"8 in\"]", "depths = [\"13 in\"]");
  expect_error(t3, line_starting(t3, "depths"), "evidence.crush[0].depths",
               {"too few depths", "n >= 2", "got 1"});
  const std::string t4 = with(kBase, "\"16.5 in\", \"8 in\"]", "\"16.5 in\", 8]");
  expect_error(t4, line_starting(t4, "depths"), "evidence.crush[0].depths[2]", {"missing unit", "\"8 in\""});
}

}  // namespace scenario_toml_reader_test
}  // namespace crashfit::scenario

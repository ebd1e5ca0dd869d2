// The "did you mean" rule (units/suggest.h): a hint for every kind of misspelling a user makes, and
// none that would mislead.
#include "units/suggest.h"

#include <gtest/gtest.h>

namespace crashfit::units {
namespace units_suggest_test {

const std::vector<std::string> kTargetKeys = {"target", "vehicle", "tolerance_position", "tolerance_heading",
                                              "tolerance_displacement", "tolerance_rotation", "point", "crush",
                                              "dv", "domega", "quantity", "lower", "upper", "tolerance"};

TEST(EditDistance, LevenshteinWithAdjacentTranspositions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("lenght", "length"), 1u);  // one transposition
  EXPECT_EQ(edit_distance("mhp", "mph"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("wheel_base", "wheelbase"), 1u);
}

TEST(ClosestSpelling, TyposCaseSeparatorsAndHumps) {
  EXPECT_EQ(closest_spelling("lenght", {"length", "width"}), "length");
  EXPECT_EQ(closest_spelling("Length", {"length", "width"}), "length");
  EXPECT_EQ(closest_spelling("wheel_base", {"length", "wheelbase"}), "wheelbase");
  EXPECT_EQ(closest_spelling("cgHeight", {"cg_height", "width"}), "cg_height");
  EXPECT_EQ(closest_spelling("tolerance-heading", kTargetKeys), "tolerance_heading");
  EXPECT_EQ(closest_spelling("buik", {"chevy", "buick"}), "buick");
  EXPECT_EQ(closest_spelling("bb", {"a", "b"}), "b");
}

TEST(ClosestSpelling, AbbreviatedParts) {
  EXPECT_EQ(closest_spelling("tolerance_hdg", kTargetKeys), "tolerance_heading");
  EXPECT_EQ(closest_spelling("tolerance_disp", kTargetKeys), "tolerance_displacement");
  EXPECT_EQ(closest_spelling("tol_rotation", kTargetKeys), "tolerance_rotation");
  EXPECT_EQ(closest_spelling("tolerance_pos", kTargetKeys), "tolerance_position");
  EXPECT_EQ(closest_spelling("front_bumper_cg", {"front_bumper_to_cg", "front_overhang"}), "");  // parts differ in number
}

TEST(ClosestSpelling, NoMisleadingHint) {
  EXPECT_EQ(closest_spelling("A", {"B", "C"}), "");
  EXPECT_EQ(closest_spelling("xy", {"dv", "id"}), "");
  EXPECT_EQ(closest_spelling("colour", kTargetKeys), "");
  EXPECT_EQ(closest_spelling("tolerance_speed", kTargetKeys), "");  // "speed" abbreviates no part
  EXPECT_EQ(closest_spelling("anything", {}), "");
}

TEST(ClosestSpelling, NearestThenFirstListed) {
  EXPECT_EQ(closest_spelling("lowr", {"lower", "upper"}), "lower");
  EXPECT_EQ(closest_spelling("ab", {"abc", "abd"}), "abc");  // a tie: the first listed
}

}  // namespace units_suggest_test
}  // namespace crashfit::units

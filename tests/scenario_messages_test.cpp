// The words of the loader's messages (scenario/src/messages.cpp): a number is quoted as the file
// can write it (the shortest spelling that reads back to the same double), a user's string is
// quoted with its control characters escaped and cut at 80 characters, and the expected form of a
// quantity names a dimension, an example and the accepted units.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "messages.h"

namespace crashfit::scenario::detail {
namespace scenario_messages_test {

using units::Dimension;

TEST(Messages, NumbersReadBackExactly) {
  for (const double x : {0.1, 1.0 / 3.0, 2832.0, -7.8, 1e-300, 6.02214076e23}) {
    const std::string text = number_text(x);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;  // the round trip is exact
  }
  EXPECT_EQ(number_text(0.15), "0.15");  // the shortest spelling, not 0.1499999...
  EXPECT_EQ(number_text(2.0), "2");
  EXPECT_EQ(number_text(1.0 / 0.0), "inf");
  EXPECT_EQ(number_text(-1.0 / 0.0), "-inf");
  EXPECT_EQ(percent_text(0.1234), "12.34 %");
}

TEST(Messages, QuotedStringsStayOneReadableLine) {
  EXPECT_EQ(quote("mph"), "\"mph\"");
  EXPECT_EQ(quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(quote(std::string("x\ny\x7f", 4)), "\"x\\x0ay\\x7f\"");
  const std::string quoted = quote(std::string(200, 'a'));
  EXPECT_EQ(quoted, "\"" + std::string(80, 'a') + "...\"");  // 80 characters, then "..."
  EXPECT_EQ(join_quoted({"free", "braked"}), "\"free\", \"braked\"");
  EXPECT_EQ(join_quoted({}), "");
  EXPECT_EQ(a_or_an("angle"), "an angle");
  EXPECT_EQ(a_or_an("length"), "a length");
}

TEST(Messages, SuggestionsComeFromTheCandidates) {
  EXPECT_EQ(closest("wheelbse", {"wheelbase", "weight"}), "wheelbase");
  EXPECT_EQ(closest("zzzzzz", {"wheelbase", "weight"}), "");
}

TEST(Messages, ExpectedFormsNameUnitAndExample) {
  EXPECT_EQ(expected_quantity(Dimension::Length),
            "a length such as \"190 in\" (accepted units: " + units::accepted_units(Dimension::Length) + ")");
  EXPECT_EQ(expected_quantity(Dimension::Speed, "12"),
            "a speed such as \"12 mph\" (accepted units: " + units::accepted_units(Dimension::Speed) + ")");
  EXPECT_EQ(expected_vec2(Dimension::Length), "an array of two lengths [x, y] such as [\"-7.8 ft\", \"-1.5 ft\"] (accepted units: " +
                                                  units::accepted_units(Dimension::Length) + ")");
  EXPECT_EQ(expected_vec2(Dimension::Angle), "an array of two angles [x, y] such as [\"-90 deg\", \"-90 deg\"] (accepted units: " +
                                                 units::accepted_units(Dimension::Angle) + ")");
}

}  // namespace scenario_messages_test
}  // namespace crashfit::scenario::detail

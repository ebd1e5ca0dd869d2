#include "units/input_error.h"

#include <gtest/gtest.h>

#include <string>

#include "units/units.h"

namespace crashfit {
namespace units_input_error_test {

TEST(FormatLocation, AllParts) {
  EXPECT_EQ(format_location({"scenarios/x.toml", 12, "vehicles[0].weight"}),
            "scenarios/x.toml:12: vehicles[0].weight: ");
}

TEST(FormatLocation, UnknownPartsAreLeftOut) {
  EXPECT_EQ(format_location({"scenarios/x.toml", 0, "vehicles[0].weight"}),
            "scenarios/x.toml: vehicles[0].weight: ");
  EXPECT_EQ(format_location({"scenarios/x.toml", 12, ""}), "scenarios/x.toml:12: ");
  EXPECT_EQ(format_location({"scenarios/x.toml", 0, ""}), "scenarios/x.toml: ");
  EXPECT_EQ(format_location({"", 12, "seed"}), "line 12: seed: ");
  EXPECT_EQ(format_location({"", 12, ""}), "line 12: ");
  EXPECT_EQ(format_location({"", 0, "seed"}), "seed: ");
  EXPECT_EQ(format_location({}), "");
  EXPECT_EQ(format_location({"x.toml", -3, "seed"}), "x.toml: seed: ");
}

TEST(InputError, WhatIsLocationThenMessage) {
  const units::ParseResult r = units::parse_as("27 furlongs", units::Dimension::Speed);
  ASSERT_FALSE(r.ok());
  const InputError e({"scenarios/x.toml", 12, "vehicles[0].speed"}, r.message);
  EXPECT_EQ(std::string(e.what()),
            "scenarios/x.toml:12: vehicles[0].speed: unknown unit \"furlongs\" in \"27 furlongs\"; expected "
            "a speed in one of: m/s, km/h, kph, mph, ft/s, fps");
  EXPECT_EQ(e.message(), r.message);
  EXPECT_EQ(e.where().file, "scenarios/x.toml");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.where().key, "vehicles[0].speed");
}

TEST(InputError, NoLocation) {
  const InputError e({}, "bad value");
  EXPECT_EQ(std::string(e.what()), "bad value");
}

TEST(InputError, IsARuntimeError) {
  try {
    throw InputError({"a.toml", 3, "k"}, "m");
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "a.toml:3: k: m");
    return;
  }
  FAIL() << "not caught as std::runtime_error";
}

TEST(ComputationError, CarriesItsMessage) {
  const ComputationError e("singular matrix");
  EXPECT_EQ(std::string(e.what()), "singular matrix");
}

// A value in a message: quoted, control characters as \xNN, quotes and backslashes escaped only
// when asked, and a value longer than the limit cut with "..." (the scenario's messages escape and
// cut at 80, the spec table's at 60 without escaping).
TEST(QuoteForMessage, EscapesAndCuts) {
  EXPECT_EQ(quote_for_message("abc", 80, true), "\"abc\"");
  EXPECT_EQ(quote_for_message("a\"b\\c", 80, true), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(quote_for_message("a\"b", 80, false), "\"a\"b\"");
  EXPECT_EQ(quote_for_message(std::string("a\tb\x7f", 4), 80, false), "\"a\\x09b\\x7f\"");
  EXPECT_EQ(quote_for_message("abcdef", 4, true), "\"abcd...\"");
  EXPECT_EQ(quote_for_message("abcd", 4, true), "\"abcd\"");
  EXPECT_EQ(quote_for_message("", 4, true), "\"\"");
}

}  // namespace units_input_error_test
}  // namespace crashfit

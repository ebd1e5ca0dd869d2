#include "units/units.h"

#include "geom/frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/conversions.h"

namespace crashfit::units {
namespace units_units_test {

// The exact definitions the module must reproduce, written out independently of units.cpp.
using crashfit::test::kFt, crashfit::test::kIn, crashfit::test::kMph, crashfit::test::kLbf, crashfit::test::kSlug;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

double si(std::string_view text, Dimension d) {
  const ParseResult r = parse_as(text, d);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message;
  EXPECT_EQ(r.quantity.dimension, d) << text;
  return r.quantity.value_si;
}

// Parses `text` as a `d` (nullopt: as any quantity, parse_quantity), expects it to fail with `f`
// and its message to contain each of `parts`; returns the result for further checks.
ParseResult expect_failure(std::string_view text, std::optional<Dimension> d, ParseFailure f,
                           std::initializer_list<std::string_view> parts) {
  const ParseResult r = d ? parse_as(text, *d) : parse_quantity(text);
  EXPECT_EQ(r.failure, f) << '"' << text << '"';
  for (const std::string_view part : parts) EXPECT_TRUE(contains(r.message, std::string(part))) << r.message;
  return r;
}

const std::vector<Dimension> kDimensional = {
    Dimension::Length,      Dimension::Speed,        Dimension::Force,
    Dimension::Mass,        Dimension::YawInertia,   Dimension::Angle,
    Dimension::AngularRate, Dimension::Acceleration, Dimension::Time,
    Dimension::Impulse,     Dimension::Energy};

// --- Conversion factors -------------------------------------------------------------------------

TEST(UnitsFactors, Length) {
  EXPECT_EQ(si("7.8 ft", Dimension::Length), 7.8 * kFt);
  EXPECT_EQ(si("92.4 in", Dimension::Length), 92.4 * kIn);
  EXPECT_EQ(si("3 m", Dimension::Length), 3.0);
  EXPECT_DOUBLE_EQ(si("250 cm", Dimension::Length), 2.5);
  EXPECT_DOUBLE_EQ(si("1500 mm", Dimension::Length), 1.5);
  EXPECT_DOUBLE_EQ(si("1.2 km", Dimension::Length), 1200.0);
  // 12 in = 1 ft, from the definitions.
  EXPECT_DOUBLE_EQ(si("12 in", Dimension::Length), si("1 ft", Dimension::Length));
}

TEST(UnitsFactors, Speed) {
  EXPECT_EQ(si("27 mph", Dimension::Speed), 27 * 0.44704);
  EXPECT_NEAR(si("27 mph", Dimension::Speed), 12.07008, 1e-12);
  EXPECT_DOUBLE_EQ(si("36 km/h", Dimension::Speed), 10.0);
  EXPECT_DOUBLE_EQ(si("4.4 kph", Dimension::Speed), 4.4 / 3.6);
  EXPECT_EQ(si("4.4 kph", Dimension::Speed), si("4.4 km/h", Dimension::Speed));
  EXPECT_EQ(si("10 ft/s", Dimension::Speed), 10 * kFt);
  EXPECT_EQ(si("10 fps", Dimension::Speed), 10 * kFt);
  EXPECT_EQ(si("3 m/s", Dimension::Speed), 3.0);
  // 60 mph = 88 ft/s, a classic check of both definitions.
  EXPECT_DOUBLE_EQ(si("60 mph", Dimension::Speed), si("88 ft/s", Dimension::Speed));
}

TEST(UnitsFactors, Force) {
  EXPECT_EQ(si("2832 lbf", Dimension::Force), 2832 * kLbf);
  EXPECT_DOUBLE_EQ(si("2.5 kN", Dimension::Force), 2500.0);
  EXPECT_EQ(si("10 N", Dimension::Force), 10.0);
}

TEST(UnitsFactors, Mass) {
  EXPECT_DOUBLE_EQ(si("88.02 slug", Dimension::Mass), 88.02 * kSlug);
  EXPECT_NEAR(si("1 slug", Dimension::Mass), 14.593902937, 1e-9);
  EXPECT_EQ(si("1284 kg", Dimension::Mass), 1284.0);
}

TEST(UnitsFactors, YawInertia) {
  EXPECT_DOUBLE_EQ(si("1836.7 slug*ft^2", Dimension::YawInertia), 1836.7 * kSlug * kFt * kFt);
  EXPECT_NEAR(si("1836.7 slug*ft^2", Dimension::YawInertia), 2490.2, 0.05);
  // lbf*ft*s^2 is the same unit as slug*ft^2 (1 slug = 1 lbf*s^2/ft).
  EXPECT_DOUBLE_EQ(si("1836.7 lbf*ft*s^2", Dimension::YawInertia), 1836.7 * kLbf * kFt);
  EXPECT_EQ(si("2490 kg*m^2", Dimension::YawInertia), 2490.0);
}

TEST(UnitsFactors, AngleAndRate) {
  EXPECT_DOUBLE_EQ(si("-90 deg", Dimension::Angle), -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(si("180 deg", Dimension::Angle), std::numbers::pi);
  EXPECT_EQ(si("1.5 rad", Dimension::Angle), 1.5);
  EXPECT_DOUBLE_EQ(si("360 deg/s", Dimension::AngularRate), 2 * std::numbers::pi);
  EXPECT_EQ(si("2 rad/s", Dimension::AngularRate), 2.0);
}

TEST(UnitsFactors, AccelerationAndTime) {
  EXPECT_EQ(si("1 g", Dimension::Acceleration), 9.80665);
  EXPECT_EQ(si("0.7 g", Dimension::Acceleration), 0.7 * 9.80665);
  EXPECT_EQ(si("32.174 ft/s^2", Dimension::Acceleration), 32.174 * kFt);
  EXPECT_EQ(si("9.8 m/s^2", Dimension::Acceleration), 9.8);
  EXPECT_EQ(si("0.25 s", Dimension::Time), 0.25);
  EXPECT_DOUBLE_EQ(si("150 ms", Dimension::Time), 0.15);
  // The spellings of the second a user types ("60 sec" from an EDR report), and minutes.
  for (const char* text : {"60 s", "60 sec", "60 secs", "60 second", "60 seconds", "1 min"}) {
    EXPECT_EQ(si(text, Dimension::Time), 60.0) << text;
  }
  // Impulse and energy, the outputs of the impulse model: 1 lbf·s = 4.4482216152605 N·s,
  // 1 ft·lbf = 0.3048 × 4.4482216152605 J = 1.3558179483314 J.
  EXPECT_DOUBLE_EQ(si("10 lbf*s", Dimension::Impulse), 44.482216152605);
  EXPECT_DOUBLE_EQ(si("1 ft*lbf", Dimension::Energy), 0.3048 * 4.4482216152605);
  EXPECT_EQ(si("2 kJ", Dimension::Energy), 2000.0);
}

TEST(UnitsFactors, StandardGravity) { EXPECT_EQ(geom::kStandardGravity_mps2, 9.80665); }

// Output angles in degrees, wrapped to (−180°, 180°] (CONVENTIONS.md).
TEST(UnitsFactors, WrapDeg) {
  const double pi = std::numbers::pi;
  EXPECT_EQ(wrap_deg(pi), 180.0);
  EXPECT_EQ(wrap_deg(-pi), 180.0);  // −180° is +180°: the interval is half open
  EXPECT_NEAR(wrap_deg(1.5 * pi), -90.0, 1e-12);   // measured 0
  EXPECT_NEAR(wrap_deg(-2.5 * pi), -90.0, 1e-12);  // measured 0
  EXPECT_NEAR(wrap_deg(0.25 + 6 * pi), 0.25 * kRadToDeg, 1e-12);  // measured 0
  EXPECT_NEAR(kRadToDeg * pi, 180.0, 1e-13);  // measured 0
}

TEST(UnitsFactors, LookupUnit) {
  double f = 0.0;
  Dimension d = Dimension::Dimensionless;
  ASSERT_TRUE(lookup_unit("mph", f, d));
  EXPECT_EQ(f, 0.44704);
  EXPECT_EQ(d, Dimension::Speed);
  ASSERT_TRUE(lookup_unit("slug", f, d));
  EXPECT_NEAR(f, 14.593902937, 1e-9);
  EXPECT_EQ(d, Dimension::Mass);
  EXPECT_FALSE(lookup_unit("mps", f, d));
  EXPECT_FALSE(lookup_unit("%", f, d));
  EXPECT_FALSE(lookup_unit("MPH", f, d));
  ASSERT_TRUE(lookup_unit("", f, d));
  EXPECT_EQ(f, 1.0);
  EXPECT_EQ(d, Dimension::Dimensionless);
}

// --- Every listed unit parses, and lookup, parse and to_si agree ---------------------------------

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(", ", start);
    out.push_back(list.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  return out;
}

TEST(UnitsTable, AcceptedUnitsAreExactlyTheRequiredSpellings) {
  EXPECT_EQ(accepted_units(Dimension::Length), "m, cm, mm, km, in, ft");
  EXPECT_EQ(accepted_units(Dimension::Speed), "m/s, km/h, kph, mph, ft/s, fps");
  EXPECT_EQ(accepted_units(Dimension::Force), "N, kN, lbf");
  EXPECT_EQ(accepted_units(Dimension::Mass), "kg, slug");
  EXPECT_EQ(accepted_units(Dimension::YawInertia), "kg*m^2, slug*ft^2, lbf*ft*s^2");
  EXPECT_EQ(accepted_units(Dimension::Angle), "deg, rad");
  EXPECT_EQ(accepted_units(Dimension::AngularRate), "deg/s, rad/s");
  EXPECT_EQ(accepted_units(Dimension::Acceleration), "m/s^2, ft/s^2, g");
  EXPECT_EQ(accepted_units(Dimension::Time), "s, ms, sec, secs, second, seconds, min");
  EXPECT_EQ(accepted_units(Dimension::Impulse), "N*s, lbf*s");
  EXPECT_EQ(accepted_units(Dimension::Energy), "J, kJ, ft*lbf");
  EXPECT_EQ(accepted_units(Dimension::Dimensionless), "");
}

TEST(UnitsTable, EveryUnitParsesToItsDimensionAndRoundTrips) {
  const std::vector<double> values = {0.0, 1.0, -90.0, 27.0, 1836.7, 0.123456789, 1e-6, 3.3e7};
  for (Dimension d : kDimensional) {
    for (const std::string& unit : split_list(accepted_units(d))) {
      SCOPED_TRACE(unit);
      double f = 0.0;
      Dimension found = Dimension::Dimensionless;
      ASSERT_TRUE(lookup_unit(unit, f, found));
      EXPECT_EQ(found, d);
      EXPECT_GT(f, 0.0);
      const ParseResult r = parse_as("2.5 " + unit, d);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(r.quantity.value_si, 2.5 * f);
      EXPECT_EQ(to_si(2.5, unit), 2.5 * f);
      for (double x : values) {
        // x*f/f is within an ulp or two of x in IEEE arithmetic, not always bit-identical.
        EXPECT_DOUBLE_EQ(from_si(to_si(x, unit), unit), x) << x;
        EXPECT_DOUBLE_EQ(to_si(from_si(x, unit), unit), x) << x;
      }
    }
  }
}

TEST(UnitsTable, FromSi) {
  EXPECT_DOUBLE_EQ(from_si(27 * kMph, "mph"), 27.0);
  EXPECT_DOUBLE_EQ(from_si(10.0, "km/h"), 36.0);
  EXPECT_DOUBLE_EQ(from_si(std::numbers::pi, "deg"), 180.0);
  EXPECT_DOUBLE_EQ(from_si(kFt, "ft"), 1.0);
  EXPECT_DOUBLE_EQ(from_si(9.80665, "g"), 1.0);
  EXPECT_EQ(from_si(0.15, ""), 0.15);
}

TEST(UnitsTable, DimensionNames) {
  EXPECT_EQ(dimension_name(Dimension::Length), "length");
  EXPECT_EQ(dimension_name(Dimension::Speed), "speed");
  EXPECT_EQ(dimension_name(Dimension::YawInertia), "yaw inertia");
  for (Dimension d : kDimensional) EXPECT_FALSE(dimension_name(d).empty());
}

#ifdef NDEBUG
TEST(UnitsTable, UnknownUnitInFromSiIsNaNWithoutAssertions) {
  EXPECT_TRUE(std::isnan(from_si(1.0, "%")));
  EXPECT_TRUE(std::isnan(to_si(1.0, "mps")));
}
#else
TEST(UnitsTableDeathTest, UnknownUnitInFromSiAsserts) {
  EXPECT_DEATH(from_si(1.0, "%"), "");
  EXPECT_DEATH(to_si(1.0, "mps"), "");
}
#endif

// --- Display units -------------------------------------------------------------------------------

TEST(UnitsDisplay, UsAndSi) {
  using enum Dimension;
  const DisplaySystem us = DisplaySystem::US;
  const DisplaySystem si_ = DisplaySystem::SI;
  EXPECT_EQ(display_unit(Length, us), "ft");
  EXPECT_EQ(display_unit(Speed, us), "mph");
  EXPECT_EQ(display_unit(Force, us), "lbf");
  EXPECT_EQ(display_unit(Mass, us), "slug");
  EXPECT_EQ(display_unit(YawInertia, us), "slug*ft^2");
  EXPECT_EQ(display_unit(Angle, us), "deg");
  EXPECT_EQ(display_unit(AngularRate, us), "deg/s");
  EXPECT_EQ(display_unit(Acceleration, us), "g");
  EXPECT_EQ(display_unit(Time, us), "s");
  EXPECT_EQ(display_unit(Dimensionless, us), "");
  EXPECT_EQ(display_unit(Length, si_), "m");
  EXPECT_EQ(display_unit(Speed, si_), "km/h");
  EXPECT_EQ(display_unit(Force, si_), "N");
  EXPECT_EQ(display_unit(Mass, si_), "kg");
  EXPECT_EQ(display_unit(YawInertia, si_), "kg*m^2");
  EXPECT_EQ(display_unit(Angle, si_), "deg");
  EXPECT_EQ(display_unit(AngularRate, si_), "deg/s");
  EXPECT_EQ(display_unit(Acceleration, si_), "m/s^2");
  EXPECT_EQ(display_unit(Time, si_), "s");
  EXPECT_EQ(display_unit(Dimensionless, si_), "");
}

TEST(UnitsDisplay, EveryDisplayUnitIsKnownAndOfItsDimension) {
  for (DisplaySystem system : {DisplaySystem::US, DisplaySystem::SI}) {
    for (Dimension d : kDimensional) {
      double f = 0.0;
      Dimension found = Dimension::Dimensionless;
      ASSERT_TRUE(lookup_unit(display_unit(d, system), f, found)) << display_unit(d, system);
      EXPECT_EQ(found, d);
    }
  }
}

// --- Number syntax and white space ---------------------------------------------------------------

TEST(UnitsDisplay, BodyLengthsInInchesInUsUnits) {
  EXPECT_EQ(body_length_unit(DisplaySystem::US), "in");
  EXPECT_EQ(body_length_unit(DisplaySystem::SI), "m");
}

TEST(UnitsDisplay, FormatQuantity) {
  // 15.6464 m/s is 35.0 mph: the closing speed of the issue, in the display unit.
  EXPECT_EQ(format_quantity(15.6464, Dimension::Speed, DisplaySystem::US), "35 mph");
  EXPECT_EQ(format_quantity(15.6464, Dimension::Speed, DisplaySystem::SI), "56.33 km/h");
  EXPECT_EQ(format_quantity(0.0119, "in"), "0.4685 in");  // 0.039 ft
  EXPECT_EQ(format_quantity(-1e-9, "ft"), "-3.281e-09 ft");
  EXPECT_EQ(format_quantity(-1e-20, "ft", 2), "-3.3e-20 ft");
  EXPECT_EQ(format_quantity(0.15, "", 3), "0.15");
  EXPECT_EQ(format_number(-0.00001, 2), "-1e-05");
  EXPECT_EQ(format_number(41823.4), "41823");  // whole, not 4.182e+04
  EXPECT_EQ(format_number(9999.4), "9999");
  EXPECT_EQ(format_number(1e16), "1e+16");
  EXPECT_EQ(format_number(-0.0, 4), "0");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
}

TEST(UnitsSyntax, WhiteSpaceVariants) {
  const double expected = 27 * kMph;
  for (const char* text : {"27 mph", "27  mph", "27\tmph", " 27 mph", "27 mph ", "\t 27 \t mph \t",
                           "27\xC2\xA0mph", "\xC2\xA0" "27 mph\xC2\xA0", "27 mph\r\n"}) {
    const ParseResult r = parse_quantity(text);
    ASSERT_TRUE(r.ok()) << '"' << text << "\": " << r.message;
    EXPECT_EQ(r.quantity.value_si, expected) << text;
    EXPECT_EQ(r.quantity.dimension, Dimension::Speed);
  }
}

TEST(UnitsSyntax, Signs) {
  EXPECT_EQ(si("+3 ft", Dimension::Length), 3 * kFt);
  EXPECT_EQ(si("-3 ft", Dimension::Length), -3 * kFt);
  EXPECT_EQ(si("-0 ft", Dimension::Length), 0.0);
  EXPECT_EQ(parse_quantity("+-3 ft").failure, ParseFailure::NoNumber);
  EXPECT_EQ(parse_quantity("--3 ft").failure, ParseFailure::NoNumber);
  EXPECT_EQ(parse_quantity("++3 ft").failure, ParseFailure::NoNumber);
  EXPECT_EQ(parse_quantity("- 3 ft").failure, ParseFailure::NoNumber);
}

TEST(UnitsSyntax, NumberForms) {
  EXPECT_EQ(si("1e3 m", Dimension::Length), 1000.0);
  EXPECT_EQ(si("1E3 m", Dimension::Length), 1000.0);
  EXPECT_EQ(si("2.5e-3 s", Dimension::Time), 2.5e-3);
  EXPECT_EQ(si(".5 m", Dimension::Length), 0.5);
  EXPECT_EQ(si("5. m", Dimension::Length), 5.0);
  EXPECT_EQ(si("007 m", Dimension::Length), 7.0);
}

TEST(UnitsSyntax, NotNumbers) {
  for (const char* text : {"mph", "abc m", "0x1A m", "1,5 m", "1e m", "1.2.3 m", ". m", "e3 m",
                           "12abc m", "info m", "1e400x m"}) {
    const ParseResult r = parse_as(text, Dimension::Length);
    EXPECT_EQ(r.failure, ParseFailure::NoNumber) << text << ": " << r.message;
    EXPECT_TRUE(contains(r.message, "expected a length in one of: m, cm, mm, km, in, ft"))
        << r.message;
  }
  EXPECT_TRUE(contains(parse_quantity("1,5 m").message, "decimal point"));
}

TEST(UnitsSyntax, NotFinite) {
  for (const char* text : {"nan m", "NaN m", "-nan m", "inf mph", "+inf mph", "-inf mph",
                           "infinity m", "1e400 m", "-1e400 m"}) {
    const ParseResult r = parse_quantity(text);
    EXPECT_EQ(r.failure, ParseFailure::NotFinite) << text << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
    EXPECT_TRUE(contains(r.message, "expected")) << r.message;
  }
  expect_failure("inf mph", Dimension::Speed, ParseFailure::NotFinite,
                 {"not finite", "expected a speed in one of: m/s, km/h, kph, mph, ft/s, fps"});
  expect_failure("1e400 m", Dimension::Length, ParseFailure::NotFinite, {"\"1e400\"", "expected a length"});
}

TEST(UnitsSyntax, FiniteNumberThatOverflowsInSiIsRejected) {
  // Regression for the libFuzzer finding "       1e308 kN   ...\v" (units_parse_fuzz, CI run of
  // 2026-12-12): 1e308 is a finite double, but 1e308 kN = 1e311 N is not, and it used to come back
  // as an ok quantity holding inf.
  for (const char* text : {"1e308 kN", "       1e308 kN                 \v", "-1e308 km", "1e306 km"}) {
    const ParseResult r = parse_quantity(text);
    EXPECT_EQ(r.failure, ParseFailure::NotFinite) << text << ": " << r.message;
    EXPECT_TRUE(contains(r.message, "too large to represent in SI units")) << r.message;
  }
  EXPECT_EQ(parse_as("1e308 kN", Dimension::Force).failure, ParseFailure::NotFinite);
  EXPECT_EQ(parse_mass_or_weight("1e308 kN").failure, ParseFailure::NotFinite);
  // The largest value that does fit still parses.
  EXPECT_TRUE(parse_quantity("1e305 kN").ok());
}

TEST(UnitsSyntax, UnderflowIsRejectedNotSilentlyZero) {
  // A value below the smallest double is never a physical input; rejecting it keeps "1e-400 m"
  // from reading as exactly 0.
  const ParseResult r = parse_quantity("1e-400 m");
  EXPECT_EQ(r.failure, ParseFailure::NotFinite) << r.message;
}

// --- Failure kinds and their messages ------------------------------------------------------------

TEST(UnitsFailures, Empty) {
  for (const char* text : {"", " ", "\t\t", "\xC2\xA0"}) {
    const ParseResult r = parse_as(text, Dimension::Speed);
    EXPECT_EQ(r.failure, ParseFailure::Empty) << '"' << text << '"';
    EXPECT_TRUE(contains(r.message, "expected a speed in one of: m/s")) << r.message;
  }
  EXPECT_EQ(parse_quantity("").failure, ParseFailure::Empty);
  EXPECT_TRUE(contains(parse_quantity("").message, "expected a number followed by a unit"));
  EXPECT_EQ(parse_as("", Dimension::Dimensionless).failure, ParseFailure::Empty);
  EXPECT_TRUE(contains(parse_as("", Dimension::Dimensionless).message, "expected a bare number"));
}

TEST(UnitsFailures, NoUnit) {
  for (const char* text : {"12", "12 ", " 12\t", "-1.5"}) {
    const ParseResult r = parse_as(text, Dimension::Speed);
    EXPECT_EQ(r.failure, ParseFailure::NoUnit) << text;
    EXPECT_TRUE(contains(r.message, "has no unit")) << r.message;
    EXPECT_TRUE(contains(r.message, "expected a speed in one of: m/s, km/h, kph, mph, ft/s, fps"))
        << r.message;
  }
  EXPECT_EQ(parse_quantity("12").failure, ParseFailure::NoUnit);
}

TEST(UnitsFailures, NumberRunIntoUnitSaysHowToWriteIt) {
  expect_failure("12mph", Dimension::Speed, ParseFailure::NoUnit, {"write \"12 mph\"", "expected a speed in one of:"});
  EXPECT_EQ(parse_quantity("-7.5ft").failure, ParseFailure::NoUnit);
  // Not a known unit after the digits: just not a number.
  EXPECT_EQ(parse_quantity("12mps").failure, ParseFailure::NoNumber);
}

TEST(UnitsFailures, UnknownUnitListsTheExpectedUnits) {
  EXPECT_EQ(expect_failure("27 mps", Dimension::Speed, ParseFailure::UnknownUnit, {}).message,
            "unknown unit \"mps\" in \"27 mps\" (did you mean \"m/s\"?); expected a speed in one of: m/s, km/h, "
            "kph, mph, ft/s, fps");
  expect_failure("27 furlongs", std::nullopt, ParseFailure::UnknownUnit, {"\"furlongs\"", "expected"});
  EXPECT_EQ(parse_quantity("15 %").failure, ParseFailure::UnknownUnit);
  EXPECT_EQ(parse_quantity("3 ft / s").failure, ParseFailure::UnknownUnit);
}

TEST(UnitsFailures, UnitsAreCaseSensitiveWithAHint) {
  expect_failure("27 MPH", Dimension::Speed, ParseFailure::UnknownUnit, {"did you mean \"mph\"?"});
  EXPECT_EQ(parse_as("3 kn", Dimension::Force).failure, ParseFailure::UnknownUnit);
  EXPECT_EQ(parse_as("3 KG", Dimension::Mass).failure, ParseFailure::UnknownUnit);
  EXPECT_EQ(parse_as("3 n", Dimension::Force).failure, ParseFailure::UnknownUnit);
}

TEST(UnitsFailures, NearMissesAndNamesGetAHint) {
  auto hint = [](const char* text, Dimension d) { return parse_as(text, d).message; };
  EXPECT_TRUE(contains(hint("27 mhp", Dimension::Speed), "did you mean \"mph\"?"));
  EXPECT_TRUE(contains(hint("27 Mph", Dimension::Speed), "did you mean \"mph\"?"));
  EXPECT_TRUE(contains(hint("7 feet", Dimension::Length), "did you mean \"ft\"?"));
  EXPECT_TRUE(contains(hint("21 inches", Dimension::Length), "did you mean \"in\"?"));
  EXPECT_TRUE(contains(hint("90 degrees", Dimension::Angle), "did you mean \"deg\"?"));
  EXPECT_TRUE(contains(hint("1836 slug*ft2", Dimension::YawInertia), "did you mean \"slug*ft^2\"?"));
  EXPECT_TRUE(contains(hint("200 deg/sec", Dimension::AngularRate), "did you mean \"deg/s\"?"));
  // The units of the expected dimension first: "ms" is a time, but where a speed is expected the
  // near miss of "mps" is a speed.
  EXPECT_TRUE(contains(hint("27 mps", Dimension::Speed), "did you mean \"m/s\"?"));
  EXPECT_TRUE(contains(hint("2 sek", Dimension::Time), "did you mean \"sec\"?"));
  // No hint for a word that is no unit.
  EXPECT_FALSE(contains(hint("27 furlongs", Dimension::Speed), "did you mean"));
}

TEST(UnitsFailures, WrongDimensionSaysWhichDimensionItFound) {
  EXPECT_EQ(parse_as("3300 lbf", Dimension::Mass).found, Dimension::Force);
  EXPECT_EQ(parse_as("27 ft", Dimension::Speed).found, Dimension::Length);
  EXPECT_EQ(parse_as("0.15 deg", Dimension::Dimensionless).found, Dimension::Angle);
  EXPECT_EQ(parse_mass_or_weight("12 ft").found, Dimension::Length);
}

TEST(UnitsFailures, WrongDimension) {
  const ParseResult r = parse_as("27 ft", Dimension::Speed);
  EXPECT_EQ(r.failure, ParseFailure::WrongDimension);
  EXPECT_EQ(r.message,
            "\"27 ft\" is a length, expected a speed in one of: m/s, km/h, kph, mph, ft/s, fps");
  const ParseResult angle = parse_as(" 90 deg/s ", Dimension::Angle);
  EXPECT_EQ(angle.failure, ParseFailure::WrongDimension);
  EXPECT_TRUE(contains(angle.message, "\"90 deg/s\" is an angular rate, expected an angle in one "
                                      "of: deg, rad"))
      << angle.message;
  // A weight is not a mass unless the caller asks for parse_mass_or_weight.
  EXPECT_EQ(parse_as("2832 lbf", Dimension::Mass).failure, ParseFailure::WrongDimension);
}

TEST(UnitsFailures, EveryDimensionNamesItselfInTheMessage) {
  for (Dimension d : kDimensional) {
    const ParseResult r = parse_as("12", d);
    EXPECT_EQ(r.failure, ParseFailure::NoUnit);
    EXPECT_TRUE(contains(r.message, std::string(dimension_name(d)))) << r.message;
    EXPECT_TRUE(contains(r.message, accepted_units(d))) << r.message;
  }
}

TEST(UnitsFailures, ResultIsZeroOnFailure) {
  const ParseResult r = parse_as("27 ft", Dimension::Speed);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.quantity.value_si, 0.0);
}

// --- Dimensionless -------------------------------------------------------------------------------

TEST(UnitsDimensionless, BareNumbersOnly) {
  const ParseResult r = parse_as("0.15", Dimension::Dimensionless);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.quantity.value_si, 0.15);
  EXPECT_EQ(r.quantity.dimension, Dimension::Dimensionless);
  EXPECT_EQ(parse_as(" -0.2 ", Dimension::Dimensionless).quantity.value_si, -0.2);
  EXPECT_EQ(parse_as("1e-2", Dimension::Dimensionless).quantity.value_si, 0.01);

  expect_failure("0.15 m", Dimension::Dimensionless, ParseFailure::WrongDimension,
                 {"is a length", "expected a bare number with no unit"});
  // "%" is not a unit: a fraction is written as a bare number.
  expect_failure("15 %", Dimension::Dimensionless, ParseFailure::WrongDimension, {"expected a bare number"});

  EXPECT_EQ(parse_as("nan", Dimension::Dimensionless).failure, ParseFailure::NotFinite);
  EXPECT_EQ(parse_as("high", Dimension::Dimensionless).failure, ParseFailure::NoNumber);
}

// --- Mass or weight ------------------------------------------------------------------------------

TEST(UnitsMassOrWeight, WeightThroughStandardGravity) {
  const ParseResult r = parse_mass_or_weight("2832 lbf");
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.quantity.dimension, Dimension::Mass);
  EXPECT_DOUBLE_EQ(r.quantity.value_si, 2832 * 4.4482216152605 / 9.80665);
  EXPECT_NEAR(r.quantity.value_si, 1284.6, 0.05);
  EXPECT_DOUBLE_EQ(parse_mass_or_weight("9.80665 kN").quantity.value_si, 1000.0);
  EXPECT_DOUBLE_EQ(parse_mass_or_weight("9.80665 N").quantity.value_si, 1.0);
  // 1 lbf is the weight of 1 lb = 0.45359237 kg under standard gravity.
  EXPECT_DOUBLE_EQ(parse_mass_or_weight("1 lbf").quantity.value_si, 0.45359237);
}

TEST(UnitsMassOrWeight, MassAsIs) {
  EXPECT_EQ(parse_mass_or_weight("1284 kg").quantity.value_si, 1284.0);
  EXPECT_DOUBLE_EQ(parse_mass_or_weight("88.02 slug").quantity.value_si, 88.02 * kSlug);
  EXPECT_EQ(parse_mass_or_weight("88.02 slug").quantity.dimension, Dimension::Mass);
}

TEST(UnitsMassOrWeight, RejectsOthersNamingBothOptions) {
  const std::string both = "expected a mass in one of: kg, slug, or a weight in one of: N, kN, lbf";
  const ParseResult wrong = parse_mass_or_weight("7.8 ft");
  EXPECT_EQ(wrong.failure, ParseFailure::WrongDimension);
  EXPECT_EQ(wrong.message, "\"7.8 ft\" is a length, " + both);
  const ParseResult bare = parse_mass_or_weight("2832");
  EXPECT_EQ(bare.failure, ParseFailure::NoUnit);
  EXPECT_TRUE(contains(bare.message, both)) << bare.message;
  const ParseResult lb = parse_mass_or_weight("2832 lb");
  EXPECT_EQ(lb.failure, ParseFailure::UnknownUnit);
  EXPECT_TRUE(contains(lb.message, "\"lbf\"")) << lb.message;
  EXPECT_TRUE(contains(lb.message, both)) << lb.message;
  EXPECT_EQ(parse_mass_or_weight("").failure, ParseFailure::Empty);
  EXPECT_EQ(parse_mass_or_weight("inf kg").failure, ParseFailure::NotFinite);
}

}  // namespace units_units_test
}  // namespace crashfit::units

// The reports' number formatting (report/format.h): fixed() drops the sign of a zero, an SVG
// number keeps printf's, the display units convert SI, the axis steps are round and bound the count
// of intervals.
#include "report/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace crashfit::report {
namespace report_format_test {

TEST(Format, FixedRoundsAndDropsTheSignOfZero) {
  EXPECT_EQ(fixed(1.2345, 2), "1.23");
  EXPECT_EQ(fixed(-0.001, 2), "0.00");
  EXPECT_EQ(fixed(-0.006, 2), "-0.01");
  EXPECT_EQ(fixed(2.5, 0), "2");  // printf's round-half-even on the binary value
}

TEST(Format, SvgAndScientificNumbersArePrintfsText) {
  EXPECT_EQ(svg_number(-0.001, 2), "-0.00");
  EXPECT_EQ(svg_number(12.345, 1), "12.3");
  EXPECT_EQ(scientific(1.23e-5, 1), "1.2e-05");
  EXPECT_EQ(scientific(-0.0, 1), "-0.0e+00");
}

TEST(Format, DisplayConvertsSiToTheSystemsUnits) {
  const Display us{units::DisplaySystem::US}, si{units::DisplaySystem::SI};
  EXPECT_EQ(us.unit(units::Dimension::Speed), "mph");
  EXPECT_EQ(si.unit(units::Dimension::Speed), "km/h");
  EXPECT_NEAR(us.conv(0.44704, units::Dimension::Speed), 1.0, 1e-15);  // 1 mph = 0.44704 m/s exactly
  EXPECT_EQ(si.num(10.0, units::Dimension::Speed, 1), "36.0");
  EXPECT_EQ(us.vec(geom::Vec2(0.3048, -0.6096), units::Dimension::Length, 2), "(1.00, -2.00)");
  EXPECT_EQ(us.with_unit(units::Dimension::Angle), " (deg)");
  EXPECT_EQ(us.with_unit(units::Dimension::Dimensionless), "");
}

TEST(Format, AxisStepsAreRoundAndGiveAtMostAboutNIntervals) {
  EXPECT_DOUBLE_EQ(nice_step(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(7.0, 6), 2.0);  // raw 1.17: the next of 1, 2, 5 is 2
  EXPECT_DOUBLE_EQ(nice_step(0.9, 2), 0.5);
  EXPECT_DOUBLE_EQ(nice_step(8.0, 1), 10.0);  // raw 8: past 5, ten times the power
  EXPECT_DOUBLE_EQ(nice_step(11.0, 5, {1.0, 2.0, 2.5, 5.0}), 2.5);
  for (double span : {0.37, 1.0, 13.0, 999.0, 12345.0}) {
    const double step = nice_step(span, 6);
    EXPECT_LE(span / step, 6.0 + 1e-12) << span;
    EXPECT_GT(span / step, 6.0 / 5.0 - 1e-12) << span;  // never more than one 1-2-5 notch coarser
  }
}

TEST(Format, TickLabelsHaveTheStepsDecimals) {
  EXPECT_EQ(decimals_for(0.25), 1);
  EXPECT_EQ(decimals_for(0.01), 2);
  EXPECT_EQ(decimals_for(5.0), 0);
  EXPECT_EQ(tick_label(0.5, 0.1), "0.5");
  EXPECT_EQ(tick_label(20.0, 10.0), "20");
}

TEST(Format, JsonVecIsAnArrayOfTwo) {
  const nlohmann::json j = json_vec(geom::Vec2(1.5, -2.0));
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.dump(), "[1.5,-2.0]");
}

}  // namespace report_format_test
}  // namespace crashfit::report

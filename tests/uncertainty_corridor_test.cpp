// The paper's Δv corridor ("Uncertainty Due to EDR Inaccuracy and the Δv Corridor"): its
// piecewise upper bound, the -10 % lower bound, the continuity at 1.5 kph and 2.9 kph/17 %, the
// sign handling and the zero reading.
#include "uncertainty/corridor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/conversions.h"

namespace crashfit::uncertainty {
namespace uncertainty_corridor_test {

using crashfit::test::kKph;  // m/s

// The paper's upper bound exactly as printed (three pieces), in kph, for |Δv| in kph.
double paper_high_kph(double m) {
  if (m <= 1.5) return 4.4;
  if (m <= 2.9 / 0.17) return m + 2.9;
  return 1.17 * m;
}

TEST(Corridor, PaperPiecewiseValues) {
  const scenario::CorridorSpec c = scenario::paper_corridor();
  EXPECT_EQ(c.model, scenario::CorridorModel::Paper);
  struct Row {
    double reading_kph, low_kph, high_kph;
  } rows[] = {
      {0.5, 0.45, 4.4},                                  // threshold branch
      {1.5, 1.35, 4.4},                                  // its end: 1.5 + 2.9 = 4.4 as well
      {2.0, 1.8, 4.9},                                   // offset branch
      {10.0, 9.0, 12.9},                                 //
      {2.9 / 0.17, 0.9 * 2.9 / 0.17, 2.9 / 0.17 + 2.9},  // its end: 17.06 kph -> 19.96 = 1.17·17.06
      {30.0, 27.0, 35.1},                                // +17 % branch
      {-10.0, -9.0, -12.9},                              // a negative reading: the same with its sign
      {-0.5, -0.45, -4.4},
  };
  for (const Row& r : rows) {
    EXPECT_NEAR(corridor_low(r.reading_kph * kKph, c) / kKph, r.low_kph, 1e-12) << r.reading_kph;
    EXPECT_NEAR(corridor_high(r.reading_kph * kKph, c) / kKph, r.high_kph, 1e-12) << r.reading_kph;
    const Interval iv = corridor_interval(r.reading_kph * kKph, c);
    EXPECT_LE(iv.lo, iv.hi);
    EXPECT_NEAR(std::min(std::abs(iv.lo), std::abs(iv.hi)) / kKph, std::abs(r.low_kph), 1e-12);
    EXPECT_NEAR(std::max(std::abs(iv.lo), std::abs(iv.hi)) / kKph, std::abs(r.high_kph), 1e-12);
  }
  // max(threshold, |Δv| + offset, 1.17·|Δv|) is the printed piecewise function everywhere.
  double worst = 0.0;
  for (double m = 0.0; m <= 60.0; m += 0.01) {
    worst = std::max(worst, std::abs(corridor_upper_magnitude(m * kKph, c) / kKph - paper_high_kph(m)));
  }
  EXPECT_LT(worst, 1e-12);  // measured 3.6e-15
}

TEST(Corridor, ContinuousAtTheBreakpoints) {
  const scenario::CorridorSpec c = scenario::paper_corridor();
  for (double b_kph : {1.5, 2.9 / 0.17}) {
    const double b = b_kph * kKph, h = 1e-9;
    const double jump = std::abs(corridor_upper_magnitude(b + h, c) - corridor_upper_magnitude(b - h, c));
    EXPECT_LT(jump, 3e-9) << b_kph;  // the slope is at most 1.17, so 2·1.17·h without a jump
    // The paper's two neighbouring pieces agree at the breakpoint.
    EXPECT_NEAR(paper_high_kph(b_kph), b_kph <= 1.5 ? 4.4 : 1.17 * b_kph, 1e-12);
    EXPECT_NEAR(b_kph + 2.9, b_kph == 1.5 ? 4.4 : 1.17 * b_kph, 1e-12);
  }
  // A custom corridor whose pieces do not meet in the paper's order stays continuous.
  scenario::CorridorSpec k;
  k.model = scenario::CorridorModel::Custom;
  k.threshold_mps = 3.0;
  k.offset_mps = 0.2;
  k.lower_fraction = 0.05;
  k.upper_fraction = 0.5;
  double prev = corridor_upper_magnitude(0.0, k), max_jump = 0.0;
  for (double m = 1e-3; m < 10.0; m += 1e-3) {
    const double v = corridor_upper_magnitude(m, k);
    max_jump = std::max(max_jump, std::abs(v - prev));
    prev = v;
  }
  EXPECT_LT(max_jump, 1.6e-3);  // slope <= 1.5 over steps of 1e-3
}

// sign(0) leaves the direction open: a zero reading may stand for anything up to the threshold
// either way ("Δv = 0 may actually imply Δv = Δv_Threshold in the worst case").
TEST(Corridor, ZeroReadingBothSigns) {
  const scenario::CorridorSpec c = scenario::paper_corridor();
  const Interval iv = corridor_interval(0.0, c);
  EXPECT_NEAR(iv.lo / kKph, -4.4, 1e-12);
  EXPECT_NEAR(iv.hi / kKph, 4.4, 1e-12);
  const Interval neg = corridor_interval(-0.0, c);
  EXPECT_EQ(neg.lo, iv.lo);
  EXPECT_EQ(neg.hi, iv.hi);
  EXPECT_EQ(corridor_low(0.0, c), 0.0);
  // Limits from either side are the two halves of the zero reading's interval.
  EXPECT_NEAR(corridor_interval(1e-12, c).hi, iv.hi, 1e-12);
  EXPECT_NEAR(corridor_interval(-1e-12, c).lo, iv.lo, 1e-12);
}

TEST(Corridor, NoneKeepsTheReading) {
  const scenario::CorridorSpec none;
  const Interval iv = corridor_interval(-2.5, none);
  EXPECT_EQ(iv.lo, -2.5);
  EXPECT_EQ(iv.hi, -2.5);
  EXPECT_STREQ(corridor_model_name(scenario::CorridorModel::None), "none");
  EXPECT_STREQ(corridor_model_name(scenario::CorridorModel::Paper), "paper");
}

}  // namespace uncertainty_corridor_test
}  // namespace crashfit::uncertainty

// Angle wrapping and the PDOF clock (CONVENTIONS.md).
#include "geom/angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tests/support/conversions.h"

namespace crashfit::geom {
namespace geom_angle_test {

using crashfit::test::kPi, crashfit::test::kDeg;

TEST(WrapAngle, IntoOneTurnHalfOpenAtMinusPi) {
  EXPECT_EQ(wrap_angle(0.0), 0.0);
  EXPECT_EQ(wrap_angle(kPi), kPi);    // +π stays
  EXPECT_EQ(wrap_angle(-kPi), kPi);   // −π is +π: the interval is (−π, π]
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);   // measured 0
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-15);   // measured 0
  EXPECT_NEAR(wrap_angle(0.3 + 8 * kPi), 0.3, 1e-14);      // measured 1.8e-15
  for (int i = -2000; i <= 2000; ++i) {
    const double a = i * 0.37;
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    // The same direction: a whole number of turns apart.
    const double turns = (a - w) / (2 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-12) << a;  // measured <= 2e-14
  }
}

TEST(PdofClock, HoursFromTheImpulseDirection) {
  EXPECT_EQ(pdof_clock(kPi), 12);          // impulse −x: frontal
  EXPECT_EQ(pdof_clock(-kPi), 12);
  EXPECT_EQ(pdof_clock(-kPi / 2), 3);      // impulse −y: struck on the right
  EXPECT_EQ(pdof_clock(kPi / 2), 9);       // impulse +y: struck on the left
  EXPECT_EQ(pdof_clock(0.0), 6);           // impulse +x: struck from behind
  EXPECT_EQ(pdof_clock(-120 * kDeg), 2);   // force from 60° right of straight ahead
  EXPECT_EQ(pdof_clock(120 * kDeg), 10);   // force from 60° left of straight ahead
  EXPECT_EQ(pdof_clock(-150 * kDeg), 1);
  EXPECT_EQ(pdof_clock(-30 * kDeg), 5);
  EXPECT_EQ(pdof_clock(30 * kDeg), 7);
  EXPECT_EQ(pdof_clock(-120 * kDeg + 4 * kPi), 2);  // any multiple of a turn
  EXPECT_EQ(pdof_clock(-120 * kDeg - 6 * kPi), 2);
  EXPECT_EQ(pdof_clock(kPi + 14 * kDeg), 12);  // within ±15° of the hour
  EXPECT_EQ(pdof_clock(kPi - 14 * kDeg), 12);
  EXPECT_EQ(pdof_clock(kPi + 16 * kDeg), 1);   // −Ĵ at +16°: from slightly right of ahead
  EXPECT_EQ(pdof_clock(kPi - 16 * kDeg), 11);  // −Ĵ at −16°: from slightly left of ahead
  EXPECT_EQ(pdof_clock(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(pdof_clock(std::numeric_limits<double>::infinity()), 0);
  for (int i = -720; i <= 720; ++i) {
    const int h = pdof_clock(i * 0.5 * kDeg);
    EXPECT_GE(h, 1);
    EXPECT_LE(h, 12);
  }
}

}  // namespace geom_angle_test
}  // namespace crashfit::geom

#include "vehicle/wheels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "tests/support/conversions.h"


namespace crashfit::vehicle {
namespace vehicle_wheels_test {

using crashfit::test::kG;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A mid-size car: 1500 kg, WB 2.7 m, CG 1.1 m behind the front axle (front-heavy), tracks
// 1.55/1.52 m, CG 0.55 m high.
WheelLayout car() { return wheel_layout(1500.0, 2.7, 1.1, 1.55, 1.52, 0.55); }

double sum(const std::array<double, kWheelCount>& f) { return std::accumulate(f.begin(), f.end(), 0.0); }

// Σ Fz·r: the moment of the normal loads about the CG's ground point (x and y components of
// Σ Fz_i·r_i). Statics of the rigid vehicle: it balances the moment of the d'Alembert force −m·a
// at height h, so Σ Fz·x = −m·a_x·h and Σ Fz·y = −m·a_y·h (Gillespie ch. 2 and 9).
Eigen::Vector2d load_moment(const WheelLayout& w, const std::array<double, kWheelCount>& fz) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int i = 0; i < kWheelCount; ++i) m += fz[i] * w.r_BT_m[i];
  return m;
}

TEST(Wheels, PositionsFollowTheLayout) {
  const WheelLayout w = car();
  EXPECT_DOUBLE_EQ(w.r_BT_m[FL].x(), 1.1);
  EXPECT_DOUBLE_EQ(w.r_BT_m[FL].y(), -0.775);  // left is −y (y to the right)
  EXPECT_DOUBLE_EQ(w.r_BT_m[FR].y(), 0.775);
  EXPECT_DOUBLE_EQ(w.r_BT_m[RL].x(), -1.6);
  EXPECT_DOUBLE_EQ(w.r_BT_m[RL].y(), -0.76);
  EXPECT_DOUBLE_EQ(w.r_BT_m[RR].y(), 0.76);
}

// Static loads: front axle W·(WB − a)/WB, rear W·a/WB, split equally; their moment about the CG
// vanishes (the CG is where the weight acts).
TEST(Wheels, StaticLoadsBalanceTheWeight) {
  const WheelLayout w = car();
  const double W = 1500.0 * kG;
  EXPECT_NEAR(w.static_load_N[FL], 0.5 * W * 1.6 / 2.7, 1e-9);
  EXPECT_NEAR(w.static_load_N[FR], 0.5 * W * 1.6 / 2.7, 1e-9);
  EXPECT_NEAR(w.static_load_N[RL], 0.5 * W * 1.1 / 2.7, 1e-9);
  EXPECT_NEAR(sum(w.static_load_N), W, 1e-9 * W);
  EXPECT_NEAR(load_moment(w, w.static_load_N).x(), 0.0, 1e-9 * W);  // measured ~1e-13 N·m
  // Left and right tracks differ front to rear, but each axle is split equally.
  EXPECT_NEAR(load_moment(w, w.static_load_N).y(), 0.0, 1e-9 * W);
}

// Braking (a_x < 0) moves −m·a_x·h/WB onto the front axle, half per wheel.
TEST(Wheels, LongitudinalTransferLoadsTheFrontUnderBraking) {
  const WheelLayout w = car();
  const double ax = -0.7 * kG;
  const auto fz = wheel_loads(w, Eigen::Vector2d(ax, 0.0));
  const double d_front = -1500.0 * ax * 0.55 / 2.7;  // 2097.5 N
  EXPECT_NEAR(fz[FL] - w.static_load_N[FL], 0.5 * d_front, 1e-9);
  EXPECT_NEAR(fz[FR] - w.static_load_N[FR], 0.5 * d_front, 1e-9);
  EXPECT_NEAR(fz[RL] - w.static_load_N[RL], -0.5 * d_front, 1e-9);
  EXPECT_NEAR(fz[RR] - w.static_load_N[RR], -0.5 * d_front, 1e-9);
  EXPECT_NEAR(sum(fz), 1500.0 * kG, 1e-9);
  EXPECT_NEAR(load_moment(w, fz).x(), -1500.0 * ax * 0.55, 1e-9);  // Σ Fz·x = −m·a_x·h
}

// a_y > 0 is an acceleration to the right (e.g. turning right, or tires pushing a leftward slide
// to a stop). The d'Alembert force points left, so the LEFT wheels gain load.
TEST(Wheels, LateralAccelerationToTheRightLoadsTheLeftWheels) {
  const WheelLayout w = car();
  const double ay = 0.5 * kG;
  const auto fz = wheel_loads(w, Eigen::Vector2d(0.0, ay));
  EXPECT_GT(fz[FL], w.static_load_N[FL]);
  EXPECT_GT(fz[RL], w.static_load_N[RL]);
  EXPECT_LT(fz[FR], w.static_load_N[FR]);
  EXPECT_LT(fz[RR], w.static_load_N[RR]);
  // And the mirror image: an acceleration to the left loads the right wheels.
  const auto fz_left = wheel_loads(w, Eigen::Vector2d(0.0, -ay));
  EXPECT_GT(fz_left[FR], w.static_load_N[FR]);
  EXPECT_LT(fz_left[FL], w.static_load_N[FL]);
  EXPECT_NEAR(fz_left[FR], fz[FL], 1e-9);
}

// The lateral transfer of an axle is its static share of m·a_y·h over its track, moved once from
// the right wheel to the left (not the full m·a_y·h/track added at every wheel, which doubles the
// roll moment: the pitfall of models.md). The moment of the loads balances m·a_y·h exactly.
TEST(Wheels, LateralTransferIsSplitBetweenTheAxlesNotDoubled) {
  const WheelLayout w = car();
  const double m = 1500.0, h = 0.55, ay = 0.4 * kG;
  const auto fz = wheel_loads(w, Eigen::Vector2d(0.0, ay));
  const double front_share = 1.6 / 2.7, rear_share = 1.1 / 2.7;
  EXPECT_NEAR(fz[FL] - w.static_load_N[FL], front_share * m * ay * h / 1.55, 1e-9);  // 1237.3 N
  EXPECT_NEAR(fz[FR] - w.static_load_N[FR], -front_share * m * ay * h / 1.55, 1e-9);
  EXPECT_NEAR(fz[RL] - w.static_load_N[RL], rear_share * m * ay * h / 1.52, 1e-9);  // 867.4 N
  EXPECT_NEAR(fz[RR] - w.static_load_N[RR], -rear_share * m * ay * h / 1.52, 1e-9);
  // Σ Fz·y = −m·a_y·h (a doubled transfer would give −2·m·a_y·h).
  EXPECT_NEAR(load_moment(w, fz).y(), -m * ay * h, 1e-9 * m * kG);  // measured exact to 1e-12
  EXPECT_NEAR(sum(fz), m * kG, 1e-9 * m * kG);
}

// A lateral acceleration that would lift the right wheels: they are clamped at 0 and the loads
// rescaled to sum to m·g; nothing goes negative.
TEST(Wheels, LoadsAreClampedAtZeroAndRenormalised) {
  const WheelLayout w = car();
  const auto fz = wheel_loads(w, Eigen::Vector2d(-0.9 * kG, 2.0 * kG));
  for (double f : fz) EXPECT_GE(f, 0.0);
  EXPECT_EQ(fz[FR], 0.0);
  EXPECT_EQ(fz[RR], 0.0);
  EXPECT_NEAR(sum(fz), 1500.0 * kG, 1e-9 * 1500.0 * kG);
}

TEST(Wheels, ZeroAccelerationGivesTheStaticLoads) {
  const WheelLayout w = car();
  const auto fz = wheel_loads(w, Eigen::Vector2d::Zero());
  for (int i = 0; i < kWheelCount; ++i) EXPECT_NEAR(fz[i], w.static_load_N[i], 1e-9);
}

TEST(Wheels, NonFiniteAccelerationGivesStaticLoads) {
  const WheelLayout w = car();
  const auto fz = wheel_loads(w, Eigen::Vector2d(kNaN, 0.0));
  for (int i = 0; i < kWheelCount; ++i) EXPECT_EQ(fz[i], w.static_load_N[i]);
}

}  // namespace vehicle_wheels_test
}  // namespace crashfit::vehicle

// sim::rest_difference (sim/rest_difference.h): simulated minus documented for each documented
// component only; a heading compared modulo a full turn, a total rotation unwrapped.
#include "sim/rest_difference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/conversions.h"

namespace crashfit::sim {
namespace sim_rest_difference_test {

using crashfit::test::kDeg;

TrajectoryResult rest_at(Vec2 p_W, double heading_rad, double displacement_m, double rotation_rad) {
  TrajectoryResult r;
  r.rest_position_W_m = p_W;
  r.rest_heading_rad = heading_rad;
  r.cg_displacement_m = displacement_m;
  r.total_rotation_rad = rotation_rad;
  return r;
}

TEST(RestDifference, OnlyTheDocumentedComponents) {
  const TrajectoryResult r = rest_at(Vec2(10.0, -4.0), 30.0 * kDeg, 12.0, 200.0 * kDeg);
  scenario::RestEvidence e;
  e.position_W_m = Vec2(9.0, -2.0);
  const RestDifference d = rest_difference(r, e);
  ASSERT_TRUE(d.offset_W_m.has_value());
  EXPECT_EQ(*d.offset_W_m, Vec2(1.0, -2.0));
  EXPECT_DOUBLE_EQ(d.offset_W_m->norm(), std::sqrt(5.0));  // the distance the fit and the cuts use
  EXPECT_FALSE(d.heading_rad.has_value());
  EXPECT_FALSE(d.displacement_m.has_value());
  EXPECT_FALSE(d.rotation_rad.has_value());
}

TEST(RestDifference, HeadingModuloATurnRotationUnwrapped) {
  // A rest heading of 355° against a documented −5° is the same heading (a turn apart), and 350°
  // against −5° is −5°. A total rotation of 400° against a documented 30° is 370°: a vehicle that
  // spun once more is not at the same rest.
  scenario::RestEvidence e;
  e.heading_rad = -5.0 * kDeg;
  e.rotation_rad = 30.0 * kDeg;
  e.cg_displacement_m = 14.5;
  RestDifference d = rest_difference(rest_at(Vec2::Zero(), 355.0 * kDeg, 12.0, 400.0 * kDeg), e);
  ASSERT_TRUE(d.heading_rad && d.rotation_rad && d.displacement_m);
  EXPECT_NEAR(*d.heading_rad, 0.0, 1e-12);                 // measured 0 to the last bit
  EXPECT_NEAR(*d.rotation_rad, 370.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(*d.displacement_m, -2.5);
  d = rest_difference(rest_at(Vec2::Zero(), 350.0 * kDeg, 0.0, 0.0), e);
  EXPECT_NEAR(*d.heading_rad, -5.0 * kDeg, 1e-12);
  // Half a turn apart is +π, never −π (the interval (−π, π]).
  d = rest_difference(rest_at(Vec2::Zero(), -5.0 * kDeg - std::numbers::pi, 0.0, 0.0), e);
  EXPECT_DOUBLE_EQ(*d.heading_rad, std::numbers::pi);
}

}  // namespace sim_rest_difference_test
}  // namespace crashfit::sim

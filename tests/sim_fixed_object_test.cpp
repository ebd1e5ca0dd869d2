// The contact geometry of a vehicle outline with a fixed object (sim/fixed_object.h): the wall's
// half-plane, the pole's circle and a polygon, against hand-computed separations, normals and
// overlap centroids; the shoelace centroid and the half-plane clip.
#include "sim/fixed_object.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/conversions.h"

namespace crashfit::sim {
namespace sim_fixed_object_test {

using crashfit::test::kPi;

// A 4 m × 2 m box, the CG at its middle, in the vehicle winding (front-left, front-right,
// rear-right, rear-left: x forward, y right).
vehicle::Outline box() { return {{Vec2(2, -1), Vec2(2, 1), Vec2(-2, 1), Vec2(-2, -1)}}; }

scenario::FixedObjectSpec wall(const Vec2& a, const Vec2& b) {
  scenario::FixedObjectSpec o;
  o.name = "wall";
  o.kind = scenario::FixedObjectKind::Wall;
  o.a_W_m = a;
  o.b_W_m = b;
  return o;
}

TEST(FixedObject, CentroidAndClip) {
  const std::vector<Vec2> sq = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)};
  EXPECT_NEAR((*polygon_centroid(sq) - Vec2(1, 1)).norm(), 0.0, 1e-15);
  // A right triangle's centroid is the mean of its vertices.
  const std::vector<Vec2> tri = {Vec2(0, 0), Vec2(3, 0), Vec2(0, 3)};
  EXPECT_NEAR((*polygon_centroid(tri) - Vec2(1, 1)).norm(), 0.0, 1e-15);
  EXPECT_FALSE(polygon_centroid({}));
  // A degenerate region (a segment): its vertex mean.
  EXPECT_NEAR((*polygon_centroid({Vec2(0, 0), Vec2(2, 0)}) - Vec2(1, 0)).norm(), 0.0, 1e-15);
  // Clip the square to x <= 0.5: the rectangle [0, 0.5] × [0, 2], centroid (0.25, 1).
  const auto c = clip_half_plane(sq, Vec2(1, 0), Vec2(0.5, 0));
  EXPECT_NEAR((*polygon_centroid(c) - Vec2(0.25, 1)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(clip_half_plane(sq, Vec2(1, 0), Vec2(-1, 0)).empty());
}

// The box at (0, 0) heading 0 against a wall at X = 1.8: penetration 0.2 m, normal −X (from the
// wall into the box), overlap [1.8, 2] × [−1, 1] with its centroid at (1.9, 0). The same for the box
// turned by 30° and the wall turned with it (the result turns too), and for a wall the box misses.
TEST(FixedObject, Wall) {
  const ObjectContact c = object_contact(box(), Vec2(0, 0), 0.0, wall(Vec2(1.8, -5), Vec2(1.8, 5)));
  EXPECT_TRUE(c.in_contact);
  EXPECT_NEAR(c.separation_m, -0.2, 1e-15);
  EXPECT_NEAR((*c.normal_W - Vec2(-1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((*c.overlap_centroid_W - Vec2(1.9, 0)).norm(), 0.0, 1e-15);
  // Points in either order give the same wall.
  const ObjectContact r = object_contact(box(), Vec2(0, 0), 0.0, wall(Vec2(1.8, 5), Vec2(1.8, -5)));
  EXPECT_NEAR((*r.normal_W - Vec2(-1, 0)).norm(), 0.0, 1e-15);

  const double psi = 30.0 * kPi / 180.0;
  const Vec2 x(std::cos(psi), std::sin(psi)), y(-std::sin(psi), std::cos(psi)), r0(3, -2);
  const ObjectContact t = object_contact(box(), r0, psi, wall(r0 + 1.8 * x - 5 * y, r0 + 1.8 * x + 5 * y));
  EXPECT_NEAR(t.separation_m, -0.2, 1e-14);
  EXPECT_NEAR((*t.normal_W + x).norm(), 0.0, 1e-15);
  EXPECT_NEAR((*t.overlap_centroid_W - (r0 + 1.9 * x)).norm(), 0.0, 1e-14);

  const ObjectContact miss = object_contact(box(), Vec2(0, 0), 0.0, wall(Vec2(2.5, -5), Vec2(2.5, 5)));
  EXPECT_FALSE(miss.in_contact);
  EXPECT_NEAR(miss.separation_m, 0.5, 1e-15);
  EXPECT_FALSE(miss.normal_W);
  EXPECT_TRUE(miss.overlap_W.empty());
  EXPECT_THROW(object_contact(box(), Vec2(0, 0), 0.0, wall(Vec2(0, -5), Vec2(0, 5))), InputError);
}

// A pole of diameter 0.4 m: centred outside the front face at (2.1, 0.5), it penetrates by
// R − 0.1 = 0.1 m with the normal −X; centred inside at (1.9, 0.5), by 0.1 + R = 0.3 m, normal −X;
// off the front-right corner at (2.1, 1.1), its nearest point is the corner, at 0.1·√2 from the
// centre, and the normal points from the centre to the corner.
TEST(FixedObject, Pole) {
  scenario::FixedObjectSpec p;
  p.name = "pole";
  p.kind = scenario::FixedObjectKind::Pole;
  p.diameter_m = 0.4;
  p.center_W_m = Vec2(2.1, 0.5);
  ObjectContact c = object_contact(box(), Vec2(0, 0), 0.0, p);
  EXPECT_NEAR(c.separation_m, -0.1, 1e-15);
  EXPECT_NEAR((*c.normal_W - Vec2(-1, 0)).norm(), 0.0, 1e-15);
  // The overlap is the circle's segment in x <= 2: symmetric about y = 0.5, inside x ∈ [1.9, 2].
  EXPECT_NEAR(c.overlap_centroid_W->y(), 0.5, 1e-12);
  EXPECT_GT(c.overlap_centroid_W->x(), 1.9);
  EXPECT_LT(c.overlap_centroid_W->x(), 2.0);
  p.center_W_m = Vec2(1.9, 0.5);
  c = object_contact(box(), Vec2(0, 0), 0.0, p);
  EXPECT_NEAR(c.separation_m, -0.3, 1e-15);
  EXPECT_NEAR((*c.normal_W - Vec2(-1, 0)).norm(), 0.0, 1e-15);
  p.center_W_m = Vec2(2.1, 1.1);
  c = object_contact(box(), Vec2(0, 0), 0.0, p);
  EXPECT_NEAR(c.separation_m, 0.1 * std::sqrt(2.0) - 0.2, 1e-15);
  EXPECT_NEAR((*c.normal_W - Vec2(-1, -1).normalized()).norm(), 0.0, 1e-15);
  p.center_W_m = Vec2(2.5, 0);
  EXPECT_FALSE(object_contact(box(), Vec2(0, 0), 0.0, p).in_contact);
}

// A polygon object (the sim/contact.h geometry): a block in front of the box overlapping it by
// 0.1 m over y ∈ [0, 1]: the overlap [1.9, 2] × [0, 1], centroid (1.95, 0.5), normal −X.
TEST(FixedObject, Polygon) {
  scenario::FixedObjectSpec p;
  p.name = "pier";
  p.kind = scenario::FixedObjectKind::Polygon;
  p.polygon_W_m = {Vec2(1.9, 0), Vec2(3, 0), Vec2(3, 2), Vec2(1.9, 2)};
  const ObjectContact c = object_contact(box(), Vec2(0, 0), 0.0, p);
  EXPECT_TRUE(c.in_contact);
  EXPECT_NEAR(c.separation_m, -0.1, 1e-12);
  EXPECT_NEAR((*c.normal_W - Vec2(-1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((*c.overlap_centroid_W - Vec2(1.95, 0.5)).norm(), 0.0, 1e-12);
}

// The drawn outline of a wall is a rectangle behind its face, in the vehicle winding.
TEST(FixedObject, DrawnWall) {
  const auto r = object_polygon_W(wall(Vec2(1.8, -1), Vec2(1.8, 1)), Vec2(0, 0), 2.0, 0.5);
  ASSERT_EQ(r.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 e1 = r[(i + 1) % 4] - r[i], e2 = r[(i + 2) % 4] - r[(i + 1) % 4];
    EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0);
    EXPECT_GE(r[i].x(), 1.8 - 1e-15);  // behind the face, away from the vehicle
  }
}

// The polygons of the secondary contacts: a pole's octagon has its faces at the radius (its edge
// mid-points at R from the centre) and its corners at R/cos 22.5°; a wall's rectangle starts at its
// face. Both fit Box2D (at most 8 vertices) in the vehicle winding.
TEST(FixedObject, ContactPolygons) {
  scenario::FixedObjectSpec p;
  p.kind = scenario::FixedObjectKind::Pole;
  p.diameter_m = 0.4;
  p.center_W_m = Vec2(3, 1);
  const auto oct = contact_polygon_W(p, Vec2(0, 0));
  ASSERT_EQ(oct.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const Vec2 a = oct[i], b = oct[(i + 1) % 8];
    EXPECT_NEAR((a - p.center_W_m).norm(), 0.2 / std::cos(kPi / 8), 1e-15);
    EXPECT_NEAR((0.5 * (a + b) - p.center_W_m).norm(), 0.2, 1e-15);
  }
  EXPECT_NO_THROW(vehicle::polygon_outline(oct, {}));
  const auto w = contact_polygon_W(wall(Vec2(1.8, -1), Vec2(1.8, 1)), Vec2(0, 0));
  ASSERT_EQ(w.size(), 4u);
  for (const Vec2& v : w) EXPECT_GE(v.x(), 1.8 - 1e-15);
  EXPECT_NO_THROW(vehicle::polygon_outline(w, {}));
}

}  // namespace sim_fixed_object_test
}  // namespace crashfit::sim

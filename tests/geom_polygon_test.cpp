// Points against polygons: inside, distance and signed distance, against closed forms.
#include "geom/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace crashfit::geom {
namespace geom_polygon_test {

// The unit square, turning from +x towards +y (the Outline winding of vehicle/outline.h).
const std::vector<Vec2> kSquare = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};

TEST(PointSegmentDistance, ClosedForms) {
  EXPECT_EQ(point_segment_distance(Vec2(0.5, 2), Vec2(0, 0), Vec2(1, 0)), 2.0);   // over the middle
  EXPECT_EQ(point_segment_distance(Vec2(4, 4), Vec2(0, 0), Vec2(1, 0)), 5.0);    // past the end: 3-4-5
  EXPECT_EQ(point_segment_distance(Vec2(-3, -4), Vec2(0, 0), Vec2(1, 0)), 5.0);  // before the start
  EXPECT_EQ(point_segment_distance(Vec2(3, 4), Vec2(0, 0), Vec2(0, 0)), 5.0);    // a point
}

TEST(Inside, ConvexPolygonBoundaryIncluded) {
  EXPECT_TRUE(inside(kSquare, Vec2(0.5, 0.5)));
  EXPECT_TRUE(inside(kSquare, Vec2(1.0, 0.5)));  // on an edge
  EXPECT_TRUE(inside(kSquare, Vec2(0.0, 0.0)));  // on a vertex
  EXPECT_FALSE(inside(kSquare, Vec2(1.0 + 1e-12, 0.5)));
  EXPECT_FALSE(inside(kSquare, Vec2(0.5, -1e-12)));
  EXPECT_FALSE(inside(std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0)}, Vec2(0.5, 0.0)));  // fewer than 3 vertices
}

TEST(DistanceToPolygon, ZeroInsideNearestPointOutside) {
  EXPECT_EQ(distance_to_polygon(kSquare, Vec2(0.25, 0.75)), 0.0);
  EXPECT_EQ(distance_to_polygon(kSquare, Vec2(0.5, 3.0)), 2.0);
  EXPECT_EQ(distance_to_polygon(kSquare, Vec2(4.0, 5.0)), 5.0);  // to the corner (1, 1): 3-4-5
  // Fewer than 3 vertices: the distance to the segment or point they form.
  EXPECT_EQ(distance_to_polygon(std::vector<Vec2>{Vec2(0, 0), Vec2(2, 0)}, Vec2(1, 0.5)), 0.5);
  EXPECT_EQ(distance_to_polygon(std::vector<Vec2>{Vec2(1, 1)}, Vec2(4, 5)), 5.0);
}

TEST(SignedDistance, NegativeInsidePositiveOutsideForANonConvexPolygon) {
  // An L shape (not convex): inside, in the notch (outside) and beside it.
  const std::vector<Vec2> L = {Vec2(0, 0), Vec2(4, 0), Vec2(4, 1), Vec2(1, 1), Vec2(1, 4), Vec2(0, 4)};
  EXPECT_NEAR(signed_distance(L, Vec2(0.5, 0.5)), -0.5, 1e-12);  // measured exact
  EXPECT_NEAR(signed_distance(L, Vec2(2, 2)), 1.0, 1e-12);       // in the notch: outside
  EXPECT_NEAR(signed_distance(L, Vec2(-1, 2)), 1.0, 1e-12);
  // Either winding gives the same value, and the boundary is zero.
  const std::vector<Vec2> reversed(L.rbegin(), L.rend());
  EXPECT_EQ(signed_distance(reversed, Vec2(0.5, 0.5)), signed_distance(L, Vec2(0.5, 0.5)));
  EXPECT_EQ(signed_distance(L, Vec2(2, 1)), 0.0);
  // Continuous across the boundary: just inside and just outside an edge differ by the step.
  const double in = signed_distance(L, Vec2(3, 1 - 1e-9)), out = signed_distance(L, Vec2(3, 1 + 1e-9));
  EXPECT_NEAR(in, -1e-9, 1e-15);
  EXPECT_NEAR(out, 1e-9, 1e-15);
  EXPECT_EQ(signed_distance({}, Vec2(0, 0)), std::numeric_limits<double>::infinity());
  // For a convex polygon its magnitude outside is distance_to_polygon.
  EXPECT_EQ(signed_distance(kSquare, Vec2(4.0, 5.0)), distance_to_polygon(kSquare, Vec2(4.0, 5.0)));
}

}  // namespace geom_polygon_test
}  // namespace crashfit::geom

#pragma once
// Points against polygons in the plane: inside, distance, signed distance. Polygons are vertex
// lists in one frame (usually W), the last vertex joined to the first. Allocation-free.
#include <span>

#include "geom/frames.h"

namespace crashfit::geom {

// Distance from p to the segment a-b (to a when a = b).
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) noexcept;

// Whether p lies inside a convex polygon whose vertices turn from +x towards +y (the winding of
// vehicle/outline.h: e × (p − a) >= 0 for every edge e from a), the boundary included. False for
// fewer than 3 vertices.
bool inside(std::span<const Vec2> polygon, const Vec2& p) noexcept;

// Distance from p to a convex polygon (as for inside()): 0 inside or on the boundary, else to its
// nearest point; for fewer than 3 vertices, to the point or segment they form.
double distance_to_polygon(std::span<const Vec2> polygon, const Vec2& p) noexcept;

// Signed distance from p to the boundary of a simple polygon (convex or not, either winding):
// negative inside, positive outside (even-odd rule), zero on it; continuous in p. +inf for no
// vertices.
double signed_distance(std::span<const Vec2> polygon, const Vec2& p) noexcept;

}  // namespace crashfit::geom

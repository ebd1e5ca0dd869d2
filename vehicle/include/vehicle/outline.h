#pragma once
// A vehicle's plan-view outline: a convex polygon in the vehicle frame B (CONVENTIONS.md: origin at
// the CG, x forward, y right), and its placement in the earth frame W. The contact geometry of two
// placed outlines is sim/contact.h.
//
// Winding. The vertices run so that the planar cross product of consecutive edges is positive,
// (v[i+1] − v[i]) × (v[i+2] − v[i+1]) > 0 with a × b = a_x·b_y − a_y·b_x: from +x towards +y, i.e.
// clockwise seen from above (z down). In a textbook drawing with y up this is counter-clockwise,
// which is Box2D's polygon winding, so the outline goes to Box2D vertex for vertex. The interior
// is on the side of each edge e = v[i+1] − v[i] where e × (p − v[i]) > 0, and the outward normal of
// that edge is (e_y, −e_x)/|e| (Box2D's b2Cross(e, 1)). A rectangle runs front-left, front-right,
// rear-right, rear-left.
#include <vector>

#include "geom/frames.h"
#include "scenario/scenario.h"

namespace crashfit::vehicle {

using geom::Vec2;

// Box2D's b2_maxPolygonVertices; vehicle/src/outline.cpp checks that the two agree.
inline constexpr int kMaxOutlineVertices = 8;

// Shortest edge an outline may have. A shorter edge is a repeated or mistyped vertex: no vehicle
// dimension is measured to better than about a millimetre, and a zero-length edge has no normal.
inline constexpr double kMinOutlineEdge_m = 1e-3;

// Smallest turn between consecutive edges, as the sine of the angle (dimensionless). A smaller
// turn is three collinear vertices (a vertex in the middle of a side), which is refused rather
// than dropped. 1e-9 is far above the rounding of unit conversions (about 1e-16) and far below any
// drawn corner (1e-9 rad over 5 m is 5 nm).
inline constexpr double kMinOutlineTurnSine = 1e-9;

struct Outline {
  std::vector<Vec2> vertices_B_m;  // 3..kMaxOutlineVertices, in the winding of the file comment
};

// The body as a rectangle: front bumper at x = FBtoCG, rear bumper at x = FBtoCG − length, sides
// at y = ±width/2. Throws InputError (at v.where, naming the vehicle and the key) when `width` or
// the front-bumper position (`front_overhang` or `front_bumper_to_cg`) is missing, or when the
// numbers do not make a body around the CG (length <= 0, width <= 0, FBtoCG outside (0, length)).
Outline rectangle_outline(const scenario::VehicleSpec& v);

// A given convex polygon, vertices in B from the CG. Either winding is accepted; the result is in
// the winding above (a clockwise-from-below list is reversed). Throws InputError at `where` unless
// there are 3..kMaxOutlineVertices vertices, all finite, every edge at least kMinOutlineEdge_m,
// no three consecutive vertices collinear (kMinOutlineTurnSine) and the polygon convex and simple
// (all turns one way, one turn round in total).
Outline polygon_outline(std::vector<Vec2> vertices_B_m, const InputLocation& where);

// The vehicle's outline: its `outline` polygon (polygon_outline, at v.outline_where) when the
// scenario gives one, else rectangle_outline(v). A given polygon must also hold the CG strictly
// inside: the vehicle frame's origin is the CG, and a body that does not contain its own centre of
// mass is a typing error (InputError naming the vehicle and the key).
Outline vehicle_outline(const scenario::VehicleSpec& v);

// Whether an outline satisfies everything polygon_outline checks, in the winding above. For
// outlines not built by the two functions above (sim/contact.h refuses invalid ones).
bool is_valid_outline(const Outline& outline);

// The outline's vertices in W, in the same order (a rotation keeps the winding): each vertex
// placed by geom::point_to_W (x_W = Rot(ψ)·x_B + r_W; Box2D's b2Rot(ψ) is the same matrix, so a
// Box2D angle is our heading).
std::vector<Vec2> place(const Outline& outline, const Vec2& r_W, double heading_rad);

}  // namespace crashfit::vehicle

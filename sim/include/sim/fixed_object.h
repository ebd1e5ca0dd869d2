#pragma once
// Contact geometry of a vehicle outline (vehicle/outline.h) placed in the earth frame W with a
// fixed object of an impact ([impact.object], scenario::FixedObjectSpec): a rigid wall (an infinite
// line), a pole (a circle) or a convex polygon. It gives what sim/contact.h gives for two
// vehicles: whether the bodies touch, the gap or penetration depth, the contact normal (from the
// object into the vehicle: the direction of the normal impulse on the vehicle, sim/impulse.h) and
// the region where the outline overlaps the object, whose area centroid is the impact point when
// the file does not give one.
//
// Per kind (all in double):
//  - Wall through a, b: the unit normal n ⟂ (b − a) on the side of the vehicle's CG (the vehicle
//    hits the wall from that side). Separation = min over the outline's vertices v of n·(v − a)
//    (for a convex polygon the deepest point is a vertex). The normal is n; the overlap is the
//    outline clipped to the half-plane n·(x − a) <= 0 (Sutherland–Hodgman).
//  - Pole of centre c and radius R: with c outside the outline, q the nearest boundary point,
//    separation = |q − c| − R and n = (q − c)/|q − c| (the impulse of a circle on a body acts along
//    the line from its centre through the nearest point); with c inside (or on) the outline, the
//    outline must move by its distance d to the nearest edge plus R for the circle to leave it:
//    separation = −(d + R), n = minus that edge's outward normal. The overlap is the outline
//    clipped to a regular kPoleSides-gon inscribed in the circle.
//  - Polygon: sim/contact.h's contact geometry with the object as body 2 (Box2D's reference face
//    and the exact overlap polygon).
#include <optional>
#include <vector>

#include "scenario/scenario.h"
#include "vehicle/outline.h"

namespace crashfit::sim {

using geom::Vec2;

// Sides of the polygon that stands for a pole's circle in the overlap region: an inscribed regular
// 64-gon has an area 0.16 % below the circle's (1 − sin(2π/N)·N/(2π)) and puts the centroid of a
// clipped region within about 1e-3·R of the circle's.
inline constexpr int kPoleSides = 64;

struct ObjectContact {
  bool in_contact = false;   // separation_m <= kContactTolerance_m (sim/contact.h)
  double separation_m = 0;   // gap (> 0) or minus the penetration depth (< 0)
  std::optional<Vec2> normal_W;  // unit, from the object into the vehicle; given when in_contact
  std::vector<Vec2> overlap_W;   // the part of the outline inside the object (convex), W; may be empty
  std::optional<Vec2> overlap_centroid_W;  // area centroid of overlap_W (its vertex mean if degenerate)
};

// Contact of `outline` with its CG at r_W and heading ψ against the object. Throws InputError (at
// the object's table) when the object is not usable: a wall whose line passes through the CG, or a
// polygon object that is not a valid convex outline (vehicle::polygon_outline).
ObjectContact object_contact(const vehicle::Outline& outline, const Vec2& r_W, double heading_rad,
                             const scenario::FixedObjectSpec& object);

// The object's outline in W for drawing and for contacts during the trajectories: the polygon; a
// pole's kPoleSides-gon; for a wall, a rectangle `depth_m` deep behind its face, extended `reach_m`
// beyond each of its two points. In the vehicle winding (vehicle/outline.h).
std::vector<Vec2> object_polygon_W(const scenario::FixedObjectSpec& object, const Vec2& vehicle_r_W, double reach_m,
                                   double depth_m);

// The object as a convex polygon for the contacts of the trajectory after the impact (sim/event.h),
// at most vehicle::kMaxOutlineVertices vertices as Box2D takes them: a polygon as given; a pole as
// the regular octagon about its circle (its faces at the radius R, its corners at R/cos 22.5°, up
// to 8 % of R outside the circle); a wall as a rectangle 1 m deep behind its face reaching 50 m
// beyond each of its two points. In the vehicle winding.
std::vector<Vec2> contact_polygon_W(const scenario::FixedObjectSpec& object, const Vec2& vehicle_r_W);

// Area centroid of a simple polygon (shoelace formula); its vertex mean when the area is below
// 1e-12 m² (a segment or a point). nullopt for no vertices.
std::optional<Vec2> polygon_centroid(const std::vector<Vec2>& polygon);

// The polygon clipped to the half-plane n·(x − a) <= 0 (Sutherland–Hodgman; a convex polygon stays
// convex and keeps its winding).
std::vector<Vec2> clip_half_plane(const std::vector<Vec2>& polygon, const Vec2& n, const Vec2& a);

}  // namespace crashfit::sim

#pragma once
// Contact geometry of two vehicle outlines (vehicle/outline.h) placed in the earth frame W: whether
// they overlap, the penetration depth or the gap of the bare polygons, the contact normal and
// contact points of Box2D's contact manifold, and the region where the outlines overlap, against
// which a caller checks a given impact point ("the impact point is 0.39 m from the overlap of the
// outlines"). Frames, signs and names: CONVENTIONS.md; the normal follows sim/impulse.h: it points
// from body 2 into body 1 (the direction of the normal impulse on body 1).
//
// What Box2D decides and what is evaluated in double.
//  - Box2D 2.4.1 computes in float: at the few metres of a vehicle a float coordinate is rounded
//    by up to about 2.4e-7 m, and so are its distances and manifold separations. Every number
//    reported here is therefore evaluated in double from the bare polygons; Box2D contributes the
//    one discrete choice of its manifold, the reference face.
//  - Separation (double, exact for convex polygons). Overlapping or touching: the separating-axis
//    value max over the edge normals n_i of both outlines of min over the other outline's vertices
//    v of n_i·(v − a_i), a_i on edge i; it is ≤ 0 and minus the penetration depth, the length of
//    the shortest translation of one outline that leaves the two touching (for convex polygons
//    that translation is along an edge normal). Apart: the distance between the closest points,
//    the smallest vertex-to-edge distance either way.
//  - Manifold (Box2D's reference face, evaluated in double). b2CollidePolygons is called with
//    polygon A = body 2 and B = body 1, both placed relative to body 1's CG so that the float
//    coordinates stay vehicle-sized; its normal, from A to B, is then ours. It picks as reference
//    the face of body 2 with the largest separation, unless a face of body 1 separates by more than
//    0.1·b2_linearSlop = 0.5 mm more; that face's outward normal, exactly, is the contact normal
//    (negated for a face of body 1). So the overlap of the outlines along the normal is the depth,
//    or up to 0.5 mm more when Box2D's preference chose a face that is not the deepest (7 of 1920
//    random overlapping layouts in the tests). For the same reason swapping the bodies flips the
//    normal except when faces of both bodies are deepest to within 0.5 mm and not parallel: Box2D
//    then takes body 2's face in both orders. Box2D's rule is then redone in double: the incident
//    edge is the other outline's edge whose normal is most nearly opposite; it is clipped to the
//    strip between the side planes through the reference face's end points (an end point outside
//    by up to kContactTolerance_m is kept, so that a corner touching a corner is not lost to
//    rounding); a clipped end point p with separation s = n_ref·(p − a) ≤ kContactTolerance_m is a
//    contact, and its manifold point is p − (s/2)·n_ref, the mid-point between p and the reference
//    face, which is what b2WorldManifold reports for two shapes with the same skin radius.
//  - Skin. The b2PolygonShapes keep Box2D's skin, m_radius = b2_polygonRadius = 0.01 m each, as
//    b2Shape requires of polygons. Through it Box2D reports a manifold for outlines up to
//    2·b2_polygonRadius = 0.02 m apart, widens the clip strip by 0.02 m at each end and keeps clip
//    points up to 0.02 m outside the reference face, and its world-manifold separations are the
//    bare ones minus 0.02 m. None of that reaches the results: only the reference face is taken
//    from Box2D, the clip and the keep rule above are the bare ones, and no Box2D distance is read.
//    The skin is kept rather than set to 0 because through it Box2D finds a manifold for outlines
//    that just touch, which its float rounding could otherwise miss.
//  - Fallback. If Box2D finds no manifold for outlines in contact, or its reference face has no
//    bare contact point (possible only when its 0.5 mm preference for body 2 chose a face that is
//    not the deepest), the reference face is the exact separating-axis face instead (ties to body
//    2, as in Box2D). That face always has one: the deepest incident vertex projects onto it,
//    because the nearest boundary point of a convex polygon (the Minkowski difference) from a point
//    inside lies within the nearest face. `normal_from_box2d` says which was used.
#include <optional>

#include "geom/point_list.h"
#include "vehicle/outline.h"

namespace crashfit::sim {

using geom::Vec2;

// Outlines whose bare separation is at most this are in contact (touching); below minus this
// they overlap. 1 nm: far above the double rounding of vehicle coordinates (about 1e-16 of the
// coordinates, 1e-13 m at 1 km from the origin) and far below any measured length.
inline constexpr double kContactTolerance_m = 1e-9;

// The capacity of an overlap region's list. The intersection of two convex outlines has at most
// 2·kMaxOutlineVertices vertices, but Sutherland–Hodgman's intermediate lists repeat a vertex that
// lies on a clip line (up to three times), so the lists hold four times that. Kept in place, so
// that a contact check allocates nothing.
inline constexpr std::size_t kMaxOverlapPoints = 8 * vehicle::kMaxOutlineVertices;

enum class ContactStatus {
  Ok,
  InvalidInput,  // a position or heading is not finite, or an outline fails is_valid_outline()
};

struct ContactGeometry {
  ContactStatus status = ContactStatus::Ok;
  bool overlapping = false;  // separation_m < −kContactTolerance_m: the interiors intersect
  bool in_contact = false;   // separation_m <= kContactTolerance_m: overlapping or touching
  // Gap between the bare outlines (> 0), or minus the penetration depth (< 0). See the file
  // comment for both definitions.
  double separation_m = 0.0;
  // Unit contact normal in W, from body 2 into body 1. Given exactly when in_contact (barring the
  // case of the file comment's fallback finding no contact point, which is not known to occur).
  std::optional<Vec2> normal_W;
  bool normal_from_box2d = false;  // the reference face is Box2D's (true) or the exact fallback
  // One or two contact points in W (mid-points, see the file comment); empty when not in contact.
  geom::PointList<2> manifold_points_W;
  // The region common to both outlines in W: the intersection polygon (convex, in the Outline
  // winding) when overlapping, the contact points (a segment or a point) when touching, empty
  // otherwise.
  geom::PointList<kMaxOverlapPoints> overlap_W;
};

// The contact geometry of outline 1 with its CG at r1_W and heading ψ1, and outline 2 at r2_W, ψ2
// (vehicle::place). Never throws; an invalid input is a status, with the other fields at their
// defaults.
ContactGeometry contact_geometry(const vehicle::Outline& outline_1, const Vec2& r1_W, double heading_1_rad,
                                 const vehicle::Outline& outline_2, const Vec2& r2_W, double heading_2_rad);

// Distance from p_W to the overlap region g.overlap_W (geom::distance_to_polygon): 0 inside it or
// on its boundary, else to its nearest point. nullopt when the outlines are not in contact (no overlap region) or g is invalid.
std::optional<double> distance_to_overlap(const ContactGeometry& g, const Vec2& p_W);

}  // namespace crashfit::sim

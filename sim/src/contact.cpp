// Contact geometry of two placed outlines: Box2D's reference face, everything else in double.
// See sim/contact.h for the definitions and for how the Box2D skin is kept out of the results.
// Sources: the separating-axis theorem (two convex polygons are disjoint exactly when the
// projections on some edge normal of either are; the hyperplane separation theorem for convex
// sets), Box2D 2.4.1's b2CollidePolygons and b2ClipSegmentToLine (src/collision/
// b2_collide_polygon.cpp, b2_collision.cpp), and Sutherland & Hodgman, "Reentrant polygon
// clipping", Comm. ACM 17(1), 1974.
#include "sim/contact.h"

#include "geom/polygon.h"

#include <box2d/b2_collision.h>
#include <box2d/b2_math.h>
#include <box2d/b2_polygon_shape.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace crashfit::sim {
namespace {

using Points = std::span<const Vec2>;  // a convex polygon's vertices, in the Outline winding
using Placed = geom::PointList<vehicle::kMaxOutlineVertices>;  // an outline placed in W
using Clipped = geom::PointList<kMaxOverlapPoints>;           // Sutherland-Hodgman's lists
using Segment = geom::PointList<4>;                           // a clipped edge: at most 2 points

using geom::cross;
using geom::point_segment_distance;

using geom::finite;

std::size_t next(Points p, std::size_t i) { return i + 1 < p.size() ? i + 1 : 0; }

// Outward unit normal of edge i, (e_y, −e_x)/|e| for the Outline winding (vehicle/outline.h).
Vec2 outward_normal(Points p, std::size_t i) {
  const Vec2 e = p[next(p, i)] - p[i];
  return Vec2(e.y(), -e.x()) / e.norm();
}

// Separating-axis value of face i of `ref` against `other`: the signed distance of other's
// deepest vertex from the line of face i, positive outside.
double face_separation(Points ref, std::size_t i, Points other) {
  const Vec2 n = outward_normal(ref, i);
  double s = std::numeric_limits<double>::infinity();
  for (const Vec2& v : other) s = std::min(s, n.dot(v - ref[i]));
  return s;
}

struct BestFace {
  double separation = -std::numeric_limits<double>::infinity();
  std::size_t index = 0;
};

// The face of `ref` with the largest separation; the first one of equals, as b2FindMaxSeparation.
BestFace best_face(Points ref, Points other) {
  BestFace best;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double s = face_separation(ref, i, other);
    if (s > best.separation) best = {s, i};
  }
  return best;
}

// Distance between two disjoint convex polygons: the closest points are a vertex of one and a
// point on an edge of the other.
double polygon_distance(Points p, Points q) {
  double d = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const Points a = pass == 0 ? p : q;
    const Points b = pass == 0 ? q : p;
    for (const Vec2& v : a) {
      for (std::size_t i = 0; i < b.size(); ++i) d = std::min(d, point_segment_distance(v, b[i], b[next(b, i)]));
    }
  }
  return d;
}

// Box2D's b2ClipSegmentToLine in double: the part of a segment (its two end points, or one point)
// where m·x − offset <= 0. A point outside by no more than kContactTolerance_m is kept where it is
// (a corner touching the end of a face), and a crossing from inside to outside gets the point on
// the line itself, so that the tolerance never moves a point.
Segment clip_segment(const Segment& in, const Vec2& m, double offset) {
  Segment out;
  std::array<double, Segment::capacity()> d{};
  for (std::size_t k = 0; k < in.size(); ++k) d[k] = m.dot(in[k]) - offset;
  for (std::size_t k = 0; k < in.size(); ++k) {
    if (d[k] <= kContactTolerance_m) out.push_back(in[k]);
  }
  if (in.size() == 2 && ((d[0] < 0 && d[1] > kContactTolerance_m) || (d[1] < 0 && d[0] > kContactTolerance_m))) {
    out.push_back(in[0] + d[0] / (d[0] - d[1]) * (in[1] - in[0]));
  }
  return out;
}

// The contact points of face i of `ref` with `inc`, by Box2D's clipping (b2CollidePolygons) on the
// bare polygons; see sim/contact.h.
Segment face_contact_points(Points ref, std::size_t i, Points inc) {
  const Vec2 a = ref[i], b = ref[next(ref, i)];
  const Vec2 t = (b - a).normalized();
  const Vec2 n(t.y(), -t.x());
  // b2FindIncidentEdge: the incident edge's normal is the most nearly opposite to n.
  std::size_t j = 0;
  double min_dot = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < inc.size(); ++k) {
    const double d = n.dot(outward_normal(inc, k));
    if (d < min_dot) {
      min_dot = d;
      j = k;
    }
  }
  Segment segment{inc[j], inc[next(inc, j)]};
  segment = clip_segment(segment, -t, -t.dot(a));
  segment = clip_segment(segment, t, t.dot(b));
  Segment points;
  for (const Vec2& p : segment) {
    const double s = n.dot(p - a);
    if (s > kContactTolerance_m) continue;
    const Vec2 mid = p - 0.5 * s * n;
    // A segment clipped to a single point (a corner on a corner) gives it twice.
    if (points.empty() || (points.front() - mid).norm() > kContactTolerance_m) points.push_back(mid);
  }
  return points;
}

// Sutherland–Hodgman (1974): the convex polygon `subject` clipped to each edge's inner half-plane of the
// convex polygon `clip` (both in the Outline winding: inside is e × (x − a) >= 0).
Clipped intersection(Points subject, Points clip) {
  Clipped out;
  for (const Vec2& p : subject) out.push_back(p);
  for (std::size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const Vec2 a = clip[i], e = clip[next(clip, i)] - a;
    const Clipped in = out;
    out.clear();
    for (std::size_t k = 0; k < in.size(); ++k) {
      const Vec2& p = in[k];
      const Vec2& q = in[next(in, k)];
      const double dp = cross(e, p - a), dq = cross(e, q - a);
      if (dp >= 0) out.push_back(p);
      if ((dp >= 0) != (dq >= 0)) out.push_back(p + dp / (dp - dq) * (q - p));
    }
  }
  // A vertex of one polygon on an edge of the other comes out twice.
  Clipped unique;
  for (const Vec2& p : out) {
    if (unique.empty() || (unique.back() - p).norm() > kContactTolerance_m) unique.push_back(p);
  }
  while (unique.size() > 1 && (unique.back() - unique.front()).norm() <= kContactTolerance_m) unique.pop_back();
  return unique;
}

// The outline as a b2PolygonShape, vertex for vertex (the Outline winding is Box2D's), with the
// face normals and centroid computed in double. b2PolygonShape::Set is not used: it would reorder
// the vertices (so that Box2D's face indices would not be ours), weld or drop vertices that are
// close in float, and turn a polygon it cannot hull into a 2 m square. m_radius keeps its default,
// b2_polygonRadius.
b2PolygonShape box2d_polygon(const vehicle::Outline& outline) {
  const Points v = outline.vertices_B_m;
  b2PolygonShape shape;
  shape.m_count = static_cast<int32>(v.size());
  double area2 = 0;  // twice the area
  Vec2 moment = Vec2::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 n = outward_normal(v, i);
    shape.m_vertices[i].Set(static_cast<float>(v[i].x()), static_cast<float>(v[i].y()));
    shape.m_normals[i].Set(static_cast<float>(n.x()), static_cast<float>(n.y()));
    // Triangle (0, v_i, v_i+1): twice its area is v_i × v_i+1, its centroid (v_i + v_i+1)/3.
    const double a2 = cross(v[i], v[next(v, i)]);
    area2 += a2;
    moment += a2 * (v[i] + v[next(v, i)]) / 3.0;
  }
  const Vec2 c = moment / area2;
  shape.m_centroid.Set(static_cast<float>(c.x()), static_cast<float>(c.y()));
  return shape;
}

struct ReferenceFace {
  int body = 0;  // 1 or 2
  std::size_t index = 0;
};

// Box2D's reference face, or nullopt when Box2D finds no manifold. The bodies are placed relative
// to body 1's CG, so that the float coordinates stay vehicle-sized wherever the crash happened.
std::optional<ReferenceFace> box2d_reference_face(const vehicle::Outline& outline_1, double heading_1_rad,
                                                  const vehicle::Outline& outline_2, const Vec2& r_12_W,
                                                  double heading_2_rad) {
  const b2PolygonShape shape_a = box2d_polygon(outline_2), shape_b = box2d_polygon(outline_1);
  // b2Transform() leaves its members uninitialised; b2Rot(ψ) is Rot(ψ) (vehicle/outline.h).
  const b2Transform xf_a(b2Vec2(static_cast<float>(r_12_W.x()), static_cast<float>(r_12_W.y())),
                         b2Rot(static_cast<float>(heading_2_rad)));
  const b2Transform xf_b(b2Vec2(0.0f, 0.0f), b2Rot(static_cast<float>(heading_1_rad)));
  b2Manifold manifold;
  b2CollidePolygons(&manifold, &shape_a, xf_a, &shape_b, xf_b);
  if (manifold.pointCount == 0) return std::nullopt;
  const bool face_a = manifold.type == b2Manifold::e_faceA;
  const b2PolygonShape& ref = face_a ? shape_a : shape_b;
  // The manifold names its face by the face's mid-point in the shape's frame (localPoint), which
  // b2CollidePolygons computes as 0.5f·(v_i + v_i+1); the nearest such mid-point is the face.
  ReferenceFace face{face_a ? 2 : 1, 0};
  float best = std::numeric_limits<float>::infinity();
  for (int32 i = 0; i < ref.m_count; ++i) {
    const b2Vec2 mid = 0.5f * (ref.m_vertices[i] + ref.m_vertices[i + 1 < ref.m_count ? i + 1 : 0]);
    const float d = (mid - manifold.localPoint).LengthSquared();
    if (d < best) {
      best = d;
      face.index = static_cast<std::size_t>(i);
    }
  }
  return face;
}

}  // namespace

ContactGeometry contact_geometry(const vehicle::Outline& outline_1, const Vec2& r1_W, double heading_1_rad,
                                 const vehicle::Outline& outline_2, const Vec2& r2_W, double heading_2_rad) {
  ContactGeometry g;
  if (!finite(r1_W) || !finite(r2_W) || !std::isfinite(heading_1_rad) || !std::isfinite(heading_2_rad) ||
      !vehicle::is_valid_outline(outline_1) || !vehicle::is_valid_outline(outline_2)) {
    g.status = ContactStatus::InvalidInput;
    return g;
  }
  Placed p1, p2;
  for (const Vec2& v : outline_1.vertices_B_m) p1.push_back(geom::point_to_W(v, r1_W, heading_1_rad));
  for (const Vec2& v : outline_2.vertices_B_m) p2.push_back(geom::point_to_W(v, r2_W, heading_2_rad));

  // Exact separating-axis face, body 2 first so that ties go to it (Box2D's preference for A).
  const BestFace best_2 = best_face(p2, p1), best_1 = best_face(p1, p2);
  const bool deepest_on_1 = best_1.separation > best_2.separation;
  const double sat = std::max(best_1.separation, best_2.separation);
  g.separation_m = sat <= 0 ? sat : polygon_distance(p1, p2);
  g.overlapping = g.separation_m < -kContactTolerance_m;
  g.in_contact = g.separation_m <= kContactTolerance_m;
  if (!g.in_contact) return g;

  // Contact normal and points of a reference face; false when the face has no contact point.
  auto use_face = [&](int body, std::size_t index) {
    const Points ref = body == 1 ? Points(p1) : Points(p2);
    const Points inc = body == 1 ? Points(p2) : Points(p1);
    const Segment points = face_contact_points(ref, index, inc);
    if (points.empty()) return false;
    const Vec2 n = outward_normal(ref, index);
    g.normal_W = body == 2 ? n : Vec2(-n);
    g.manifold_points_W.clear();
    for (const Vec2& p : points) g.manifold_points_W.push_back(p);
    return true;
  };
  const auto face = box2d_reference_face(outline_1, heading_1_rad, outline_2, r2_W - r1_W, heading_2_rad);
  g.normal_from_box2d = face && use_face(face->body, face->index);
  if (!g.normal_from_box2d) {
    use_face(deepest_on_1 ? 1 : 2, deepest_on_1 ? best_1.index : best_2.index);
  }

  g.overlap_W.clear();
  if (g.overlapping) {
    g.overlap_W = intersection(p1, p2);
  } else {
    for (const Vec2& p : g.manifold_points_W) g.overlap_W.push_back(p);
  }
  return g;
}

std::optional<double> distance_to_overlap(const ContactGeometry& g, const Vec2& p_W) {
  if (g.status != ContactStatus::Ok || g.overlap_W.empty()) return std::nullopt;
  return geom::distance_to_polygon(g.overlap_W, p_W);
}

}  // namespace crashfit::sim

#include "sim/fixed_object.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "geom/polygon.h"
#include "sim/contact.h"

namespace crashfit::sim {

namespace {

using geom::cross;

// Outward normal of the edge a → b of a polygon in the vehicle winding (vehicle/outline.h).
Vec2 outward_normal(const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  return Vec2(e.y(), -e.x()) / e.norm();
}

std::vector<Vec2> pole_polygon(const scenario::FixedObjectSpec& o) {
  std::vector<Vec2> c;
  const double R = 0.5 * o.diameter_m;
  // Increasing angle from +x towards +y: the vehicle winding.
  for (int i = 0; i < kPoleSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kPoleSides;
    c.push_back(o.center_W_m + R * Vec2(std::cos(a), std::sin(a)));
  }
  return c;
}

// The subject clipped to a convex clipper (both in the vehicle winding).
std::vector<Vec2> clip_convex(std::vector<Vec2> subject, const std::vector<Vec2>& clipper) {
  for (std::size_t i = 0; i < clipper.size() && !subject.empty(); ++i) {
    const Vec2& a = clipper[i];
    const Vec2& b = clipper[(i + 1) % clipper.size()];
    subject = clip_half_plane(subject, outward_normal(a, b), a);
  }
  return subject;
}

void finish(ObjectContact& c) {
  c.in_contact = c.separation_m <= kContactTolerance_m;
  if (!c.in_contact) c.normal_W.reset();
  c.overlap_centroid_W = polygon_centroid(c.overlap_W);
}

// The wall's unit normal on the side of the point r_W (the vehicle's CG).
Vec2 wall_normal(const scenario::FixedObjectSpec& o, const Vec2& r_W) {
  const Vec2 d = (o.b_W_m - o.a_W_m).normalized();
  Vec2 n(-d.y(), d.x());
  if (n.dot(r_W - o.a_W_m) < 0.0) n = -n;
  return n;
}

}  // namespace

std::optional<Vec2> polygon_centroid(const std::vector<Vec2>& p) {
  if (p.empty()) return std::nullopt;
  double area2 = 0.0;
  Vec2 acc = Vec2::Zero();
  const Vec2 o = p.front();  // relative to the first vertex, so large coordinates do not cancel
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i] - o, b = p[(i + 1) % p.size()] - o;
    const double w = cross(a, b);
    area2 += w;
    acc += w * (a + b);
  }
  if (std::abs(area2) < 2e-12) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : p) mean += v;
    return mean / static_cast<double>(p.size());
  }
  // Shoelace: A = ½·Σ a × b, C = Σ (a + b)·(a × b)/(6·A).
  return o + acc / (3.0 * area2);
}

std::vector<Vec2> clip_half_plane(const std::vector<Vec2>& polygon, const Vec2& n, const Vec2& a) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % polygon.size()];
    const double sp = n.dot(p - a), sq = n.dot(q - a);
    if (sp <= 0.0) out.push_back(p);
    if ((sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

ObjectContact object_contact(const vehicle::Outline& outline, const Vec2& r_W, double heading_rad,
                             const scenario::FixedObjectSpec& o) {
  const std::vector<Vec2> P = vehicle::place(outline, r_W, heading_rad);
  ObjectContact c;
  switch (o.kind) {
    case scenario::FixedObjectKind::Wall: {
      const Vec2 d = (o.b_W_m - o.a_W_m).normalized();
      if (std::abs(cross(d, r_W - o.a_W_m)) < kContactTolerance_m) {
        throw InputError({o.where.file, o.where.line, o.where.key + ".line"},
                         "the wall's line passes through the CG of the vehicle: expected the vehicle on one side of "
                         "its face, its CG off the line");
      }
      const Vec2 n = wall_normal(o, r_W);
      c.separation_m = std::numeric_limits<double>::infinity();
      for (const Vec2& v : P) c.separation_m = std::min(c.separation_m, n.dot(v - o.a_W_m));
      c.normal_W = n;
      c.overlap_W = clip_half_plane(P, n, o.a_W_m);
      break;
    }
    case scenario::FixedObjectKind::Pole: {
      const double R = 0.5 * o.diameter_m;
      const Vec2& ctr = o.center_W_m;
      // Nearest edge and nearest boundary point.
      double d_min = std::numeric_limits<double>::infinity();
      std::size_t k_min = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        const double d = geom::point_segment_distance(ctr, P[i], P[(i + 1) % P.size()]);
        if (d < d_min) {
          d_min = d;
          k_min = i;
        }
      }
      const Vec2& a = P[k_min];
      const Vec2& b = P[(k_min + 1) % P.size()];
      if (geom::inside(P, ctr) || d_min < kContactTolerance_m) {
        // Inside: the distance to the nearest edge's line is the distance to that edge (convex).
        c.separation_m = -(d_min + R);
        c.normal_W = -outward_normal(a, b);
      } else {
        const Vec2 e = b - a;
        const double s = std::clamp(e.dot(ctr - a) / e.squaredNorm(), 0.0, 1.0);
        const Vec2 q = a + s * e;
        c.separation_m = (q - ctr).norm() - R;
        c.normal_W = (q - ctr).normalized();
      }
      c.overlap_W = clip_convex(P, pole_polygon(o));
      break;
    }
    case scenario::FixedObjectKind::Polygon: {
      const vehicle::Outline obstacle = vehicle::polygon_outline(o.polygon_W_m, {o.where.file, o.where.line, o.where.key + ".polygon"});
      const ContactGeometry g = contact_geometry(outline, r_W, heading_rad, obstacle, Vec2::Zero(), 0.0);
      c.separation_m = g.separation_m;
      c.normal_W = g.normal_W;
      c.overlap_W.assign(g.overlap_W.begin(), g.overlap_W.end());
      break;
    }
  }
  finish(c);
  return c;
}

std::vector<Vec2> object_polygon_W(const scenario::FixedObjectSpec& o, const Vec2& vehicle_r_W, double reach_m,
                                   double depth_m) {
  switch (o.kind) {
    case scenario::FixedObjectKind::Wall: {
      const Vec2 d = (o.b_W_m - o.a_W_m).normalized();
      const Vec2 n = wall_normal(o, vehicle_r_W);
      const Vec2 a = o.a_W_m - reach_m * d, b = o.b_W_m + reach_m * d;
      std::vector<Vec2> r = {a, b, b - depth_m * n, a - depth_m * n};
      // The vehicle winding: consecutive edges turn from +x towards +y (positive cross product).
      if (cross(r[1] - r[0], r[2] - r[1]) < 0.0) std::swap(r[1], r[3]);
      return r;
    }
    case scenario::FixedObjectKind::Pole: return pole_polygon(o);
    case scenario::FixedObjectKind::Polygon: return o.polygon_W_m;
  }
  return {};
}

std::vector<Vec2> contact_polygon_W(const scenario::FixedObjectSpec& o, const Vec2& vehicle_r_W) {
  switch (o.kind) {
    case scenario::FixedObjectKind::Wall: return object_polygon_W(o, vehicle_r_W, 50.0, 1.0);
    case scenario::FixedObjectKind::Pole: {
      std::vector<Vec2> c;
      const double rc = 0.5 * o.diameter_m / std::cos(std::numbers::pi / 8.0);
      for (int i = 0; i < 8; ++i) {
        const double a = std::numbers::pi / 4.0 * i;
        c.push_back(o.center_W_m + rc * Vec2(std::cos(a), std::sin(a)));
      }
      return c;
    }
    case scenario::FixedObjectKind::Polygon: return o.polygon_W_m;
  }
  return {};
}

}  // namespace crashfit::sim

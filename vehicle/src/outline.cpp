#include "vehicle/outline.h"

#include <box2d/b2_settings.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

namespace crashfit::vehicle {

// The outline goes to a b2PolygonShape without further checks (sim/src/contact.cpp).
static_assert(kMaxOutlineVertices == b2_maxPolygonVertices);

namespace {

using geom::cross;

// A length in millimetres for a message, to 3 significant digits.
std::string millimetres(double length_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g mm", length_m * 1e3);
  return text;
}

// The signed turning angles at every vertex, sum and signs, of a polygon whose edges are all long
// enough to have a direction.
struct Turns {
  int positive = 0;
  int negative = 0;
  int straight = 0;  // |sin| below kMinOutlineTurnSine
  double total_rad = 0;
  int first_straight = -1;
};

Turns turns(const std::vector<Vec2>& v) {
  Turns t;
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 e0 = v[static_cast<std::size_t>(i)] - v[static_cast<std::size_t>((i + n - 1) % n)];
    const Vec2 e1 = v[static_cast<std::size_t>((i + 1) % n)] - v[static_cast<std::size_t>(i)];
    const double c = cross(e0, e1);
    t.total_rad += std::atan2(c, e0.dot(e1));
    if (std::abs(c) <= kMinOutlineTurnSine * e0.norm() * e1.norm()) {
      ++t.straight;
      if (t.first_straight < 0) t.first_straight = i;
    } else if (c > 0) {
      ++t.positive;
    } else {
      ++t.negative;
    }
  }
  return t;
}

// What is wrong with the polygon, or nullopt. With `allow_reversed`, a polygon in the opposite
// winding passes (the caller reverses it).
std::optional<std::string> problem(const std::vector<Vec2>& v, bool allow_reversed) {
  const int n = static_cast<int>(v.size());
  if (n < 3 || n > kMaxOutlineVertices) {
    return "an outline needs 3 to " + std::to_string(kMaxOutlineVertices) + " vertices (Box2D's polygon limit), got " +
           std::to_string(n);
  }
  for (int i = 0; i < n; ++i) {
    const Vec2& p = v[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      return "vertex " + std::to_string(i + 1) + " (counting from 1) is not a finite number";
    }
  }
  for (int i = 0; i < n; ++i) {
    const double length = (v[static_cast<std::size_t>((i + 1) % n)] - v[static_cast<std::size_t>(i)]).norm();
    if (!(length >= kMinOutlineEdge_m)) {
      return "vertices " + std::to_string(i + 1) + " and " + std::to_string((i + 1) % n + 1) +
             " (counting from 1) are " + millimetres(length) +
             " apart: repeated vertex? every edge must be at least 1 mm long";
    }
  }
  const Turns t = turns(v);
  if (t.straight == n) return "the vertices all lie on one line: the polygon has no area";
  if (t.straight > 0) {
    return "vertex " + std::to_string(t.first_straight + 1) +
           " (counting from 1) lies on the line through its neighbours: leave it out";
  }
  if (t.positive > 0 && t.negative > 0) {
    return "the polygon is not convex (it turns both ways): an outline must be a convex polygon";
  }
  // All turns one way, each of magnitude below π: the total is ±2π·k, and k = 1 for a simple
  // polygon (a star such as a pentagram winds k = 2 times).
  if (std::abs(t.total_rad) > 3.0 * std::numbers::pi) {
    return "the polygon crosses itself (its vertices wind round more than once): list them in order round the "
           "outline";
  }
  if (t.negative > 0 && !allow_reversed) {
    return "the vertices run the wrong way round (the turn from +x towards +y must be positive)";
  }
  return std::nullopt;
}

InputError missing(const scenario::VehicleSpec& v, const std::string& what) {
  return InputError(v.where, "vehicle \"" + v.id + "\": " + what);
}

}  // namespace

Outline rectangle_outline(const scenario::VehicleSpec& v) {
  if (!v.width_m) {
    throw missing(v, "no `width` given: the rectangular outline needs the vehicle's overall width");
  }
  if (!v.front_bumper_to_cg_m) {
    throw missing(v,
                  "neither `front_overhang` nor `front_bumper_to_cg` given: the rectangular outline needs the "
                  "position of the front bumper ahead of the CG");
  }
  const double length = v.length_m, width = *v.width_m, front = *v.front_bumper_to_cg_m;
  if (!std::isfinite(length) || !(length > 0)) throw missing(v, "`length` must be a positive length");
  if (!std::isfinite(width) || !(width > 0)) throw missing(v, "`width` must be a positive length");
  if (!std::isfinite(front) || !(front > 0 && front < length)) {
    throw missing(v, "the front bumper to CG distance (from `front_overhang` or `front_bumper_to_cg`) must lie "
                     "between 0 and the length, so that the CG is inside the body");
  }
  const double rear = front - length, half = width / 2.0;
  return Outline{{Vec2(front, -half), Vec2(front, half), Vec2(rear, half), Vec2(rear, -half)}};
}

Outline polygon_outline(std::vector<Vec2> vertices_B_m, const InputLocation& where) {
  if (const auto p = problem(vertices_B_m, true)) throw InputError(where, *p);
  if (turns(vertices_B_m).negative > 0) std::reverse(vertices_B_m.begin(), vertices_B_m.end());
  return Outline{std::move(vertices_B_m)};
}

Outline vehicle_outline(const scenario::VehicleSpec& v) {
  if (!v.outline_B_m) return rectangle_outline(v);
  Outline o = polygon_outline(*v.outline_B_m, v.outline_where);
  // Counter-clockwise in the drawing's sense (the winding polygon_outline returns): the CG is
  // inside when it lies on the same side of every edge.
  const auto& p = o.vertices_B_m;
  double min_side = std::numeric_limits<double>::infinity(), max_side = -min_side;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    const Vec2 e = b - a;
    const double side = cross(e, Vec2(-a));  // (b − a) × (0 − a)
    min_side = std::min(min_side, side);
    max_side = std::max(max_side, side);
  }
  if (!(min_side > 0.0 || max_side < 0.0)) {
    throw InputError(v.outline_where, "vehicle \"" + v.id + "\": the outline does not hold the CG: the vehicle frame's "
                                      "origin is the CG, so the polygon's points are measured from it (x forward, y right) "
                                      "and must surround it");
  }
  return o;
}

bool is_valid_outline(const Outline& outline) { return !problem(outline.vertices_B_m, false).has_value(); }

std::vector<Vec2> place(const Outline& outline, const Vec2& r_W, double heading_rad) {
  std::vector<Vec2> out;
  out.reserve(outline.vertices_B_m.size());
  for (const Vec2& p_B : outline.vertices_B_m) out.push_back(geom::point_to_W(p_B, r_W, heading_rad));
  return out;
}

}  // namespace crashfit::vehicle

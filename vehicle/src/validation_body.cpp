#include "validation_body.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geom/frames.h"

namespace crashfit::vehicle::checks {

// Appended piece by piece: GCC 12 reports its false positive -Wrestrict (bug 105329) at
// "(" + std::string&& here.
std::string point_text(const Vec2& p, const std::string& unit) {
  std::string text = "(";
  text += num(p.x(), unit);
  text += ", ";
  text += q(p.y(), unit);
  return text + ")";
}

Body body_of(const VehicleSpec& v) {
  Body b;
  if (v.front_bumper_to_cg_m) {
    b.front_m = *v.front_bumper_to_cg_m;
    b.rear_m = b.front_m - v.length_m;
    b.x_exact = true;
  } else {
    const double a = v.cg_to_front_axle_m;
    b.front_m = v.length_m - v.wheelbase_m + a;
    b.rear_m = a - v.length_m;
  }
  if (v.width_m) b.half_width_m = *v.width_m / 2.0;
  if (v.outline_B_m) {
    b.outline = vehicle_outline(v);
    b.polygon = true;
  } else if (v.width_m && v.front_bumper_to_cg_m) {
    b.outline = rectangle_outline(v);
  }
  return b;
}

// Signed distances of p from the outline's edge lines, positive inside (the winding of outline.h).
double depth_in(const Outline& o, const Vec2& p) {
  const auto& v = o.vertices_B_m;
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    depth = std::min(depth, geom::cross(e, p - v[i]) / e.norm());
  }
  return depth;
}

// Distance of p outside a convex outline (0 inside).
double distance_outside(const Outline& o, const Vec2& p) {
  if (depth_in(o, p) >= 0) return 0;
  const auto& v = o.vertices_B_m;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], e = v[(i + 1) % v.size()] - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * e - p).norm());
  }
  return d;
}

// The radius of the largest circle inside a convex outline (the depth of its deepest point): the
// linear programme max t subject to depth of x from every edge line >= t, whose optimum lies where
// three of the constraints meet.
double inradius(const Outline& o) {
  const auto& v = o.vertices_B_m;
  const std::size_t n = v.size();
  std::vector<Vec2> a(n);
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    a[i] = Vec2(-e.y(), e.x()) / e.norm();  // depth_i(x) = a_i·x + c_i
    c[i] = -a[i].dot(v[i]);
  }
  double best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d m;
        m << a[i].x(), a[i].y(), -1, a[j].x(), a[j].y(), -1, a[k].x(), a[k].y(), -1;
        if (std::abs(m.determinant()) < 1e-12) continue;
        const Eigen::Vector3d x = m.fullPivLu().solve(Eigen::Vector3d(-c[i], -c[j], -c[k]));
        const double t = x.z();
        bool feasible = true;
        for (std::size_t l = 0; l < n && feasible; ++l) feasible = a[l].dot(x.head<2>()) + c[l] >= t - 1e-9;
        if (feasible) best = std::max(best, t);
      }
    }
  }
  return best;
}

// "x from -9.437 to 6.397 ft and y from -2.833 to 2.833 ft" (the body as known), for messages.
std::string span_text(const Body& b, const std::string& unit) {
  double x0 = b.rear_m, x1 = b.front_m;
  std::optional<double> y0, y1;
  if (b.half_width_m) y0 = -*b.half_width_m, y1 = *b.half_width_m;
  if (b.polygon) {
    const auto& v = b.outline->vertices_B_m;
    auto x = [](const Vec2& a, const Vec2& c) { return a.x() < c.x(); };
    auto y = [](const Vec2& a, const Vec2& c) { return a.y() < c.y(); };
    x0 = std::min_element(v.begin(), v.end(), x)->x(), x1 = std::max_element(v.begin(), v.end(), x)->x();
    y0 = std::min_element(v.begin(), v.end(), y)->y(), y1 = std::max_element(v.begin(), v.end(), y)->y();
  }
  std::string out = "x from " + num(x0, unit) + " to " + q(x1, unit);
  if (y0) out += " and y from " + num(*y0, unit) + " to " + q(*y1, unit);
  out += " from the CG (";
  if (b.polygon) return out + "its outline polygon)";
  if (b.outline) return out + "the rectangle of its length and width with the front bumper " + q(b.front_m, unit) + " ahead)";
  return out + (b.x_exact ? "its length and front bumper position" : "the widest the length and the axles allow") +
         (b.half_width_m ? ", and its width)" : "; without width nothing bounds y)");
}

// How far p lies outside the body as far as it is known (0 inside or unknown).
double outside_body(const Body& b, const Vec2& p) {
  if (b.outline) return distance_outside(*b.outline, p);
  const double dx = std::max({0.0, p.x() - b.front_m, b.rear_m - p.x()});
  const double dy = b.half_width_m ? std::max(0.0, std::abs(p.y()) - *b.half_width_m) : 0.0;
  return std::hypot(dx, dy);
}

}  // namespace crashfit::vehicle::checks

#include "geom/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crashfit::geom {
namespace {

std::size_t next(std::span<const Vec2> p, std::size_t i) { return i + 1 < p.size() ? i + 1 : 0; }

// |p − q|² for q the point of segment a-b nearest p: q = a + t·(b − a), t clamped to [0, 1].
double point_segment_distance_squared(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

}  // namespace

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) noexcept {
  return std::sqrt(point_segment_distance_squared(p, a, b));
}

bool inside(std::span<const Vec2> polygon, const Vec2& p) noexcept {
  if (polygon.size() < 3) return false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (cross(polygon[next(polygon, i)] - polygon[i], p - polygon[i]) < 0) return false;
  }
  return true;
}

double distance_to_polygon(std::span<const Vec2> polygon, const Vec2& p) noexcept {
  if (inside(polygon, p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    d = std::min(d, point_segment_distance(p, polygon[i], polygon[next(polygon, i)]));
  }
  return d;
}

double signed_distance(std::span<const Vec2> polygon, const Vec2& p) noexcept {
  const std::size_t n = polygon.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  double d2 = std::numeric_limits<double>::infinity();
  bool in = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[j];
    const Vec2& b = polygon[i];
    d2 = std::min(d2, point_segment_distance_squared(p, a, b));
    // Even-odd rule: a ray from p towards +X crosses the edge (half-open in Y, so a vertex on the
    // ray is counted once).
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < x_cross) in = !in;
    }
  }
  const double d = std::sqrt(d2);
  return in ? -d : d;
}

}  // namespace crashfit::geom

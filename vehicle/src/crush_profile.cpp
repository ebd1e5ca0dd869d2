#include "vehicle/crush_profile.h"

#include <algorithm>
#include <cassert>

namespace crashfit::vehicle {

namespace {

// Moments of the region 0 <= depth <= C(s) over the stations, C linear between stations.
// Per segment of width h from C_a to C_b:
//   area          A   = h (C_a + C_b) / 2
//   along-profile ∫s·C ds, with s measured from the segment start: h² (C_a + 2 C_b) / 6
//   depth moment  ∫C²/2 ds = h (C_a² + C_a C_b + C_b²) / 6
struct Moments {
  double area = 0, along = 0, depth = 0;
};

Moments profile_moments(const std::vector<double>& c, double s0, double h) {
  Moments m;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const double ca = c[i], cb = c[i + 1];
    const double s_a = s0 + h * static_cast<double>(i);
    const double area = h * (ca + cb) / 2.0;
    m.area += area;
    m.along += s_a * area + h * h * (ca + 2.0 * cb) / 6.0;
    m.depth += h * (ca * ca + ca * cb + cb * cb) / 6.0;
  }
  return m;
}

InputError missing(const scenario::CrushProfileEvidence& p, const std::string& what) {
  return InputError(p.where, "crush profile \"" + p.label + "\" on vehicle \"" + p.vehicle + "\" needs the vehicle's " + what);
}

}  // namespace

CrushGeometry crush_geometry(const scenario::CrushProfileEvidence& p, const scenario::VehicleSpec& v) {
  assert(p.depths_m.size() >= 2 && p.length_m > 0);
  const std::size_t n = p.depths_m.size();
  const double h = p.length_m / static_cast<double>(n - 1);
  const double s0 = p.offset_m - p.length_m / 2.0;
  const Moments m = profile_moments(p.depths_m, s0, h);
  const auto deepest = std::max_element(p.depths_m.begin(), p.depths_m.end()) - p.depths_m.begin();
  const double s_max = s0 + h * static_cast<double>(deepest);
  const double c_max = p.depths_m[static_cast<std::size_t>(deepest)];
  // A profile of all zeros has no area; its centroid is the middle of the undamaged surface.
  const double s_c = m.area > 0 ? m.along / m.area : p.offset_m;
  const double depth_c = m.area > 0 ? m.depth / m.area : 0.0;

  // (along, inward depth) -> vehicle frame, for the surface the profile was taken on.
  auto place = [&](double s, double depth) -> Eigen::Vector2d {
    using scenario::Side;
    switch (p.side) {
      case Side::Right:
        if (!v.width_m) throw missing(p, "width (vehicles.width)");
        return {s, *v.width_m / 2.0 - depth};
      case Side::Left:
        if (!v.width_m) throw missing(p, "width (vehicles.width)");
        return {s, -*v.width_m / 2.0 + depth};
      case Side::Front:
        if (!v.front_bumper_to_cg_m) throw missing(p, "front bumper position (front_overhang or front_bumper_to_cg)");
        return {*v.front_bumper_to_cg_m - depth, s};
      case Side::Rear:
        if (!v.front_bumper_to_cg_m) throw missing(p, "front bumper position (front_overhang or front_bumper_to_cg)");
        return {-(v.length_m - *v.front_bumper_to_cg_m) + depth, s};
    }
    return {0, 0};
  };
  return {place(s_max, c_max), place(s_c, depth_c), m.area};
}

Eigen::Vector2d crush_point(const CrushGeometry& g, scenario::CrushPoint point) {
  switch (point) {
    case scenario::CrushPoint::MaxCrush: return g.max_crush_B_m;
    case scenario::CrushPoint::Centroid: return g.centroid_B_m;
  }
  return g.centroid_B_m;
}

void resolve_impulse_centroids(scenario::Scenario& s) {
  if (!s.impact || s.impact->centroids_resolved) return;
  scenario::ImpactSpec& imp = *s.impact;
  auto resolve = [&](const std::optional<scenario::CrushReference>& ref, const std::string& vehicle_id, Eigen::Vector2d& r_P) {
    if (!ref) return;
    const scenario::VehicleSpec* v = scenario::find_vehicle(s, vehicle_id);
    for (const auto& c : s.evidence.crush_profiles) {
      if (c.vehicle != vehicle_id || c.label != ref->label) continue;
      const CrushGeometry g = crush_geometry(c, *v);
      r_P = crush_point(g, ref->point);
      return;
    }
    assert(false && "the loader checks that a crush reference names an existing profile");
  };
  resolve(imp.centroid_1_crush, imp.vehicle_1, imp.r_1P_m);
  resolve(imp.centroid_2_crush, imp.vehicle_2, imp.r_2P_m);
  imp.centroids_resolved = true;
}

}  // namespace crashfit::vehicle

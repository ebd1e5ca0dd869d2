// The paper's forward-evaluation maps (Scurlock, Rich & Poe, "Threshold Effects", Figures 27-32).
// Equation numbers are the paper's; frames and signs are those of CONVENTIONS.md.
#include "edr/position_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "units/input_error.h"
#include "units/units.h"
#include "vehicle/inertia.h"
#include "vehicle/outline.h"

namespace crashfit::edr {
namespace {

using geom::cross;

double sign_of(double v) { return v < 0.0 ? -1.0 : 1.0; }

// The breakpoint of the upper bound in reading terms, offset/upper (17.06 kph for the paper's
// corridor): |d| + offset = (1 + upper)·|d| there. Infinite when upper = 0 (the offset branch
// never ends).
double reading_breakpoint(const scenario::CorridorSpec& c) {
  return c.upper_fraction > 0.0 ? c.offset_mps / c.upper_fraction : std::numeric_limits<double>::infinity();
}

Vec2 degrade(const Vec2& reading, const MapInput& c) {
  switch (c.degradation) {
    case MapDegradation::None:
      return reading;
    case MapDegradation::UpperCorridor:
      return Vec2(upper_corridor_reading(reading.x(), c.corridor), upper_corridor_reading(reading.y(), c.corridor));
    case MapDegradation::UpperCorridorLongitudinal:
      return Vec2(upper_corridor_reading(reading.x(), c.corridor), reading.y());
  }
  return reading;
}

Vec2 correct_back(const Vec2& reading, const MapInput& c) {
  switch (c.degradation) {
    case MapDegradation::None:
      return reading;
    case MapDegradation::UpperCorridor:
      return Vec2(corrected_reading(reading.x(), c.corridor), corrected_reading(reading.y(), c.corridor));
    case MapDegradation::UpperCorridorLongitudinal:
      return Vec2(corrected_reading(reading.x(), c.corridor), reading.y());
  }
  return reading;
}

}  // namespace

// Figures 19-20: Δv_EDR = 0 below the threshold, Δv_True − Δv_Offset above it, and the 17 % branch
// of the upper bound, true = (1 + upper)·EDR, beyond the true-value breakpoint
// (1 + upper)·offset/upper.
double upper_corridor_reading(double true_mps, const scenario::CorridorSpec& c) {
  const double m = std::abs(true_mps);
  if (m < c.threshold_mps) return 0.0;
  const double d_break = reading_breakpoint(c);
  const double d = m - c.offset_mps <= d_break ? m - c.offset_mps : m / (1.0 + c.upper_fraction);
  return sign_of(true_mps) * std::max(d, 0.0);
}

double corrected_reading(double reading_mps, const scenario::CorridorSpec& c) {
  if (reading_mps == 0.0) return c.offset_mps;  // Figure 30: 0 kph -> 2.9 kph
  const double m = std::abs(reading_mps);
  const double t = m <= reading_breakpoint(c) ? m + c.offset_mps : (1.0 + c.upper_fraction) * m;
  return sign_of(reading_mps) * t;
}

PositionMapDef position_map_defaults() { return PositionMapDef{}; }

MapGrid covering_grid(double x_min_m, double x_max_m, double y_min_m, double y_max_m, double step_m) {
  assert(step_m > 0.0 && x_max_m >= x_min_m && y_max_m >= y_min_m);
  MapGrid g;
  g.step_m = step_m;
  g.nx = static_cast<int>(std::floor((x_max_m - x_min_m) / step_m)) + 1;
  g.ny = static_cast<int>(std::floor((y_max_m - y_min_m) / step_m)) + 1;
  g.x0_m = 0.5 * (x_min_m + x_max_m) - 0.5 * (g.nx - 1) * step_m;
  g.y0_m = 0.5 * (y_min_m + y_max_m) - 0.5 * (g.ny - 1) * step_m;
  return g;
}

// eqs. (76)-(77) forward, the error model, then eqs. (78) and (81)-(82) back:
// Δv_CG,Est = (1/|R|)·[[d, −b], [−c, a]]·Δv_A,Est, with |R| = 1 + r_P·r_A/k² (eq. 79).
MapCell map_cell(const MapInput& c, const Vec2& r_BA_m, double singular_det_R) {
  MapCell cell;
  const Mat2 R = reading_matrix(c.r_P_m, r_BA_m, c.k_sq_m2);
  cell.reading_true_mps = R * c.dv_cg_true_mps;
  cell.reading_est_mps = degrade(cell.reading_true_mps, c);
  if (c.add_corrections) cell.reading_est_mps = correct_back(cell.reading_est_mps, c);
  cell.det_R = 1.0 + c.r_P_m.dot(r_BA_m) / c.k_sq_m2;
  cell.defined = std::abs(cell.det_R) > singular_det_R;
  if (cell.defined) {
    Mat2 adj;
    adj << R(1, 1), -R(0, 1), -R(1, 0), R(0, 0);
    cell.dv_cg_est_mps = adj * cell.reading_est_mps / cell.det_R;
  }
  return cell;
}

// eq. (67) for Δω, then the corridor bounds of the "Threshold Effects" section.
std::optional<ZeroCorridors> zero_corridors(const Vec2& dv_cg_mps, const Vec2& r_P_m, double k_sq_m2,
                                            double threshold_mps) {
  const double domega = cross(r_P_m, dv_cg_mps) / k_sq_m2;
  if (domega == 0.0 || !std::isfinite(domega)) return std::nullopt;
  ZeroCorridors z;
  z.domega_radps = domega;
  const double xa = (-dv_cg_mps.y() - threshold_mps) / domega;
  const double xb = (-dv_cg_mps.y() + threshold_mps) / domega;
  const double ya = (dv_cg_mps.x() - threshold_mps) / domega;
  const double yb = (dv_cg_mps.x() + threshold_mps) / domega;
  z.x_lo_m = std::min(xa, xb);
  z.x_hi_m = std::max(xa, xb);
  z.y_lo_m = std::min(ya, yb);
  z.y_hi_m = std::max(ya, yb);
  z.box_centre_m = Vec2(0.5 * (z.x_lo_m + z.x_hi_m), 0.5 * (z.y_lo_m + z.y_hi_m));
  z.box_side_m = 2.0 * threshold_mps / std::abs(domega);
  return z;
}

PositionMap position_map(const MapInput& c, const MapGrid& grid, const PositionMapDef& def) {
  assert(c.k_sq_m2 > 0.0 && grid.nx > 0 && grid.ny > 0);
  PositionMap m;
  m.input = c;
  m.grid = grid;
  m.cells.reserve(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny));
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) m.cells.push_back(map_cell(c, grid.position(i, j), def.singular_det_R));
  }
  if (c.r_P_m.norm() > 0.0) m.r0_line = r0_line(c.r_P_m, c.k_sq_m2);
  m.r0_point_m = r0_point(c.dv_cg_true_mps, c.r_P_m, c.k_sq_m2);
  m.zero = zero_corridors(c.dv_cg_true_mps, c.r_P_m, c.k_sq_m2, c.corridor.threshold_mps);
  return m;
}

namespace {

// A distance as the user reads it, in the scenario's display unit ("1 ft", "0.3048 m").
std::string distance_text(double m, units::DisplaySystem display) {
  const std::string_view unit = units::display_unit(units::Dimension::Length, display);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g ", units::from_si(m, unit));
  return buf + std::string(unit);
}

}  // namespace

MapTruth map_truth(const scenario::Scenario& s, const std::string& accelerometer_id) {
  if (!s.impact) throw InputError({s.file, 0, "impact"}, "the position maps need an [impact] table (impulse centroid)");
  const scenario::ImpactSpec& imp = *s.impact;
  const scenario::AccelerometerEvidence* chosen = nullptr;
  const auto in_impact = [&](const scenario::AccelerometerEvidence& a) {
    return a.vehicle == imp.vehicle_1 || a.vehicle == imp.vehicle_2;
  };
  if (!accelerometer_id.empty()) {
    for (const auto& a : s.evidence.accelerometers) {
      if (a.id == accelerometer_id) chosen = &a;
    }
    if (!chosen) {
      throw InputError({s.file, 0, "evidence.accelerometer"},
                       "no accelerometer with id \"" + accelerometer_id + "\" (--truth expects one of the ids of [[evidence.accelerometer]])");
    }
  } else {
    for (const auto frame : {scenario::AccelFrame::Global, scenario::AccelFrame::Local}) {
      for (const auto& a : s.evidence.accelerometers) {
        if (!chosen && a.frame == frame && in_impact(a) && a.r_BA_m.norm() <= kAtCgTolerance_m) chosen = &a;
      }
    }
    if (!chosen) {
      throw InputError({s.file, 0, "evidence.accelerometer"},
                       "the position maps take the true Δv at the CG from an accelerometer at the CG of a vehicle in the "
                       "impact; the scenario has none (add one to [[evidence.accelerometer]])");
    }
  }
  if (!in_impact(*chosen)) {
    throw InputError({chosen->where.file, chosen->where.line, chosen->where.key + ".vehicle"},
                     "accelerometer \"" + chosen->id + "\" is on vehicle \"" + chosen->vehicle +
                         "\", which is not in the impact (expected \"" + imp.vehicle_1 + "\" or \"" + imp.vehicle_2 + "\")");
  }
  if (chosen->r_BA_m.norm() > kAtCgTolerance_m) {
    throw InputError({chosen->where.file, chosen->where.line, chosen->where.key + ".position"},
                     "accelerometer \"" + chosen->id + "\" is " + distance_text(chosen->r_BA_m.norm(), s.display) +
                         " from the CG; the maps need the true Δv at the CG (an accelerometer at position [0, 0])");
  }
  if (imp.object && !imp.centroid_1_given) {
    throw InputError({s.file, imp.where.line, "impact.centroid_1"},
                     "missing key: the position maps need the impulse centroid in the vehicle: give impact.centroid_1 (with "
                     "[impact.object] the impact stage can take it from the outline's overlap with the object, the maps "
                     "cannot)");
  }
  MapTruth t;
  t.accelerometer = chosen;
  t.vehicle = scenario::find_vehicle(s, chosen->vehicle);
  assert(t.vehicle);
  t.r_P_m = chosen->vehicle == imp.vehicle_1 ? imp.r_1P_m : imp.r_2P_m;
  t.k_sq_m2 = vehicle::yaw_inertia(*t.vehicle).value_kgm2 / t.vehicle->mass_kg;
  return t;
}

scenario::CorridorSpec map_corridor(const scenario::Scenario& s) {
  if (s.uncertainty && s.uncertainty->corridor && s.uncertainty->corridor->model != scenario::CorridorModel::None) {
    return *s.uncertainty->corridor;
  }
  return scenario::paper_corridor();
}

std::vector<MapFigure> paper_figures(const scenario::Scenario& s, const MapTruth& truth, const PositionMapDef& def) {
  const vehicle::Outline outline = vehicle::vehicle_outline(*truth.vehicle);
  Vec2 lo = outline.vertices_B_m.front(), hi = lo;
  for (const Vec2& v : outline.vertices_B_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const MapGrid grid = covering_grid(lo.x(), hi.x(), lo.y(), hi.y(), def.grid_step_m);

  MapInput base;
  base.dv_cg_true_mps = truth.accelerometer->dv_mps;
  base.r_P_m = truth.r_P_m;
  base.k_sq_m2 = truth.k_sq_m2;
  base.corridor = map_corridor(s);

  const auto with = [&](MapDegradation d, bool corrections, const Vec2& dv) {
    MapInput c = base;
    c.degradation = d;
    c.add_corrections = corrections;
    c.dv_cg_true_mps = dv;
    return c;
  };
  // The paper's sweep, −90°, −135°, −45°, is for its impulse from the right (Δv_y < 0); for an
  // impulse from the left the same sweep is mirrored (+90°, +135°, +45°), so that a mirrored
  // scenario gives mirrored maps.
  const double side = base.dv_cg_true_mps.y() > 0.0 ? 1.0 : -1.0;
  const auto pdof = [side](double magnitude_deg) {
    const double a = units::to_si(side * magnitude_deg, "deg");
    return Vec2(units::to_si(kPdofSweepDvMph, "mph") * geom::direction(a));
  };
  const Vec2 dv = base.dv_cg_true_mps;
  using D = MapDegradation;
  struct Spec {
    const char* id;
    const char* title;
    bool readings;
    MapInput c;
  };
  const Spec specs[] = {
      {"fig27", "Figure 27: estimated |Δv| at the CG, no thresholds, no corrections", false, with(D::None, false, dv)},
      {"fig28", "Figure 28: true readings |Δv_A| and the zero corridors (reading below the threshold)", true,
       with(D::UpperCorridor, false, dv)},
      {"fig29", "Figure 29: estimated |Δv| at the CG, readings on the corridor's upper bound, no corrections", false,
       with(D::UpperCorridor, false, dv)},
      {"fig30", "Figure 30: estimated |Δv| at the CG, readings on the corridor's upper bound, corrections added back",
       false, with(D::UpperCorridor, true, dv)},
      {"fig31a", "Figure 31a: longitudinal reading on the corridor's upper bound, lateral unmodified", false,
       with(D::UpperCorridorLongitudinal, false, dv)},
      {"fig31b", "Figure 31b: longitudinal reading on the corridor's upper bound and corrected back, lateral unmodified",
       false, with(D::UpperCorridorLongitudinal, true, dv)},
      {"fig32a", "Figure 32a: |Δv| = 5 mph, PDOF %d°, readings unmodified", false, with(D::None, false, pdof(90.0))},
      {"fig32b", "Figure 32b: |Δv| = 5 mph, PDOF %d°, longitudinal reading on the corridor's upper bound", false,
       with(D::UpperCorridorLongitudinal, false, pdof(90.0))},
      {"fig32c", "Figure 32c: |Δv| = 5 mph, PDOF %d°, longitudinal reading on the corridor's upper bound", false,
       with(D::UpperCorridorLongitudinal, false, pdof(135.0))},
      {"fig32d", "Figure 32d: |Δv| = 5 mph, PDOF %d°, longitudinal reading on the corridor's upper bound", false,
       with(D::UpperCorridorLongitudinal, false, pdof(45.0))},
  };
  std::vector<MapFigure> out;
  for (const Spec& sp : specs) {
    std::string title = sp.title;
    if (const auto at = title.find("%d"); at != std::string::npos) {
      const double deg = units::from_si(std::atan2(sp.c.dv_cg_true_mps.y(), sp.c.dv_cg_true_mps.x()), "deg");
      title.replace(at, 2, std::to_string(static_cast<int>(std::lround(deg))));
    }
    out.push_back({sp.id, title, sp.readings, position_map(sp.c, grid, def)});
  }
  return out;
}

}  // namespace crashfit::edr

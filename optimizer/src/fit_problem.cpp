#include "optimizer/fit_problem.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "geom/angle.h"
#include "geom/polygon.h"
#include "edr/scenario_correction.h"
#include "scenario/names.h"
#include "sim/rest_difference.h"
#include "vehicle/crush_profile.h"
#include "vehicle/inertia.h"

namespace crashfit::optimizer {

namespace {

using scenario::FitParameterKind;
using scenario::FitTargetKind;
using units::Dimension;

InputLocation at(const scenario::Scenario& s, const InputLocation& where, const std::string& key) {
  InputLocation w = where;
  if (w.file.empty()) w.file = s.file;
  if (!key.empty()) w.key = w.key.empty() ? key : w.key + "." + key;
  return w;
}

std::string vehicle_list(const scenario::Scenario& s) {
  std::string out;
  for (const auto& v : s.vehicles) out += (out.empty() ? "\"" : ", \"") + v.id + "\"";
  return out;
}

Dimension kind_dimension(FitParameterKind k) {
  switch (k) {
    case FitParameterKind::Speed: return Dimension::Speed;
    case FitParameterKind::Heading:
    case FitParameterKind::ContactAngle:
    case FitParameterKind::Steer: return Dimension::Angle;
    case FitParameterKind::ImpactOffset: return Dimension::Length;
    case FitParameterKind::YawInertia: return Dimension::YawInertia;
    default: return Dimension::Dimensionless;
  }
}

bool needs_vehicle(FitParameterKind k) {
  return k == FitParameterKind::Speed || k == FitParameterKind::Heading || k == FitParameterKind::Brake ||
         k == FitParameterKind::Steer || k == FitParameterKind::YawInertia;
}

const scenario::CrushProfileEvidence* find_crush(const scenario::Scenario& s, const std::string& vehicle,
                                                 const std::string& label) {
  for (const auto& c : s.evidence.crush_profiles) {
    if (c.vehicle == vehicle && c.label == label) return &c;
  }
  return nullptr;
}

// A value as the user reads it: in the scenario's display unit of `d` ("60.00 mph"), so a message
// never shows a bare SI number.
std::string value_text(const scenario::Scenario& s, double si, Dimension d) {
  const std::string_view unit = units::display_unit(d, s.display);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", units::from_si(si, unit));
  return unit.empty() ? std::string(buf) : std::string(buf) + " " + std::string(unit);
}

std::string crush_labels(const scenario::Scenario& s, const std::string& vehicle) {
  std::string out;
  for (const auto& c : s.evidence.crush_profiles) {
    if (c.vehicle == vehicle) out += (out.empty() ? "\"" : ", \"") + c.label + "\"";
  }
  return out.empty() ? "none" : out;
}

// The vehicle's index, checked to be one of the impact's two; its role (1 or 2) in `role`.
int impact_vehicle(const scenario::Scenario& s, const std::string& id, const InputLocation& where, int& role) {
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    if (s.vehicles[i].id != id) continue;
    if (id == s.impact->vehicle_1) {
      role = 1;
    } else if (id == s.impact->vehicle_2) {
      role = 2;
    } else if (s.impact->object) {
      throw InputError(at(s, where, "vehicle"), "vehicle \"" + id + "\" is not in the impact: expected \"" +
                                                    s.impact->vehicle_1 + "\", the one vehicle of the impact with " +
                                                    s.impact->object->name);
    } else {
      throw InputError(at(s, where, "vehicle"), "vehicle \"" + id + "\" is not in the impact: expected \"" +
                                                    s.impact->vehicle_1 + "\" or \"" + s.impact->vehicle_2 + "\"");
    }
    return static_cast<int>(i);
  }
  throw InputError(at(s, where, "vehicle"), id.empty() ? "missing key: expected the id of a vehicle of the impact, one of " +
                                                             vehicle_list(s)
                                                       : "unknown vehicle \"" + id + "\": expected the id of a [[vehicles]] entry, one of " +
                                                             vehicle_list(s));
}

void require_tolerance(const scenario::Scenario& s, const std::optional<double>& tol, const InputLocation& where,
                       const std::string& key, const std::string& example) {
  if (!tol) throw InputError(at(s, where, key), "missing tolerance: every target needs one to scale its residual, e.g. " + key +
                                                    " = " + example);
  if (!(std::isfinite(*tol) && *tol > 0.0)) {
    throw InputError(at(s, where, key), "the tolerance must be finite and > 0, got " + std::to_string(*tol));
  }
}

Residual residual(std::string name, double simulated, double documented, double tol, Dimension d) {
  return {std::move(name), simulated, documented, tol, (simulated - documented) / tol, d};
}

// The likelihood's σ of one residual: the target's sigma key for that component, else its tolerance.
double likelihood_sigma(const scenario::FitTargetSpec& d, const Residual& r) {
  const std::optional<double>* s = &d.sigma;
  if (d.kind == FitTargetKind::Rest) {
    s = r.name == "position"       ? &d.sigma_position_m
        : r.name == "heading"      ? &d.sigma_heading_rad
        : r.name == "displacement" ? &d.sigma_displacement_m
                                   : &d.sigma_rotation_rad;
  }
  return *s ? **s : r.tolerance;
}

std::string edr_ids(const scenario::VehicleSpec& v) {
  std::string out;
  for (const auto& e : v.edrs) out += (out.empty() ? "\"" : ", \"") + e.id + "\"";
  return out.empty() ? "none: the vehicle has no [[vehicles.edrs]]" : out;
}

// Distance from p to the polyline through the path samples.
double distance_to_path(const std::vector<sim::PathSample>& path, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec2 a = path[i].r_W_m;
    if (i + 1 == path.size()) {
      best = std::min(best, (p - a).norm());
      break;
    }
    best = std::min(best, geom::point_segment_distance(p, a, path[i + 1].r_W_m));
  }
  return best;
}

// The problem's event model: its paths only when a target reads them.
sim::EventModel event_model_of(const FitProblem& p) {
  sim::EventModel m = sim::make_event_model(p.base);
  const bool path = std::any_of(p.targets.begin(), p.targets.end(),
                                [](const Target& t) { return t.def.kind == FitTargetKind::PathPoint; });
  for (auto& t : m.trajectory) t.def.record_path = path;
  return m;
}

// Whether a target reads its vehicle's motion after the impact (its trajectory to rest), not only
// the impact.
bool reads_trajectory(const Target& t) {
  switch (t.def.kind) {
    case FitTargetKind::Rest:
    case FitTargetKind::PathPoint: return true;
    case FitTargetKind::Bound:
      return t.def.quantity == scenario::FitBoundQuantity::TimeToRest || t.def.quantity == scenario::FitBoundQuantity::PathLength;
    case FitTargetKind::ImpactPoint:
    case FitTargetKind::Dv:
    case FitTargetKind::Domega:
    case FitTargetKind::Speed:
    case FitTargetKind::EdrDv: return false;
  }
  return true;
}

// The event as an evaluation runs it: the trajectories of the vehicles whose motion a target reads,
// and no secondary contacts (the reports' full run looks for them: evaluate() with an event), as
// no target reads them.
sim::EventDef evaluation_event_def(const FitProblem& p) {
  sim::EventDef d = sim::event_defaults();
  d.check_secondary_contacts = false;
  d.trajectories = {false, false};
  for (const Target& t : p.targets) {
    if (reads_trajectory(t)) d.trajectories[static_cast<std::size_t>(t.role - 1)] = true;
  }
  return d;
}

}  // namespace

FitProblem make_fit_problem(const scenario::Scenario& s, const scenario::FitSpec& fit) {
  FitProblem p;
  p.base = s;
  p.variant = fit.variant;
  p.description = fit.description;
  vehicle::resolve_impulse_centroids(p.base);
  const scenario::Scenario& b = p.base;
  const InputLocation fit_where = at(b, fit.where, fit.where.key.empty() ? "fit" : "");
  if (!b.impact) throw InputError({b.file, 0, "impact"}, "the fit needs an [impact] section");
  if (fit.parameters.empty()) {
    throw InputError(fit_where, "no free parameters: list at least one [[fit.parameters]] entry (parameter = \"speed\", "
                                "\"heading\", \"impact_offset\", \"contact_angle\", \"restitution\", \"friction\", "
                                "\"road_friction\", \"brake\" or \"steer\")");
  }
  if (fit.targets.empty()) {
    throw InputError(fit_where, "no targets: list at least one [[fit.targets]] entry (target = \"rest\", \"path_point\", "
                                "\"impact_point\", \"dv\", \"domega\" or \"bound\")");
  }

  for (const auto& d : fit.parameters) {
    Parameter q;
    q.def = d;
    q.dimension = kind_dimension(d.kind);
    const std::string kind(scenario::name(d.kind));
    if (!std::isfinite(d.initial) || !std::isfinite(d.lower) || !std::isfinite(d.upper)) {
      throw InputError(at(b, d.where, std::isfinite(d.initial) ? "bounds" : "initial"),
                       "parameter \"" + kind + "\" needs a finite initial value and finite bounds [lower, upper]");
    }
    if (!(d.lower < d.upper)) {
      throw InputError(at(b, d.where, "bounds"), "the bounds of \"" + kind + "\" must satisfy lower < upper, got [" +
                                                     value_text(b, d.lower, q.dimension) + ", " +
                                                     value_text(b, d.upper, q.dimension) + "]");
    }
    if (d.initial < d.lower || d.initial > d.upper) {
      throw InputError(at(b, d.where, "initial"), "the initial value of \"" + kind + "\" (" + value_text(b, d.initial, q.dimension) +
                                                      ") is outside its bounds [" + value_text(b, d.lower, q.dimension) +
                                                      ", " + value_text(b, d.upper, q.dimension) +
                                                      "]: expected lower <= initial <= upper");
    }
    if (needs_vehicle(d.kind)) {
      int role = 0;
      q.vehicle_index = impact_vehicle(b, d.vehicle, d.where, role);
      q.motion = role;
      q.name = d.vehicle;
    }
    switch (d.kind) {
      case FitParameterKind::Speed:
      case FitParameterKind::Heading:
        if (!(q.motion == 1 ? b.impact->motion_1 : b.impact->motion_2)) {
          throw InputError(at(b, d.where, "vehicle"), "\"" + kind + "\" of \"" + d.vehicle + "\" needs [impact.motion_" +
                                                          std::to_string(q.motion) + "]");
        }
        if (d.kind == FitParameterKind::Speed && d.lower < 0.0) {
          throw InputError(at(b, d.where, "bounds"), "a speed is >= 0 (along the heading): expected lower >= 0");
        }
        q.name += "." + kind;
        break;
      case FitParameterKind::Brake:
      case FitParameterKind::Steer: {
        const auto& v = b.vehicles[static_cast<std::size_t>(q.vehicle_index)];
        if (d.wheel < 0 || d.wheel > scenario::kFitFrontWheels) {
          throw InputError(at(b, d.where, "wheel"), "\"" + kind + "\" needs wheel = \"front_left\", \"front_right\", "
                                                        "\"rear_left\", \"rear_right\" or \"front\" (both front wheels)");
        }
        if (!v.wheels) {
          throw InputError(at(b, d.where, "wheel"), "vehicle \"" + v.id + "\" has no [vehicles.wheels] to set the " + kind +
                                                        " of: give its four wheels' post-impact states");
        }
        if (d.kind == FitParameterKind::Brake && (d.lower < 0.0 || d.upper > 1.0)) {
          throw InputError(at(b, d.where, "bounds"), "a braking fraction lies in [0, 1] of the available friction");
        }
        if (d.kind == FitParameterKind::Steer && (std::abs(d.lower) > std::numbers::pi / 2 || std::abs(d.upper) > std::numbers::pi / 2)) {
          throw InputError(at(b, d.where, "bounds"), "a steer angle lies within ±90 deg");
        }
        q.name += "." + (d.wheel == scenario::kFitFrontWheels ? std::string("front")
                                                               : std::string(scenario::kWheelNames[static_cast<std::size_t>(d.wheel)])) +
                  "." + kind;
        break;
      }
      case FitParameterKind::YawInertia: {
        if (!(d.lower > 0.0)) throw InputError(at(b, d.where, "bounds"), "a yaw inertia is > 0");
        q.name += ".yaw_inertia";
        // An estimated inertia (yaw_inertia = "estimate") without a prior in the file takes the
        // estimate's measured accuracy as its prior: normal about the estimate with its standard
        // deviation of 7.86 % (NHTSA's measurements, vehicle/inertia.h), as the Monte Carlo does.
        const auto& v = b.vehicles[static_cast<std::size_t>(q.vehicle_index)];
        if (!v.yaw_inertia_kgm2 && d.prior.kind == scenario::FitPriorKind::Uniform && d.prior.source.empty()) {
          const double est = vehicle::yaw_inertia(v).value_kgm2;
          q.def.prior.kind = scenario::FitPriorKind::Normal;
          q.def.prior.mean = est;
          q.def.prior.sd = vehicle::kMacInnisRelativeSd * est;
          q.def.prior.source = "the yaw-inertia estimate (MacInnis et al., SAE 970951) with its measured spread, 7.86 % "
                               "(NHTSA's measurements, docs/validation.md)";
        }
        break;
      }
      case FitParameterKind::ImpactOffset: {
        if (b.impact->object && !b.impact->centroid_1_given) {
          throw InputError(at(b, d.where, "parameter"),
                           "impact_offset moves impact.centroid_1, and this impact with " + b.impact->object->name +
                               " takes its impact point from the outline's overlap with it: give impact.centroid_1");
        }
        std::string label = d.crush;
        if (label.empty() && b.impact->centroid_1_crush) label = b.impact->centroid_1_crush->label;
        if (label.empty()) {
          for (const auto& t : fit.targets) {
            if (t.kind == FitTargetKind::ImpactPoint && t.vehicle == b.impact->vehicle_1) label = t.crush;
          }
        }
        if (label.empty()) {
          throw InputError(at(b, d.where, "crush"), "impact_offset moves the impact point along vehicle 1's damaged side: give "
                                                    "crush = \"<label>\" of one of " + b.impact->vehicle_1 +
                                                        "'s [[evidence.crush]] profiles (" + crush_labels(b, b.impact->vehicle_1) + ")");
        }
        const auto* c = find_crush(b, b.impact->vehicle_1, label);
        if (!c) {
          throw InputError(at(b, d.where, "crush"), "unknown crush profile \"" + label + "\" of \"" + b.impact->vehicle_1 +
                                                        "\": expected one of " + crush_labels(b, b.impact->vehicle_1));
        }
        const bool along_x = c->side == scenario::Side::Left || c->side == scenario::Side::Right;
        q.offset_dir_1 = along_x ? Vec2(1.0, 0.0) : Vec2(0.0, 1.0);
        q.name = "impact.offset";
        break;
      }
      case FitParameterKind::ContactAngle: q.name = "impact.contact_angle"; break;
      case FitParameterKind::Restitution:
        if (d.lower < 0.0 || d.upper > 1.0) throw InputError(at(b, d.where, "bounds"), "restitution lies in [0, 1]");
        q.name = "impact.restitution";
        break;
      case FitParameterKind::Friction:
        if (d.lower < 0.0) throw InputError(at(b, d.where, "bounds"), "inter-vehicle friction is >= 0");
        q.name = "impact.friction";
        break;
      case FitParameterKind::RoadFriction:
        if (!b.road) throw InputError(at(b, d.where, "parameter"), "road_friction needs a [road] section");
        if (d.lower <= 0.0) throw InputError(at(b, d.where, "bounds"), "road friction is > 0");
        q.name = "road.friction";
        break;
    }
    for (const auto& other : p.parameters) {
      if (other.name == q.name) throw InputError(at(b, d.where, "parameter"), "parameter \"" + q.name + "\" is listed twice");
    }
    p.parameters.push_back(std::move(q));
  }

  for (const auto& d : fit.targets) {
    Target t;
    t.def = d;
    const int vi = impact_vehicle(b, d.vehicle, d.where, t.role);
    const auto& v = b.vehicles[static_cast<std::size_t>(vi)];
    const bool rest = d.kind == FitTargetKind::Rest;
    if (rest && d.sigma) {
      throw InputError(at(b, d.where, "sigma"), "a rest target states its σ per component: sigma_position, sigma_heading, "
                                                "sigma_displacement or sigma_rotation");
    }
    if (!rest && (d.sigma_position_m || d.sigma_heading_rad || d.sigma_displacement_m || d.sigma_rotation_rad)) {
      throw InputError(at(b, d.where, d.sigma_position_m ? "sigma_position" : d.sigma_heading_rad ? "sigma_heading" : d.sigma_displacement_m ? "sigma_displacement" : "sigma_rotation"),
                       "only a rest target has per-component σ keys; this target takes sigma");
    }
    t.name = d.vehicle + "." + std::string(scenario::name(d.kind));  // an EDR's target names its EDR (below)
    switch (d.kind) {
      case FitTargetKind::Rest: {
        for (std::size_t i = 0; i < b.evidence.rests.size() && t.rest_index < 0; ++i) {
          if (b.evidence.rests[i].vehicle == d.vehicle) t.rest_index = static_cast<int>(i);
        }
        if (t.rest_index < 0) {
          throw InputError(at(b, d.where, "vehicle"), "a rest target needs a documented rest: no [[evidence.rest]] for \"" +
                                                          d.vehicle + "\"");
        }
        const scenario::RestEvidence& rest = b.evidence.rests[static_cast<std::size_t>(t.rest_index)];
        if (rest.position_W_m) require_tolerance(b, d.tolerance_position_m, d.where, "tolerance_position", "\"1 ft\"");
        if (rest.heading_rad) require_tolerance(b, d.tolerance_heading_rad, d.where, "tolerance_heading", "\"5 deg\"");
        if (rest.cg_displacement_m) {
          require_tolerance(b, d.tolerance_displacement_m, d.where, "tolerance_displacement", "\"1 ft\"");
        }
        if (rest.rotation_rad) require_tolerance(b, d.tolerance_rotation_rad, d.where, "tolerance_rotation", "\"5 deg\"");
        break;
      }
      case FitTargetKind::PathPoint:
        if (!d.point_W_m) throw InputError(at(b, d.where, "point"), "missing key: a path_point target needs point = [\"X\", \"Y\"]");
        require_tolerance(b, d.tolerance, d.where, "tolerance", "\"1 ft\"");
        break;
      case FitTargetKind::ImpactPoint: {
        const auto* c = find_crush(b, d.vehicle, d.crush);
        if (!c) {
          throw InputError(at(b, d.where, "crush"), "unknown crush profile \"" + d.crush + "\" of \"" + d.vehicle +
                                                        "\": expected one of " + crush_labels(b, d.vehicle));
        }
        const vehicle::CrushGeometry g = vehicle::crush_geometry(*c, v);
        t.crush_point_B_m = vehicle::crush_point(g, d.point);
        require_tolerance(b, d.tolerance, d.where, "tolerance", "\"2 in\"");
        break;
      }
      case FitTargetKind::Dv:
        if (!d.dv_B_mps) throw InputError(at(b, d.where, "dv"), "missing key: a dv target needs dv = [\"x\", \"y\"] (vehicle frame)");
        require_tolerance(b, d.tolerance, d.where, "tolerance", "\"0.5 mph\"");
        break;
      case FitTargetKind::Domega:
        if (!d.domega_radps) throw InputError(at(b, d.where, "domega"), "missing key: a domega target needs domega = \"... deg/s\"");
        require_tolerance(b, d.tolerance, d.where, "tolerance", "\"5 deg/s\"");
        break;
      case FitTargetKind::Speed:
        if (!d.speed_mps) throw InputError(at(b, d.where, "speed"), "missing key: a speed target needs speed = \"... mph\" (the recorded pre-crash speed)");
        require_tolerance(b, d.tolerance, d.where, "tolerance", "\"2 mph\"");
        break;
      case FitTargetKind::EdrDv: {
        if (d.edr.empty()) throw InputError(at(b, d.where, "edr"), "missing key: an edr_dv target needs edr = \"<id>\", one of " + edr_ids(v));
        const scenario::EdrSpec* edr = nullptr;
        for (const auto& e : v.edrs)
          if (e.id == d.edr) edr = &e;
        if (edr == nullptr) {
          throw InputError(at(b, d.where, "edr"), "unknown EDR \"" + d.edr + "\" of \"" + d.vehicle + "\": expected one of " + edr_ids(v));
        }
        const edr::ScenarioCorrection c = edr::correct_scenario(b, d.edr, edr::correction_defaults());
        const edr::EdrCorrection* mine = nullptr;
        for (const auto& ec : c.edrs)
          if (ec.vehicle == &v && ec.edr != nullptr && ec.edr->id == d.edr) mine = &ec;
        if (mine == nullptr || !mine->result.corrected) {
          throw InputError(at(b, d.where, "edr"), "EDR \"" + d.edr + "\" cannot be corrected to the CG (its R is singular, "
                                                      "or it records no impulse): it gives no Δv evidence; see crashfit correct");
        }
        t.edr_dv_B_mps = mine->result.corrected->dv_1_mps;
        if (d.tolerance) {
          require_tolerance(b, d.tolerance, d.where, "tolerance", "\"1 mph\"");
          t.edr_tolerance_B_mps = Vec2::Constant(*d.tolerance);
        } else {
          t.tolerance_from_monte_carlo = true;
        }
        t.name = d.vehicle + ".edr_" + d.edr;
        break;
      }
      case FitTargetKind::Bound:
        if (!d.lower && !d.upper) throw InputError(at(b, d.where, "lower"), "a bound target needs lower, upper or both");
        if (d.lower && d.upper && !(*d.lower <= *d.upper)) {
          throw InputError(at(b, d.where, "upper"), "a bound target needs lower <= upper");
        }
        require_tolerance(b, d.tolerance, d.where, "tolerance", "a value in the quantity's unit");
        break;
    }
    p.targets.push_back(std::move(t));
  }
  if (!b.road) {
    throw InputError({b.file, 0, "road"}, "the fit simulates the trajectories to rest, which need a [road] section");
  }
  p.model = event_model_of(p);
  return p;
}

FitProblem::FitProblem(const FitProblem& o)
    : base(o.base), parameters(o.parameters), targets(o.targets), variant(o.variant), description(o.description),
      model(o.base.impact ? event_model_of(*this) : sim::EventModel{}) {}

FitProblem::FitProblem(FitProblem&& o) noexcept(false)
    : base(std::move(o.base)), parameters(std::move(o.parameters)), targets(std::move(o.targets)),
      variant(std::move(o.variant)), description(std::move(o.description)),
      model(base.impact ? event_model_of(*this) : sim::EventModel{}) {}

FitProblem& FitProblem::operator=(const FitProblem& o) {
  if (this != &o) *this = FitProblem(o);
  return *this;
}

FitProblem& FitProblem::operator=(FitProblem&& o) noexcept(false) {
  base = std::move(o.base);
  parameters = std::move(o.parameters);
  targets = std::move(o.targets);
  variant = std::move(o.variant);
  description = std::move(o.description);
  model = base.impact ? event_model_of(*this) : sim::EventModel{};
  return *this;
}

scenario::Scenario apply_parameters(const FitProblem& p, const std::vector<double>& x) {
  assert(x.size() == p.parameters.size());
  scenario::Scenario s = p.base;
  scenario::ImpactSpec& imp = *s.impact;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Parameter& q = p.parameters[i];
    const double v = x[i];
    switch (q.def.kind) {
      case FitParameterKind::Speed: {
        scenario::MotionSpec& m = q.motion == 1 ? *imp.motion_1 : *imp.motion_2;
        m.v_W_mps = v * geom::direction(m.heading_rad);
        break;
      }
      case FitParameterKind::Heading: {
        scenario::MotionSpec& m = q.motion == 1 ? *imp.motion_1 : *imp.motion_2;
        m.v_W_mps = geom::rotate(geom::rot(v - m.heading_rad), m.v_W_mps);
        m.heading_rad = v;
        break;
      }
      case FitParameterKind::ImpactOffset: imp.r_1P_m += v * q.offset_dir_1; break;
      case FitParameterKind::ContactAngle: imp.normal_in_1_rad = v; break;
      case FitParameterKind::Restitution: imp.restitution = v; break;
      case FitParameterKind::Friction: imp.friction_cap = v; break;
      case FitParameterKind::RoadFriction: s.road->friction = v; break;
      case FitParameterKind::YawInertia: s.vehicles[static_cast<std::size_t>(q.vehicle_index)].yaw_inertia_kgm2 = v; break;
      case FitParameterKind::Brake:
      case FitParameterKind::Steer: {
        auto& wheels = *s.vehicles[static_cast<std::size_t>(q.vehicle_index)].wheels;
        const bool front = q.def.wheel == scenario::kFitFrontWheels;
        for (int i = front ? 0 : q.def.wheel; i <= (front ? 1 : q.def.wheel); ++i) {
          scenario::WheelSpec& w = wheels[static_cast<std::size_t>(i)];
          if (q.def.kind == FitParameterKind::Steer) {
            w.steer_rad = v;
          } else {
            w.mode = scenario::WheelMode::Braked;
            w.brake_fraction = v;
          }
        }
        break;
      }
    }
  }
  // A speed applied before a heading of the same vehicle is turned with it above; one applied
  // after it uses the new heading. Either order gives v along ψ.
  if (imp.motion_1 && imp.motion_2) imp.heading_2_in_1_rad = imp.motion_2->heading_rad - imp.motion_1->heading_rad;
  return s;
}

void set_parameters(const FitProblem& p, const double* x, sim::EventModel& m) {
  const sim::EventModel& b = p.model;
  sim::ImpactSetup& imp = m.impact;
  imp.state_1 = b.impact.state_1;
  imp.state_2 = b.impact.state_2;
  imp.r_1P_m = b.impact.r_1P_m;
  imp.normal_in_1_rad = b.impact.normal_in_1_rad;
  imp.def = b.impact.def;
  imp.inertia_1 = b.impact.inertia_1;
  imp.inertia_2 = b.impact.inertia_2;
  for (std::size_t k = 0; k < m.trajectory.size(); ++k) {
    m.trajectory[k].road.mu = b.trajectory[k].road.mu;
    m.trajectory[k].yaw_inertia_kgm2 = b.trajectory[k].yaw_inertia_kgm2;
    m.trajectory[k].wheel_params = b.trajectory[k].wheel_params;
  }
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    const Parameter& q = p.parameters[i];
    const double v = x[i];
    // The vehicle's place in the impact: 0 for impact.vehicle_1, 1 for impact.vehicle_2.
    const auto role = [&] {
      return static_cast<std::size_t>(&p.base.vehicles[static_cast<std::size_t>(q.vehicle_index)] == imp.vehicle_1 ? 0 : 1);
    };
    switch (q.def.kind) {
      case FitParameterKind::Speed: {
        sim::BodyState& st = q.motion == 1 ? imp.state_1 : imp.state_2;
        st.v_W_mps = v * geom::direction(st.heading_rad);
        break;
      }
      case FitParameterKind::Heading: {
        sim::BodyState& st = q.motion == 1 ? imp.state_1 : imp.state_2;
        st.v_W_mps = geom::rotate(geom::rot(v - st.heading_rad), st.v_W_mps);
        st.heading_rad = v;
        break;
      }
      case FitParameterKind::ImpactOffset: imp.r_1P_m += v * q.offset_dir_1; break;
      case FitParameterKind::ContactAngle: imp.normal_in_1_rad = v; break;
      case FitParameterKind::Restitution: imp.def.restitution = v; break;
      case FitParameterKind::Friction: imp.def.friction_cap = v; break;
      case FitParameterKind::RoadFriction:
        for (auto& t : m.trajectory) t.road.mu = v;
        break;
      case FitParameterKind::YawInertia: {
        const std::size_t k = role();
        (k == 0 ? imp.inertia_1 : imp.inertia_2) = {v, vehicle::InertiaSource::Given};
        m.trajectory[k].yaw_inertia_kgm2 = v;
        break;
      }
      case FitParameterKind::Brake:
      case FitParameterKind::Steer: {
        auto& wheels = m.trajectory[role()].wheel_params;
        const bool front = q.def.wheel == scenario::kFitFrontWheels;
        for (int w = front ? 0 : q.def.wheel; w <= (front ? 1 : q.def.wheel); ++w) {
          tire::WheelParams& wp = wheels[static_cast<std::size_t>(w)];
          if (q.def.kind == FitParameterKind::Steer) {
            wp.steer_rad = v;
          } else {
            wp.mode = scenario::WheelMode::Braked;
            wp.brake_fraction = v;
          }
        }
        break;
      }
    }
  }
}

Evaluation evaluate_targets(const FitProblem& p, const sim::EventResult& e) {
  Evaluation ev;
  evaluate_targets(p, e, ev);
  return ev;
}

void evaluate_targets(const FitProblem& p, const sim::EventResult& e, Evaluation& ev) {
  ev.ok = true;
  ev.failure.clear();
  ev.objective = 0.0;
  ev.chi_square = 0.0;
  ev.targets.resize(p.targets.size());
  const sim::BodyState* pre[] = {&e.impact.input.state_1, &e.impact.input.state_2};
  const sim::BodyImpact* post[] = {&e.impact.result.body_1, &e.impact.result.body_2};
  for (std::size_t ti = 0; ti < p.targets.size(); ++ti) {
    const Target& t = p.targets[ti];
    TargetEvaluation& te = ev.targets[ti];
    te.name = t.name;
    te.residuals.clear();
    te.objective = 0.0;
    te.chi_square = 0.0;
    const std::size_t k = static_cast<std::size_t>(t.role - 1);
    const sim::TrajectoryResult& tr = e.vehicles[k].trajectory;
    const scenario::FitTargetSpec& d = t.def;
    switch (d.kind) {
      case FitTargetKind::Rest: {
        const scenario::RestEvidence& r = p.base.evidence.rests[static_cast<std::size_t>(t.rest_index)];
        const sim::RestDifference diff = sim::rest_difference(tr, r);
        if (diff.offset_W_m) {
          const double distance = diff.offset_W_m->norm();
          te.residuals.push_back({"position", distance, 0.0, *d.tolerance_position_m, distance / *d.tolerance_position_m,
                                  Dimension::Length});
        }
        if (diff.heading_rad) {
          const double dpsi = *diff.heading_rad;
          te.residuals.push_back({"heading", *r.heading_rad + dpsi, *r.heading_rad, *d.tolerance_heading_rad,
                                  dpsi / *d.tolerance_heading_rad, Dimension::Angle});
        }
        if (r.cg_displacement_m) {
          te.residuals.push_back(residual("displacement", tr.cg_displacement_m, *r.cg_displacement_m, *d.tolerance_displacement_m,
                                          Dimension::Length));
        }
        if (r.rotation_rad) {
          te.residuals.push_back(residual("rotation", tr.total_rotation_rad, *r.rotation_rad, *d.tolerance_rotation_rad, Dimension::Angle));
        }
        break;
      }
      case FitTargetKind::PathPoint: {
        const double dist = distance_to_path(tr.path, *d.point_W_m);
        te.residuals.push_back({"distance", dist, 0.0, *d.tolerance, dist / *d.tolerance, Dimension::Length});
        break;
      }
      case FitTargetKind::ImpactPoint: {
        // Both components in the vehicle's frame: the impact point P of the simulated impact
        // against the crush point, each scaled by the tolerance (Σ² = |P − C|²/tol²).
        const Vec2 p_B = geom::to_B(pre[k]->heading_rad, e.impact.input.contact.p_W_m - pre[k]->r_W_m);
        te.residuals.push_back(residual("x", p_B.x(), t.crush_point_B_m.x(), *d.tolerance, Dimension::Length));
        te.residuals.push_back(residual("y", p_B.y(), t.crush_point_B_m.y(), *d.tolerance, Dimension::Length));
        break;
      }
      case FitTargetKind::Dv:
        te.residuals.push_back(residual("dv_x", post[k]->dv_B_mps.x(), d.dv_B_mps->x(), *d.tolerance, Dimension::Speed));
        te.residuals.push_back(residual("dv_y", post[k]->dv_B_mps.y(), d.dv_B_mps->y(), *d.tolerance, Dimension::Speed));
        break;
      case FitTargetKind::Domega:
        te.residuals.push_back(residual("domega", post[k]->dyaw_rate_radps, *d.domega_radps, *d.tolerance, Dimension::AngularRate));
        break;
      case FitTargetKind::Speed:
        te.residuals.push_back(residual("speed", pre[k]->v_W_mps.norm(), *d.speed_mps, *d.tolerance, Dimension::Speed));
        break;
      case FitTargetKind::EdrDv:
        te.residuals.push_back(residual("dv_x", post[k]->dv_B_mps.x(), t.edr_dv_B_mps.x(), t.edr_tolerance_B_mps.x(), Dimension::Speed));
        te.residuals.push_back(residual("dv_y", post[k]->dv_B_mps.y(), t.edr_dv_B_mps.y(), t.edr_tolerance_B_mps.y(), Dimension::Speed));
        break;
      case FitTargetKind::Bound: {
        double value = 0.0;
        Dimension dim = Dimension::Speed;
        std::string name;
        switch (d.quantity) {
          case scenario::FitBoundQuantity::ImpactSpeed: value = pre[k]->v_W_mps.norm(); name = "impact_speed"; break;
          case scenario::FitBoundQuantity::Dv: value = post[k]->dv_B_mps.norm(); name = "dv"; break;
          case scenario::FitBoundQuantity::Domega:
            value = post[k]->dyaw_rate_radps;
            dim = Dimension::AngularRate;
            name = "domega";
            break;
          case scenario::FitBoundQuantity::TimeToRest:
            value = tr.time_to_rest_s;
            dim = Dimension::Time;
            name = "time_to_rest";
            break;
          case scenario::FitBoundQuantity::PathLength:
            value = tr.path_length_m;
            dim = Dimension::Length;
            name = "path_length";
            break;
        }
        double limit = value, excess = 0.0;
        if (d.lower && value < *d.lower) {
          limit = *d.lower;
          excess = value - *d.lower;
        } else if (d.upper && value > *d.upper) {
          limit = *d.upper;
          excess = value - *d.upper;
        } else {
          limit = d.lower && d.upper ? (std::abs(value - *d.lower) < std::abs(value - *d.upper) ? *d.lower : *d.upper)
                                     : (d.lower ? *d.lower : *d.upper);
        }
        te.residuals.push_back({name, value, limit, *d.tolerance, excess / *d.tolerance, dim});
        break;
      }
    }
    for (auto& r : te.residuals) {
      r.sigma = likelihood_sigma(d, r);
      te.objective += r.scaled * r.scaled;
      const double z = r.scaled * (r.tolerance / r.sigma);
      te.chi_square += z * z;
    }
    ev.objective += te.objective;
    ev.chi_square += te.chi_square;
  }
}

namespace {

// Why a simulated event fails as an evaluation, or empty: the impulse model refused the impact, or
// a trajectory could not be finished.
std::string event_failure(const sim::EventResult& e) {
  if (e.impact.result.status != sim::ImpactStatus::Ok) {
    return std::string("the impulse model refused the impact: ") + sim::status_name(e.impact.result.status);
  }
  for (const auto& run : e.vehicles) {
    if (!run.simulated) continue;
    const auto st = run.trajectory.status;
    if (st == sim::TrajectoryStatus::SolverFailure || st == sim::TrajectoryStatus::InvalidInput) {
      return run.vehicle->id + "'s trajectory: " + sim::status_name(st) +
             (run.trajectory.cvode_flag_name.empty() ? "" : " (" + run.trajectory.cvode_flag_name + ")") +
             (run.trajectory.message.empty() ? "" : ": " + run.trajectory.message);
    }
  }
  return {};
}

// The targets' residuals on a simulated event into `ev`, or its failure.
void evaluate_event(const FitProblem& p, const sim::EventResult& e, Evaluation& ev) {
  std::string failure = event_failure(e);
  if (failure.empty()) {
    evaluate_targets(p, e, ev);
    if (std::isfinite(ev.objective)) return;
    failure = "a residual was not finite";
  }
  ev = Evaluation{};
  ev.failure = std::move(failure);
}

void fail_with(Evaluation& ev, std::string failure) {
  ev = Evaluation{};
  ev.failure = std::move(failure);
}

}  // namespace

Workspace make_workspace(const FitProblem& p) { return Workspace{p.model, {}, {}}; }

const Evaluation& evaluate(const FitProblem& p, const double* x, Workspace& ws) {
  try {
    set_parameters(p, x, ws.model);
    sim::simulate_event(ws.model, evaluation_event_def(p), ws.event);
    evaluate_event(p, ws.event, ws.evaluation);
  } catch (const InputError& err) {
    fail_with(ws.evaluation, std::string("the parameters give an invalid scenario: ") + err.what());
  } catch (const ComputationError& err) {
    fail_with(ws.evaluation, std::string("computation failed: ") + err.what());
  }
  return ws.evaluation;
}

Evaluation evaluate(const FitProblem& p, const std::vector<double>& x, scenario::Scenario* scenario_out, sim::EventResult* event) {
  assert(x.size() == p.parameters.size());
  if (scenario_out == nullptr && event == nullptr) {
    Workspace ws = make_workspace(p);
    return evaluate(p, x.data(), ws);
  }
  scenario::Scenario local;
  scenario::Scenario& s = scenario_out ? *scenario_out : local;
  Evaluation ev;
  try {
    s = apply_parameters(p, x);
    sim::EventResult e = sim::simulate_event(s);
    evaluate_event(p, e, ev);
    if (event) *event = std::move(e);
  } catch (const InputError& err) {
    fail_with(ev, std::string("the parameters give an invalid scenario: ") + err.what());
  } catch (const ComputationError& err) {
    fail_with(ev, std::string("computation failed: ") + err.what());
  }
  return ev;
}

CrossCheckIndependence cross_check_independence(const FitProblem& p) {
  CrossCheckIndependence c;
  for (const Target& t : p.targets) {
    const auto& d = t.def;
    const bool impact_measure =
        d.kind == FitTargetKind::Dv || d.kind == FitTargetKind::Domega || d.kind == FitTargetKind::EdrDv ||
        (d.kind == FitTargetKind::Bound &&
         (d.quantity == scenario::FitBoundQuantity::Dv || d.quantity == scenario::FitBoundQuantity::Domega));
    if (impact_measure) {
      c.independent = false;
      c.targets.push_back(t.name);
    }
  }
  return c;
}

bool tolerances_known(const FitProblem& p) {
  for (const Target& t : p.targets) {
    if (t.def.kind == FitTargetKind::EdrDv && !(t.edr_tolerance_B_mps.array() > 0.0).all()) return false;
  }
  return true;
}

std::vector<double> initial_values(const FitProblem& p) {
  std::vector<double> x;
  for (const auto& q : p.parameters) x.push_back(q.def.initial);
  return x;
}

}  // namespace crashfit::optimizer

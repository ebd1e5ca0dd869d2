// The impact: at_rest against the other sections, and the rests against the impact positions (the
// checks of vehicle/validation.h that read the impact section; validation.cpp runs them).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "geom/frames.h"
#include "validation_body.h"

namespace crashfit::vehicle::checks {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The fastest the file lets vehicle `k` (0 or 1) be before the impact at its contact point, m/s;
// nullopt when nothing bounds it.
std::optional<double> pre_speed_bound(const Scenario& s, int k) {
  const scenario::ImpactSpec& imp = *s.impact;
  const std::string& id = k == 0 ? imp.vehicle_1 : imp.vehicle_2;
  if (imp.at_rest && *imp.at_rest == id) return 0.0;
  std::optional<double> u;
  auto raise = [&](double x) { u = std::max(u.value_or(0.0), x); };
  if (const auto& mo = k == 0 ? imp.motion_1 : imp.motion_2) {
    raise(mo->v_W_mps.norm() + std::abs(mo->yaw_rate_radps) * (k == 0 ? imp.r_1P_m : imp.r_2P_m).norm());
  }
  if (s.fit) {
    for (const auto& p : s.fit->parameters) {
      if (p.kind == scenario::FitParameterKind::Speed && p.vehicle == id) raise(p.upper);
    }
  }
  for (const auto& e : s.evidence.impact_speeds) {
    if (e.vehicle == id) raise(e.speed_mps);
  }
  return u;
}

}  // namespace

void check_at_rest(const Messages& m, const Scenario& s, Scenario& out) {
  const scenario::ImpactSpec& imp = *s.impact;
  if (!imp.at_rest) return;
  // Appendix 1 is resolved once: a vehicle at rest decides, and a departure direction is not read.
  const std::pair<std::string, bool> departures[] = {{"impact.departure_1", imp.departure_1_rad.has_value()},
                                                      {"impact.departure_2", imp.departure_2_rad.has_value()}};
  for (const auto& [key, given] : departures) {
    if (!given) continue;
    out.warnings.push_back({m.at(key, imp.where.line), key + " " + m.written(key, "") + " is not used: impact.at_rest = " +
                                                           quoted(*imp.at_rest) +
                                                           " already resolves the closing velocity (the paper's Appendix 1)"});
  }
  const std::string& id = *imp.at_rest;
  const std::string claim = "impact.at_rest = " + quoted(id) + " says " + quoted(id) + " was stationary at impact, but ";
  const std::string fix = ": remove at_rest, or correct the speed";
  const bool first = id == imp.vehicle_1;
  const auto& motion = first ? imp.motion_1 : imp.motion_2;
  if (motion) {
    const std::string path = std::string("impact.motion_") + (first ? "1" : "2");
    const std::string V = std::string(units::display_unit(Dimension::Speed, s.display));
    if (motion->v_W_mps.norm() > 0) {
      const std::string key = path + (m.has(path + ".speed") ? ".speed" : ".velocity");
      m.fail(m.at(key, motion->where.line), claim + "[" + path + "] gives it " + key.substr(key.rfind('.') + 1) + " = " +
                                                m.written(key, q(motion->v_W_mps.norm(), V)) + fix + " (\"0 mph\")");
    }
    if (motion->yaw_rate_radps != 0) {
      m.fail(m.at(path + ".yaw_rate", motion->where.line),
             claim + "[" + path + "] gives it yaw_rate = " + m.written(path + ".yaw_rate", q(motion->yaw_rate_radps, "deg/s")) +
                 ": a stationary vehicle does not turn; remove at_rest, or set its yaw_rate to \"0 deg/s\"");
    }
  }
  for (std::size_t i = 0; i < s.evidence.impact_speeds.size(); ++i) {
    const auto& e = s.evidence.impact_speeds[i];
    if (e.vehicle != id || !(e.speed_mps > 0)) continue;
    const std::string key = e.where.key + ".speed";
    m.fail(m.at(key, e.where.line), claim + "[[evidence.impact_speed]] documents an impact speed of " +
                                        m.written(key, q(e.speed_mps, std::string(units::display_unit(Dimension::Speed, s.display)))) +
                                        " (" + e.source + ")" + fix);
  }
  if (s.fit) {
    for (const auto& p : s.fit->parameters) {
      if (p.kind != scenario::FitParameterKind::Speed || p.vehicle != id) continue;
      m.fail(m.at(p.where.key + ".vehicle", p.where.line),
             claim + "a [[fit.parameters]] entry fits its speed: remove at_rest, or the speed parameter");
    }
  }
}

void check_rests(const Messages& m, const Scenario& s, const ValidationDef& def, Scenario& out) {
  const scenario::ImpactSpec& imp = *s.impact;
  // The impact pose of each vehicle, as the impact stage places it (sim/impact_stage.h).
  std::array<std::optional<Vec2>, 2> r_W;
  std::array<std::optional<double>, 2> heading;
  if (imp.motion_1 && imp.motion_1->position_W_m) {
    r_W[0] = *imp.motion_1->position_W_m;
    heading[0] = imp.motion_1->heading_rad;
    if (imp.motion_2) {
      heading[1] = imp.motion_2->heading_rad;
      r_W[1] = imp.motion_2->position_W_m ? *imp.motion_2->position_W_m
                                          : Vec2(*r_W[0] + geom::to_W(*heading[0], imp.r_1P_m) - geom::to_W(*heading[1], imp.r_2P_m));
    }
  }
  const VehicleSpec* v1 = scenario::find_vehicle(s, imp.vehicle_1);
  const VehicleSpec* v2 = scenario::find_vehicle(s, imp.vehicle_2);
  const auto u1 = pre_speed_bound(s, 0), u2 = pre_speed_bound(s, 1);
  double e_max = imp.restitution;
  if (s.fit) {
    for (const auto& p : s.fit->parameters) {
      if (p.kind == scenario::FitParameterKind::Restitution) e_max = std::max(e_max, p.upper);
    }
  }
  for (const auto& e : s.evidence.rests) {
    const int k = e.vehicle == imp.vehicle_1 ? 0 : e.vehicle == imp.vehicle_2 ? 1 : -1;
    if (k < 0) continue;
    const std::string& path = e.where.key;
    // |Δv_k| <= (1 + e)·m_other/(m1 + m2)·|v_rel|: the impulse at the contact point is at most the
    // reduced mass times (1 + e) times the closing speed (an eccentric impact's effective mass is
    // smaller), with e the file's restitution or the largest a fit may give it.
    std::optional<double> v_post;
    if (imp.object && k == 0 && u1) {
      // A fixed object is the limit m_other → ∞: m_other/(m1 + m2) → 1, and the object is at rest.
      v_post = *u1 + (1.0 + e_max) * *u1;
    } else if (u1 && u2) {
      const double m_other = k == 0 ? v2->mass_kg : v1->mass_kg;
      v_post = (k == 0 ? *u1 : *u2) + (1.0 + e_max) * m_other / (v1->mass_kg + v2->mass_kg) * (*u1 + *u2);
    }
    auto distance = [&](double d, const std::string& key) {
      const std::string U = m.ground_unit(key);
      const bool position = key.ends_with(".position");
      const std::string shown = position ? "the rest position " + m.written(key, "") + " is " + q(d, U) + " from its impact position"
                                         : "cg_displacement " + m.written(key, q(d, U));
      if (d > def.max_rest_distance_m) {
        m.fail(m.at(key, e.where.line),
               "vehicle " + quoted(e.vehicle) + ": " + shown + ", farther than " + q(def.max_rest_distance_m, U) +
                   " (the input limit): no vehicle travels that far after a collision; " +
                   (position ? "the rest is given in another frame or unit than the impact (the earth frame's origin and axes "
                               "are the file's choice, and every earth-frame position uses the same ones)"
                             : "check the unit"));
      }
      if (v_post) {
        const double reach = *v_post * *v_post / (2.0 * def.rest_deceleration_warning_mps2);
        if (d > reach) {
          out.warnings.push_back(
              {m.at(key, e.where.line),
               "vehicle " + quoted(e.vehicle) + ": " + shown + ", farther than " + q(reach, U) +
                   ", the distance it would cover from the fastest post-impact speed the file allows (" +
                   units::format_quantity(*v_post, Dimension::Speed, s.display) + ") at " +
                   units::format_number(def.rest_deceleration_warning_mps2 / geom::kStandardGravity_mps2, 2) +
                   " g; check the rest and the impact positions"});
        }
      }
    };
    if (e.position_W_m && r_W[static_cast<std::size_t>(k)]) {
      const double d = (*e.position_W_m - *r_W[static_cast<std::size_t>(k)]).norm();
      distance(d, path + ".position");
      if (e.cg_displacement_m &&
          std::abs(d - *e.cg_displacement_m) > std::max(0.5, def.rest_displacement_mismatch * *e.cg_displacement_m)) {
        const std::string U = m.ground_unit(path + ".cg_displacement");
        out.warnings.push_back({m.at(path + ".cg_displacement", e.where.line),
                                "vehicle " + quoted(e.vehicle) + ": cg_displacement " +
                                    m.written(path + ".cg_displacement", q(*e.cg_displacement_m, U)) +
                                    " disagrees with the rest position, which is " + q(d, U) +
                                    " from the impact position; check both"});
      }
    }
    if (e.cg_displacement_m) distance(*e.cg_displacement_m, path + ".cg_displacement");
    if (e.heading_rad && e.rotation_rad && heading[static_cast<std::size_t>(k)]) {
      const double mismatch = std::remainder(*e.heading_rad - *heading[static_cast<std::size_t>(k)] - *e.rotation_rad, 2 * std::numbers::pi);
      if (std::abs(mismatch) > def.rest_rotation_mismatch_rad) {
        out.warnings.push_back({m.at(path + ".rotation", e.where.line),
                                "vehicle " + quoted(e.vehicle) + ": rotation " + m.written(path + ".rotation", "") +
                                    " from the impact heading " + q(*heading[static_cast<std::size_t>(k)], "deg") +
                                    " gives a rest heading " + units::format_number(mismatch / kDeg, 3) +
                                    " deg away from the documented heading " + m.written(path + ".heading", "") +
                                    "; a rotation is positive clockwise seen from above"});
      }
    }
    if (e.rotation_rad) {
      for (const auto& y : s.evidence.yaw_rates) {
        if (y.vehicle != e.vehicle || !y.total_rotation_rad) continue;
        if (std::abs(*y.total_rotation_rad - *e.rotation_rad) > def.rest_rotation_mismatch_rad) {
          out.warnings.push_back({m.at(y.where.key + ".total_rotation", y.where.line),
                                  "vehicle " + quoted(e.vehicle) + ": total_rotation " +
                                      m.written(y.where.key + ".total_rotation", "") + " (" + y.source +
                                      ") disagrees with the rest's rotation " + m.written(path + ".rotation", "") +
                                      " by more than " + q(def.rest_rotation_mismatch_rad, "deg") + "; check their signs"});
        }
      }
    }
  }
}

// A Monte Carlo offset box of an EDR position or an impulse centroid that reaches off the body: the
// trials there correct a point the vehicle does not have. Checked at the box's corners (the body
// is convex), rotated into vehicle axes for offsets along the module's axes.
void check_uncertain_positions(const Messages& m, const Scenario& s, const ValidationDef& def, Scenario& out) {
  if (!s.uncertainty) return;
  const scenario::ImpactSpec& imp = *s.impact;
  for (const auto& u : s.uncertainty->inputs) {
    const VehicleSpec* v = nullptr;
    Vec2 r = Vec2::Zero();
    double yaw = 0;
    std::string what;
    double allowed = def.on_body_tolerance_m;
    switch (u.kind) {
      case scenario::UncertainTarget::Centroid1:
      case scenario::UncertainTarget::Centroid2: {
        const bool first = u.kind == scenario::UncertainTarget::Centroid1;
        v = scenario::find_vehicle(s, first ? imp.vehicle_1 : imp.vehicle_2);
        r = first ? imp.r_1P_m : imp.r_2P_m;
        what = first ? "centroid_1" : "centroid_2";
        allowed = def.centroid_outside_m;
        break;
      }
      case scenario::UncertainTarget::EdrPosition: {
        v = scenario::find_vehicle(s, u.vehicle);
        for (const auto& e : v->edrs) {
          if (e.id != u.edr) continue;
          r = e.r_BA_m;
          if (u.axes == scenario::EdrAxes::Module) yaw = e.mounting_yaw_rad;
        }
        what = "EDR " + quoted(u.edr);
        break;
      }
      case scenario::UncertainTarget::Heading2In1:
      case scenario::UncertainTarget::Restitution:
      case scenario::UncertainTarget::YawInertia:
      case scenario::UncertainTarget::Mass:
        continue;  // not a position on a body
    }
    const Body b = body_of(*v);
    double worst = 0;
    for (const double dx : {u.lo[0], u.hi[0]}) {
      for (const double dy : {u.lo[1], u.hi[1]}) worst = std::max(worst, outside_body(b, r + geom::to_W(yaw, Vec2(dx, dy))));
    }
    if (worst > allowed) {
      const std::string U = std::string(units::body_length_unit(s.display));
      out.warnings.push_back({m.at(u.where.key + ".target", u.where.line),
                              "the offsets of " + quoted(u.target) + " take " + what + " up to " + q(worst, U) +
                                  " outside vehicle " + quoted(v->id) +
                                  ": those trials correct a point the vehicle does not have; narrow the distribution"});
    }
  }
}

}  // namespace crashfit::vehicle::checks

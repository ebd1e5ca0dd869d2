#include "report/simulate_report.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "provenance.h"
#include "report/table.h"
#include "sim/rest_difference.h"

namespace crashfit::report {

namespace {

using units::Dimension;

using units::kRadToDeg;
using units::wrap_deg;

std::string wheel_summary(const sim::TrajectoryModel& m) {
  std::string out;
  for (int i = 0; i < vehicle::kWheelCount; ++i) {
    const tire::WheelParams& w = m.wheel_params[static_cast<std::size_t>(i)];
    std::string mode;
    switch (w.mode) {
      case tire::WheelMode::FreeRolling: mode = "free"; break;
      case tire::WheelMode::Braked: mode = "braked " + fixed(w.brake_fraction, 2); break;
      case tire::WheelMode::Locked: mode = "locked"; break;
      case tire::WheelMode::Gone: mode = "gone"; break;
    }
    out += std::string(i ? ", " : "") + vehicle::wheel_name(i) + " " + mode;
  }
  return out;
}

}  // namespace

std::string simulate_table(const scenario::Scenario& s, const sim::EventResult& e, units::DisplaySystem sys) {
  auto conv = [&](double si, Dimension d, int decimals) {
    return fixed(units::from_si(si, units::display_unit(d, sys)), decimals);
  };
  const std::string L(units::display_unit(Dimension::Length, sys)), V(units::display_unit(Dimension::Speed, sys));
  std::string out = "crashfit simulate: " + s.name + " (" + s.file + ")\n";
  out += "Impact: " + std::string(sim::status_name(e.impact.result.status));
  if (e.impact.result.status != sim::ImpactStatus::Ok) return out + "; no trajectories\n";
  out += "; then each vehicle's trajectory to rest (CVODE; tire model " +
         std::string(tire::model_name(e.vehicles[0].model.tire.model)) +
         ", road friction " + fixed(e.vehicles[0].model.road.mu, 2) + ")\n\n";
  for (const auto& run : e.vehicles) out += "  " + run.vehicle->id + " wheels: " + wheel_summary(run.model) + "\n";
  out += "\n";

  Table t{{"vehicle", "status", "time to rest (s)", "rest CG (" + L + ")", "rest heading (deg)", "CG displacement (" + L + ")",
           "total rotation (deg)", "path length (" + L + ")", "RHS evals", "steps"},
          {},
          {false, false, true, false, true, true, true, true, true, true}};
  for (const auto& run : e.vehicles) {
    const auto& r = run.trajectory;
    t.rows.push_back({run.vehicle->id, sim::status_name(r.status), fixed(r.time_to_rest_s, 2),
                      "(" + conv(r.rest_position_W_m.x(), Dimension::Length, 2) + ", " + conv(r.rest_position_W_m.y(), Dimension::Length, 2) + ")",
                      fixed(wrap_deg(r.rest_heading_rad), 1), conv(r.cg_displacement_m, Dimension::Length, 2),
                      fixed(r.total_rotation_rad * kRadToDeg, 1), conv(r.path_length_m, Dimension::Length, 2),
                      std::to_string(r.rhs_evaluations), std::to_string(r.steps)});
  }
  out += render(t);

  Table x{{"vehicle", "quantity", "simulated", "documented", "simulated − documented", "source"}, {},
          {false, false, true, true, true, false}};
  for (const auto& run : e.vehicles) {
    const auto* ev = run.rest_evidence;
    if (!ev) {
      x.rows.push_back({run.vehicle->id, "rest", "", "not documented", "", ""});
      continue;
    }
    const auto& r = run.trajectory;
    const sim::RestDifference diff = sim::rest_difference(r, *ev);
    if (diff.displacement_m) {
      x.rows.push_back({run.vehicle->id, "CG displacement (" + L + ")", conv(r.cg_displacement_m, Dimension::Length, 2),
                        conv(*ev->cg_displacement_m, Dimension::Length, 2),
                        conv(*diff.displacement_m, Dimension::Length, 2), ev->source});
    }
    if (diff.rotation_rad) {
      x.rows.push_back({run.vehicle->id, "total rotation (deg)", fixed(r.total_rotation_rad * kRadToDeg, 1),
                        fixed(*ev->rotation_rad * kRadToDeg, 1), fixed(*diff.rotation_rad * kRadToDeg, 1),
                        ev->source});
    }
    if (diff.offset_W_m) {
      // The position earth-frame (X, Y), and how far apart the two are.
      auto xy = [&](const sim::Vec2& p) {
        return pair_text('(', conv(p.x(), Dimension::Length, 2), conv(p.y(), Dimension::Length, 2), ')');
      };
      const sim::Vec2 off = *diff.offset_W_m;
      x.rows.push_back({run.vehicle->id, "rest CG (" + L + ")", xy(r.rest_position_W_m), xy(*ev->position_W_m),
                        xy(off) + ", " + conv(off.norm(), Dimension::Length, 2) + " apart", ev->source});
    }
    if (diff.heading_rad) {
      x.rows.push_back({run.vehicle->id, "rest heading (deg)", fixed(wrap_deg(r.rest_heading_rad), 1), fixed(wrap_deg(*ev->heading_rad), 1),
                        fixed(*diff.heading_rad * kRadToDeg, 1), ev->source});
    }
  }
  out += "\nRest against the evidence\n" + render(x);
  for (const auto& rc : e.resolved_contacts) {
    out += "\nSecondary contact at t = " + fixed(rc.contact.t_s, 2) + " s between " + rc.contact.body_a + " and " +
           rc.contact.body_b + ": resolved with a second impulse (" + sim::status_name(rc.impulse.status) + ", " +
           conv(rc.impulse.impulse_W_ns.norm(), Dimension::Impulse, 1) + " " + std::string(units::display_unit(Dimension::Impulse, sys)) +
           ")\n";
  }
  if (e.secondary_contact) {
    out += "\nSecondary contact at t = " + fixed(e.secondary_contact->t_s, 2) + " s between " + e.secondary_contact->body_a +
           " and " + e.secondary_contact->body_b + " at (" + conv(e.secondary_contact->point_W_m.x(), Dimension::Length, 2) + ", " +
           conv(e.secondary_contact->point_W_m.y(), Dimension::Length, 2) + ") " + L + " (reported, not resolved)\n";
  }
  for (const auto& run : e.vehicles) {
    if (run.trajectory.status == sim::TrajectoryStatus::SolverFailure) {
      out += "\n" + run.vehicle->id + ": CVODE failed (" + run.trajectory.cvode_flag_name + "): " + run.trajectory.message + "\n";
    }
  }
  if (!e.warnings.empty()) {
    out += "\nWarnings\n";
    for (const auto& w : e.warnings) out += "  " + w + "\n";
  }
  return out;
}

nlohmann::json simulate_json(const scenario::Scenario& s, const sim::EventResult& e, const std::string& version) {
  using nlohmann::json;
  json j = provenance_json(version, s.name, s.file);
  j["impact_status"] = sim::status_name(e.impact.result.status);
  json vehicles = json::array();
  for (const auto& run : e.vehicles) {
    const auto& r = run.trajectory;
    const auto& d = run.model.def;
    json v{{"id", run.vehicle->id},
           {"status", sim::status_name(r.status)},
           {"rest_W_m", json_vec(r.rest_position_W_m)},
           {"rest_heading_deg", wrap_deg(r.rest_heading_rad)},
           {"displacement_m", r.cg_displacement_m},
           {"total_rotation_deg", r.total_rotation_rad * kRadToDeg},
           {"time_to_rest_s", r.time_to_rest_s},
           {"path_length_m", r.path_length_m},
           {"rhs_evaluations", r.rhs_evaluations},
           {"steps", r.steps},
           {"cvode_flag", r.cvode_flag},
           {"cvode_flag_name", r.cvode_flag_name},
           {"solver", {{"rtol", d.rtol}, {"atol", d.atol}, {"t_max_s", d.t_max_s}, {"output_interval_s", d.output_interval_s},
                       {"rest_speed_mps", d.rest_speed_mps}, {"rest_yaw_rate_radps", d.rest_yaw_rate_radps}}}};
    if (const auto* ev = run.rest_evidence) {
      json evj{{"source", ev->source}};
      if (ev->cg_displacement_m) evj["displacement_m"] = *ev->cg_displacement_m;
      if (ev->rotation_rad) evj["rotation_deg"] = *ev->rotation_rad * kRadToDeg;
      if (ev->position_W_m) evj["rest_W_m"] = json_vec(*ev->position_W_m);
      if (ev->heading_rad) evj["rest_heading_deg"] = wrap_deg(*ev->heading_rad);
      v["evidence"] = evj;
    }
    vehicles.push_back(v);
  }
  j["vehicles"] = vehicles;
  j["secondary_contact"] = nullptr;
  if (e.secondary_contact) {
    j["secondary_contact"] = {{"t_s", e.secondary_contact->t_s},
                              {"point_W_m", json_vec(e.secondary_contact->point_W_m)},
                              {"bodies", {e.secondary_contact->body_a, e.secondary_contact->body_b}}};
  }
  json resolved = json::array();
  for (const auto& rc : e.resolved_contacts) {
    resolved.push_back({{"t_s", rc.contact.t_s},
                        {"point_W_m", json_vec(rc.contact.point_W_m)},
                        {"bodies", {rc.contact.body_a, rc.contact.body_b}},
                        {"status", sim::status_name(rc.impulse.status)},
                        {"impulse_W_ns", json_vec(rc.impulse.impulse_W_ns)},
                        {"energy_loss_j", rc.impulse.energy_lost_J}});
  }
  j["resolved_contacts"] = resolved;
  j["warnings"] = e.warnings;
  return j;
}

std::string path_csv(const sim::TrajectoryResult& t) {
  std::string out = "t_s,x_m,y_m,heading_rad,vx_mps,vy_mps,yaw_rate_radps,path_length_m\n";
  char buf[256];
  auto row = [&](const sim::PathSample& p) {
    std::snprintf(buf, sizeof buf, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", p.t_s, p.r_W_m.x(), p.r_W_m.y(), p.heading_rad,
                  p.v_W_mps.x(), p.v_W_mps.y(), p.yaw_rate_radps, p.path_length_m);
    out += buf;
  };
  for (const auto& p : t.path) row(p);
  if (t.path.empty() || t.path.back().t_s < t.end.t_s) row(t.end);
  return out;
}

}  // namespace crashfit::report

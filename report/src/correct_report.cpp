#include "report/correct_report.h"

#include <cmath>
#include <numbers>

#include "geom/angle.h"
#include "provenance.h"
#include "report/table.h"
#include "report/vehicles_report.h"
#include "scenario/names.h"

namespace crashfit::report {

namespace {

using edr::CorrectionStatus;
using edr::Vec2;
using units::Dimension;
using units::DisplaySystem;

using units::kRadToDeg;
using units::wrap_deg;


// Short, fine lengths: inches in US units, centimetres in SI.
std::string short_length(const Display& d, double m) {
  return d.sys == DisplaySystem::US ? fixed(units::from_si(m, "in"), 1) + " in" : fixed(m * 100.0, 1) + " cm";
}

std::string status_name(CorrectionStatus s) {
  switch (s) {
    case CorrectionStatus::Ok: return "ok";
    case CorrectionStatus::NearSingular: return "near-singular";
    case CorrectionStatus::Singular: return "singular";
    case CorrectionStatus::NoImpulse: return "no-impulse";
    case CorrectionStatus::InvalidInput: return "invalid-input";
  }
  return "?";
}

// Where the R0 line crosses the vehicle's centre line (y = 0): r_P·r_A = −k² with r_Ay = 0.
std::optional<double> centreline_crossing_x(const edr::R0Line& l) {
  if (std::abs(l.direction.y()) < 1e-12) return std::nullopt;
  const double t = -l.point_m.y() / l.direction.y();
  return l.point_m.x() + t * l.direction.x();
}

}  // namespace

std::vector<std::string> correction_warnings(const edr::ScenarioCorrection& c, const edr::CorrectionDef& def) {
  std::vector<std::string> w;
  for (const auto& e : c.edrs) {
    const std::string where = "EDR \"" + e.edr->id + "\" on \"" + e.vehicle->id + "\"";
    const std::string geom = "|R| = " + fixed(e.result.det_R, 4) + ", " + fixed(e.result.distance_to_r0_line_m, 3) +
                             " m from the R0 line";
    switch (e.result.status) {
      case CorrectionStatus::Singular:
        w.push_back(where + ": R is singular (" + geom + ", refused at |R| <= " + fixed(def.singular_det_R, 3) +
                    "); the reading cannot be corrected to the CG (eqs. 79, 106)");
        break;
      case CorrectionStatus::NearSingular:
        w.push_back(where + ": R is nearly singular (" + geom + ", below " + fixed(def.warn_det_R, 2) +
                    "); EDR errors are amplified by (d-b)/|R| and (a-c)/|R| (eqs. 124-125)");
        break;
      case CorrectionStatus::NoImpulse:
        w.push_back(where + ": the corrected Δv at the CG is zero, so there is no impulse direction");
        break;
      case CorrectionStatus::InvalidInput:
        w.push_back(where + ": the inputs to the correction are not physical (non-finite, or a non-positive mass "
                    "or inertia)");
        break;
      case CorrectionStatus::Ok:
        break;
    }
  }
  return w;
}

std::string correct_table(const scenario::Scenario& s, const edr::ScenarioCorrection& c,
                          const edr::CorrectionDef& def, DisplaySystem sys) {
  const Display d{sys};
  const std::string L = d.unit(Dimension::Length), V = d.unit(Dimension::Speed),
                    W = d.unit(Dimension::AngularRate), A = d.unit(Dimension::Angle);
  std::string out;
  out += "crashfit correct: " + s.name + " (" + s.file + ")\n";
  out += "Paper's closed-form correction of off-axis EDR Δv to the CG (Scurlock, Rich & Poe, eqs. 61-105).\n\n";

  const scenario::ImpactSpec& imp = *s.impact;
  {
    Table t{{"vehicle", "role", "weight (" + d.unit(Dimension::Force) + ")", "yaw inertia (" + d.unit(Dimension::YawInertia) + ")",
             "k (" + L + ")", "impulse centroid (" + L + ")", "inertia source"},
            {},
            {false, false, true, true, true, false, false}};
    for (int i = 0; i < 2; ++i) {
      const auto* v = scenario::find_vehicle(s, i == 0 ? imp.vehicle_1 : imp.vehicle_2);
      const auto& in = i == 0 ? c.inertia_1 : c.inertia_2;
      t.rows.push_back({v->id + " (" + v->name + ")", i == 0 ? "vehicle 1" : "vehicle 2",
                        d.num(v->mass_kg * geom::kStandardGravity_mps2, Dimension::Force, 0),
                        d.num(in.value_kgm2, Dimension::YawInertia, 1),
                        d.num(std::sqrt(in.value_kgm2 / v->mass_kg), Dimension::Length, 3),
                        d.vec(i == 0 ? imp.r_1P_m : imp.r_2P_m, Dimension::Length, 3),
                        std::string(vehicle::describe(in.source))});
    }
    out += render(t);
    for (int i = 0; i < 2; ++i) {
      const auto* v = scenario::find_vehicle(s, i == 0 ? imp.vehicle_1 : imp.vehicle_2);
      if (v->spec) out += v->id + ": " + spec_provenance_text(*v) + "\n";
    }
  }
  out += "Vehicle 2 heading in vehicle 1's frame: " + d.num(imp.heading_2_in_1_rad, Dimension::Angle, 1) + " " + A +
         "; restitution ε = " + fixed(imp.restitution, 3) + " (eq. 98)\n";
  out += "Closing direction: " + c.closing_direction_basis + "\n";
  out += "Pre-impact speeds: " + c.pre_impact_basis + "\n\n";

  out += "EDR readings and Δv at the CG, vehicle frame (eqs. 71-84)\n";
  {
    Table t{{"EDR", "vehicle", "position (" + L + ")", "reading Δv_A (" + V + ")", "a", "b", "c", "d", "|R|",
             "Δv_CG x (" + V + ")", "Δv_CG y (" + V + ")", "|Δv| (" + V + ")", "Δω (" + W + ")", "PDOF (" + A + ")",
             "clock"},
            {},
            {false, false, false, false, true, true, true, true, true, true, true, true, true, true, true}};
    for (const auto& e : c.edrs) {
      const auto& R = e.result.R;
      std::vector<std::string> row{e.edr->id, e.vehicle->id, d.vec(e.edr->r_BA_m, Dimension::Length, 2),
                                   d.vec(e.edr->dv_A_B_mps, Dimension::Speed, 2), fixed(R(0, 0), 3), fixed(R(0, 1), 3),
                                   fixed(R(1, 0), 3), fixed(R(1, 1), 3), fixed(e.result.det_R, 3)};
      if (const auto& k = e.result.corrected) {
        row.insert(row.end(), {d.num(k->dv_1_mps.x(), Dimension::Speed, 3), d.num(k->dv_1_mps.y(), Dimension::Speed, 3),
                               d.num(k->dv_1_mag_mps, Dimension::Speed, 3), d.num(k->domega_1_radps, Dimension::AngularRate, 1),
                               d.num(k->pdof_1_rad, Dimension::Angle, 1), std::to_string(geom::pdof_clock(k->pdof_1_rad))});
      } else {
        row.insert(row.end(), {status_name(e.result.status), "", "", "", "", ""});
      }
      t.rows.push_back(row);
    }
    out += render(t);
  }

  out += "\nLever arms, the other vehicle, and closing speed (eqs. 86, 92, 101-105, Appendix 2)\n";
  {
    Table t{{"EDR", "h1 (" + L + ")", "γ1", "other Δv, own frame (" + V + ")", "other Δω (" + W + ")", "h2 (" + L + ")",
             "γ2", "v_c along PDOF (" + V + ")", "closing speed (" + V + ")",
             "pre-impact " + imp.vehicle_1 + ", " + imp.vehicle_2 + " (" + V + ")"},
            {},
            {false, true, true, false, true, true, true, true, true, false}};
    for (const auto& e : c.edrs) {
      if (const auto& k = e.result.corrected) {
        t.rows.push_back({e.edr->id, d.num(k->lever_arm_1_m, Dimension::Length, 3), fixed(k->gamma_1, 3),
                          d.vec(k->dv_2_mps, Dimension::Speed, 3), d.num(k->domega_2_radps, Dimension::AngularRate, 1),
                          d.num(k->lever_arm_2_m, Dimension::Length, 3), fixed(k->gamma_2, 3),
                          d.num(k->closing_speed_pdof_mps, Dimension::Speed, 3),
                          e.closing_speed_mps ? d.num(*e.closing_speed_mps, Dimension::Speed, 3) : "n/a",
                          e.pre_impact_speeds ? d.num(e.pre_impact_speeds->speed_1_mps, Dimension::Speed, 2) + ", " +
                                                    d.num(e.pre_impact_speeds->speed_2_mps, Dimension::Speed, 2)
                                              : "n/a"});
      } else {
        t.rows.push_back({e.edr->id, status_name(e.result.status)});
      }
    }
    out += render(t);
  }

  // The paper's Table 6: corrected EDR minus the laboratory accelerometer at the CG.
  bool any_accel = false;
  Table acc{{"EDR", "accelerometer", "frame", "accel Δv (" + V + ")", "EDR − accel x (" + V + ")",
             "EDR − accel y (" + V + ")"},
            {},
            {false, false, false, false, true, true}};
  for (const auto& e : c.edrs) {
    if (!e.result.corrected) continue;
    for (const auto& a : s.evidence.accelerometers) {
      if (a.vehicle != e.vehicle->id || a.r_BA_m.norm() > 0.01) continue;
      any_accel = true;
      const Vec2 diff = e.result.corrected->dv_1_mps - a.dv_mps;
      std::string acc_dv = d.vec(a.dv_mps, Dimension::Speed, 2);
      if (a.dv_uncertainty_mps) acc_dv += " ± " + d.vec(*a.dv_uncertainty_mps, Dimension::Speed, 2);
      acc.rows.push_back({e.edr->id, a.id, std::string(scenario::name(a.frame)), acc_dv,
                          d.num(diff.x(), Dimension::Speed, 2), d.num(diff.y(), Dimension::Speed, 2)});
    }
  }
  if (any_accel) out += "\nAgainst the laboratory accelerometer at the CG (the paper's Table 6)\n" + render(acc);

  // The paper's Table 8: closing speed minus the documented impact speed of the moving vehicle.
  if (imp.at_rest) {
    const std::string mover = *imp.at_rest == imp.vehicle_1 ? imp.vehicle_2 : imp.vehicle_1;
    for (const auto& ev : s.evidence.impact_speeds) {
      if (ev.vehicle != mover) continue;
      Table t{{"EDR", "closing speed (" + V + ")", "documented (" + V + ")", "difference (" + V + ")"},
              {},
              {false, true, true, true}};
      for (const auto& e : c.edrs) {
        if (!e.closing_speed_mps) continue;
        t.rows.push_back({e.edr->id, d.num(*e.closing_speed_mps, Dimension::Speed, 2), d.num(ev.speed_mps, Dimension::Speed, 2),
                          d.num(*e.closing_speed_mps - ev.speed_mps, Dimension::Speed, 2)});
      }
      out += "\nClosing speed against the documented impact speed of " + mover + " (" + ev.source + "; the paper's Table 8)\n" +
             render(t);
    }
  }

  out += "\nR0 geometry (eqs. 106-117)\n";
  for (const auto& r : c.r0) {
    out += "  " + r.vehicle->id + ": R0 line through " + d.vec(r.line.point_m, Dimension::Length, 3) + " " + L +
           ", direction " + "(" + fixed(r.line.direction.x(), 3) + ", " + fixed(r.line.direction.y(), 3) + ")";
    if (const auto x = centreline_crossing_x(r.line)) {
      out += "; crosses the centre line at x = " + d.num(*x, Dimension::Length, 3) + " " + L;
      const double front_axle = r.vehicle->cg_to_front_axle_m;
      out += " (" + short_length(d, std::abs(front_axle - *x)) + (*x < front_axle ? " behind" : " ahead of") + " the front axle)";
    }
    out += "\n";
    if (r.point_m) {
      out += "  " + r.vehicle->id + ": R0 point " + d.vec(*r.point_m, Dimension::Length, 3) + " " + L + " (from " +
             r.point_basis + ")\n";
    }
  }
  const auto warnings = correction_warnings(c, def);
  if (!warnings.empty()) {
    out += "\nWarnings\n";
    for (const auto& w : warnings) out += "  " + w + "\n";
  }
  return out;
}

nlohmann::json correct_json(const scenario::Scenario& s, const edr::ScenarioCorrection& c,
                            const edr::CorrectionDef& def, const std::string& version) {
  using nlohmann::json;
  const scenario::ImpactSpec& imp = *s.impact;
  json j = provenance_json(version, s.name, s.file);
  j["correction_thresholds"] = {{"singular_det_R", def.singular_det_R}, {"warn_det_R", def.warn_det_R}};
  json vehicles = json::array();
  for (int i = 0; i < 2; ++i) {
    const auto* v = scenario::find_vehicle(s, i == 0 ? imp.vehicle_1 : imp.vehicle_2);
    const auto& in = i == 0 ? c.inertia_1 : c.inertia_2;
    vehicles.push_back({{"id", v->id},
                        {"name", v->name},
                        {"role", i == 0 ? "vehicle_1" : "vehicle_2"},
                        {"mass_kg", v->mass_kg},
                        {"yaw_inertia_kgm2", in.value_kgm2},
                        {"yaw_inertia_source", in.source == vehicle::InertiaSource::Given ? "given" : "macinnis_estimate"},
                        {"spec", spec_provenance_json(*v)},
                        {"impulse_centroid_m", json_vec(i == 0 ? imp.r_1P_m : imp.r_2P_m)}});
  }
  j["vehicles"] = vehicles;
  j["heading_2_in_1_rad"] = imp.heading_2_in_1_rad;
  j["restitution"] = imp.restitution;
  j["closing_direction_basis"] = c.closing_direction_basis;
  j["pre_impact_basis"] = c.pre_impact_basis;

  json edrs = json::array();
  for (const auto& e : c.edrs) {
    const auto& R = e.result.R;
    json x{{"id", e.edr->id},
           {"vehicle", e.vehicle->id},
           {"other_vehicle", e.other->id},
           {"remark", e.edr->remark},
           {"status", status_name(e.result.status)},
           {"position_m", json_vec(e.edr->r_BA_m)},
           {"dv_reading_mps", json_vec(e.edr->dv_A_B_mps)},
           {"R", json::array({R(0, 0), R(0, 1), R(1, 0), R(1, 1)})},
           {"det_R", e.result.det_R},
           {"distance_to_r0_line_m", e.result.distance_to_r0_line_m}};
    const char* computed[] = {"dv_cg_mps", "dv_cg_magnitude_mps", "domega_radps", "pdof_deg", "pdof_clock",
                              "lever_arm_m", "gamma", "other_dv_mps", "other_domega_radps", "other_pdof_deg",
                              "other_lever_arm_m", "closing_speed_pdof_mps", "closing_speed_pdof_one_dv_mps",
                              "closing_speed_mps", "sensitivity", "r0_point_m", "pre_impact_speeds_mps"};
    for (const char* key : computed) x[key] = nullptr;
    if (const auto& k = e.result.corrected) {
      x["dv_cg_mps"] = json_vec(k->dv_1_mps);
      x["dv_cg_magnitude_mps"] = k->dv_1_mag_mps;
      x["domega_radps"] = k->domega_1_radps;
      x["pdof_deg"] = wrap_deg(k->pdof_1_rad);
      x["pdof_clock"] = geom::pdof_clock(k->pdof_1_rad);
      x["lever_arm_m"] = k->lever_arm_1_m;
      x["gamma"] = json::array({k->gamma_1, k->gamma_2});
      x["other_dv_mps"] = json_vec(k->dv_2_mps);
      x["other_domega_radps"] = k->domega_2_radps;
      x["other_pdof_deg"] = wrap_deg(k->pdof_2_rad);
      x["other_lever_arm_m"] = k->lever_arm_2_m;
      x["closing_speed_pdof_mps"] = k->closing_speed_pdof_mps;
      x["closing_speed_pdof_one_dv_mps"] = k->closing_speed_pdof_one_dv_mps;
      if (e.closing_speed_mps) x["closing_speed_mps"] = *e.closing_speed_mps;
      x["sensitivity"] = json_vec(k->sensitivity);
      if (e.r0_point_m) x["r0_point_m"] = json_vec(*e.r0_point_m);
      if (e.pre_impact_speeds) {
        x["pre_impact_speeds_mps"] = {{imp.vehicle_1, e.pre_impact_speeds->speed_1_mps},
                                      {imp.vehicle_2, e.pre_impact_speeds->speed_2_mps}};
      }
    }
    edrs.push_back(x);
  }
  j["edrs"] = edrs;

  json r0 = json::array();
  for (const auto& r : c.r0) {
    json x{{"vehicle", r.vehicle->id},
           {"point_m", json_vec(r.line.point_m)},
           {"direction", json_vec(r.line.direction)},
           {"centreline_crossing_x_m", nullptr},
           {"r0_point_m", nullptr},
           {"r0_point_basis", r.point_basis}};
    if (const auto xc = centreline_crossing_x(r.line)) x["centreline_crossing_x_m"] = *xc;
    if (r.point_m) x["r0_point_m"] = json_vec(*r.point_m);
    r0.push_back(x);
  }
  j["r0"] = r0;
  // The first EDR-carrying vehicle's R0 geometry, at the top level as the issue's schema asks.
  j["r0_line"] = nullptr;
  j["r0_point_m"] = nullptr;
  if (!r0.empty()) {
    j["r0_line"] = {{"vehicle", r0[0]["vehicle"]}, {"point_m", r0[0]["point_m"]}, {"direction", r0[0]["direction"]}};
    j["r0_point_m"] = r0[0]["r0_point_m"];
    j["r0_point_basis"] = r0[0]["r0_point_basis"];
  }
  j["warnings"] = correction_warnings(c, def);
  return j;
}

}  // namespace crashfit::report

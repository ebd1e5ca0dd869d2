#include "html_parts.h"

#include "report/fit_report.h"
#include "markup.h"
#include "report/vehicles_report.h"
#include "scenario/names.h"

namespace crashfit::report::html {

namespace {

std::string wheel_modes(const scenario::VehicleSpec& v) {
  if (!v.wheels) return "not documented";
  std::string out;
  for (std::size_t i = 0; i < v.wheels->size(); ++i) {
    const auto& w = (*v.wheels)[i];
    std::string mode(scenario::name(w.mode));
    if (w.mode == scenario::WheelMode::Braked) {
      mode += ' ';
      mode += fixed(w.brake_fraction, 2);
    }
    out += std::string(i ? ", " : "") + std::string(scenario::kWheelNames[i]) + " " + mode;
  }
  return out;
}

// The summary's opening: what the fit found, interval first.
std::string reconstruction_block(const CaseResults& c, const Display& d) {
  if (!c.fit) {
    return "<p>The scenario has no [fit]: the event shown is the file's own motion ([impact.motion_k]), not a "
           "reconstruction.</p>\n";
  }
  const FitCase& f = *c.fit;
  const optimizer::FitResult& r = f.result;
  const optimizer::FitProblem& p = f.problem;
  std::string out = "<div id=\"reconstruction\"><h3>The reconstruction (crashfit fit)</h3>\n";
  out += "<p>Configuration " +
         xml_escape(p.variant.empty() ? std::string("[fit]") : "[fit.variants." + p.variant + "]") +
         (p.description.empty() ? "" : ": " + xml_escape(p.description)) + ". Targets:</p><ul>";
  for (const auto& line : target_lines(p)) out += "<li>" + xml_escape(line) + "</li>";
  out += "</ul>\n";
  if (!r.best.ok) return out + "<p class=\"failed\">No evaluation of the fit succeeded: " + xml_escape(r.best.failure) + "</p></div>\n";
  if (!r.solver_failure.empty()) out += "<p class=\"failed\">Solver failure: " + xml_escape(r.solver_failure) + "</p>\n";
  if (!r.quality.consistent) {
    out += "<p class=\"failed\" id=\"fit-inconsistent\">The fit does not reproduce the evidence: " + xml_escape(r.quality.reason) +
           ". The intervals and values below answer a question the evidence contradicts.</p>\n";
  }
  Table t{{"parameter", "interval (objective within " + fixed(r.options.profile_threshold, 0) + " of the best)",
           "determined by the evidence", "best point"},
          {},
          {false, true, false, true}};
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.parameters.size(); ++i)
    if (p.parameters[i].def.kind == scenario::FitParameterKind::Speed) order.push_back(i);
  for (std::size_t i = 0; i < p.parameters.size(); ++i)
    if (p.parameters[i].def.kind != scenario::FitParameterKind::Speed) order.push_back(i);
  for (std::size_t i : order) {
    const auto& q = p.parameters[i];
    const int dec = q.dimension == Dimension::Dimensionless ? 3 : 2;
    const std::string u = parameter_unit(q, d.sys);
    auto v = [&](double si) { return parameter_value(q, d.sys, si, dec) + (u.empty() ? "" : " " + u); };
    std::string interval = "no profile";
    if (i < r.profiles.size()) {
      const auto& pr = r.profiles[i];
      interval = v(pr.lower) + (pr.lower_at_bound ? " (bound)" : "") + " to " + v(pr.upper) + (pr.upper_at_bound ? " (bound)" : "");
    }
    t.rows.push_back({q.name, interval, determination_text(r, i), v(r.x_best[i])});
  }
  out += html_table(t, "Each parameter: the interval the evidence allows, then the best point");
  if (!f.event) return out + "</div>\n";
  const sim::ImpactStage& st = f.event->impact;
  if (st.result.status == sim::ImpactStatus::Ok) {
    const std::string V = d.unit(Dimension::Speed);
    std::string dv;
    const sim::BodyImpact* b[] = {&st.result.body_1, &st.result.body_2};
    const scenario::VehicleSpec* veh[] = {st.vehicle_1, st.vehicle_2};
    for (int k = 0; k < sim::vehicle_count(st); ++k) {
      dv += std::string(k ? "; " : "") + xml_escape(veh[k]->id) + " " + d.vec(b[k]->dv_B_mps, Dimension::Speed, 2) + " " + V +
            " (|Δv| " + d.num(b[k]->dv_B_mps.norm(), Dimension::Speed, 2) + " " + V + ")";
    }
    const double closing = (st.input.state_2.v_W_mps - st.input.state_1.v_W_mps).norm();
    out += "<p>At the best point: Δv at the CG, own frame: " + dv + ". Closing speed (|v2 − v1| before the impact) " +
           d.num(closing, Dimension::Speed, 2) + " " + V;
    // The closing speed's interval follows from a speed's profile when it is the only free motion
    // and the other vehicle was at rest.
    int speeds = 0, headings = 0;
    std::size_t si = 0;
    for (std::size_t i = 0; i < p.parameters.size(); ++i) {
      if (p.parameters[i].def.kind == scenario::FitParameterKind::Speed) ++speeds, si = i;
      if (p.parameters[i].def.kind == scenario::FitParameterKind::Heading) ++headings;
    }
    if (speeds == 1 && headings == 0 && si < r.profiles.size()) {
      const sim::BodyState& other = p.parameters[si].motion == 1 ? st.input.state_2 : st.input.state_1;
      if (other.v_W_mps.norm() == 0.0) {
        out += ", within the interval " + d.num(r.profiles[si].lower, Dimension::Speed, 2) + " to " +
               d.num(r.profiles[si].upper, Dimension::Speed, 2) + " " + V + " (the other vehicle was at rest)";
      }
    }
    out += ".</p>\n";
  }
  std::string agree;
  for (const auto& row : f.cross_check) {
    if (!row.dv_measured_B_mps) continue;
    agree += (agree.empty() ? "" : ", ") + xml_escape(row.source) + " " +
             d.num((row.dv_fit_B_mps - *row.dv_measured_B_mps).norm(), Dimension::Speed, 2);
  }
  if (!agree.empty()) {
    out += "<p>Agreement with the EDRs corrected to the CG and the laboratory instruments, |fitted Δv − measured Δv| in " +
           xml_escape(d.unit(Dimension::Speed)) + ": " + agree + ". " + xml_escape(independence_text(p)) + "</p>\n";
  }
  bool undetermined = false;
  for (const auto& pr : r.profiles) undetermined = undetermined || !pr.determined;
  if (undetermined) out += "<p class=\"note\">" + xml_escape(best_point_caveat()) + "</p>\n";
  out += "<p class=\"note\">The plan view and playback below show this fitted event; the file's own motion is the "
         "alternative there. Details: <a href=\"#fit\">Fit</a>.</p>\n";
  return out + "</div>\n";
}

}  // namespace

std::string summary_section(const CaseResults& c, const Display& d) {
  const scenario::Scenario& s = *c.scenario;
  const std::string L = d.unit(Dimension::Length), V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate);
  std::string out = "<section id=\"summary\"><h2>Summary</h2>\n";
  out += reconstruction_block(c, d);
  out += "<h3>The case</h3>\n";
  if (!s.description.empty()) out += "<p>" + xml_escape(s.description) + "</p>\n";
  out += "<p>Scenario file <code>" + xml_escape(s.file) + "</code>. Vehicle frame: x forward, y right, origin at the CG; "
         "headings and yaw rates positive clockwise seen from above (SAE J670).</p>\n";

  Table v{{"vehicle", "name", "role", "weight (" + d.unit(Dimension::Force) + ")", "length (" + L + ")",
           "wheelbase (" + L + ")", "width (" + L + ")", "yaw inertia (" + d.unit(Dimension::YawInertia) + ")", "EDRs",
           "wheels after the impact", "specification"},
          {},
          {false, false, false, true, true, true, true, true, false, false, false}};
  for (const auto& veh : s.vehicles) {
    std::string role;
    if (s.impact) role = veh.id == s.impact->vehicle_1 ? "vehicle 1" : veh.id == s.impact->vehicle_2 ? "vehicle 2" : "";
    std::string edrs;
    for (const auto& e : veh.edrs) edrs += (edrs.empty() ? "" : ", ") + e.id;
    v.rows.push_back({veh.id, veh.name, role, d.num(veh.mass_kg * geom::kStandardGravity_mps2, Dimension::Force, 0),
                      d.num(veh.length_m, Dimension::Length, 2), d.num(veh.wheelbase_m, Dimension::Length, 2),
                      veh.width_m ? d.num(*veh.width_m, Dimension::Length, 2) : "",
                      veh.yaw_inertia_kgm2 ? d.num(*veh.yaw_inertia_kgm2, Dimension::YawInertia, 1) : "estimated",
                      edrs.empty() ? "none" : edrs, wheel_modes(veh), veh.spec ? spec_provenance_text(veh) : "scenario file"});
  }
  out += html_table(v, "Vehicles");

  Table e{{"evidence", "vehicle", "value", "source"}, {}, {}};
  for (const auto& x : s.evidence.impact_speeds) e.rows.push_back({"impact speed", x.vehicle, d.num(x.speed_mps, Dimension::Speed, 1) + " " + V, x.source});
  for (const auto& x : s.evidence.rests) {
    std::string value;
    auto add = [&](const std::string& part) { value += (value.empty() ? "" : "; ") + part; };
    if (x.position_W_m) add("CG at " + d.vec(*x.position_W_m, Dimension::Length, 2) + " " + L);
    if (x.heading_rad) add("heading " + fixed(wrap_deg(*x.heading_rad), 1) + " deg");
    if (x.cg_displacement_m) add("CG displacement " + d.num(*x.cg_displacement_m, Dimension::Length, 2) + " " + L);
    if (x.rotation_rad) add("total rotation " + fixed(*x.rotation_rad * kRadToDeg, 1) + " deg");
    e.rows.push_back({"rest", x.vehicle, value, x.source});
  }
  for (const auto& x : s.evidence.accelerometers) {
    std::string value = x.id + " at " + d.vec(x.r_BA_m, Dimension::Length, 2) + " " + L + ", " +
                        std::string(scenario::name(x.frame)) + " Δv " + d.vec(x.dv_mps, Dimension::Speed, 2);
    if (x.dv_uncertainty_mps) value += " ± " + d.vec(*x.dv_uncertainty_mps, Dimension::Speed, 2);
    e.rows.push_back({"accelerometer", x.vehicle, value + " " + V, x.source});
  }
  for (const auto& x : s.evidence.yaw_rates) {
    std::string value;
    auto add = [&](const std::string& part) { value += (value.empty() ? "" : "; ") + part; };
    if (x.peak_radps) add("peak " + d.num(*x.peak_radps, Dimension::AngularRate, 1) + " " + W);
    if (x.pulse_rotation_rad) add("rotation in the pulse " + fixed(*x.pulse_rotation_rad * kRadToDeg, 1) + " deg");
    if (x.total_rotation_rad) add("total rotation " + fixed(*x.total_rotation_rad * kRadToDeg, 1) + " deg");
    e.rows.push_back({"yaw rate", x.vehicle, value, x.source});
  }
  for (const auto& x : s.evidence.crush_profiles) {
    std::string depths;
    for (double c : x.depths_m) depths += (depths.empty() ? "" : ", ") + d.num(c, Dimension::Length, 2);
    e.rows.push_back({"crush profile", x.vehicle,
                      "\"" + x.label + "\", " + std::string(scenario::side_name(x.side)) + " side, L " +
                          d.num(x.length_m, Dimension::Length, 2) + ", D " + d.num(x.offset_m, Dimension::Length, 2) + ", C " +
                          depths + " " + L,
                      x.source});
  }
  out += html_table(e, "Evidence, with its sources");
  return out + "</section>\n";
}

}  // namespace crashfit::report::html

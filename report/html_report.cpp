#include "report/html_report.h"

#include "report/posterior_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <utility>

#include <nlohmann/json.hpp>

#include "geom/angle.h"
#include "report/correct_report.h"
#include "report/impact_report.h"
#include "report/markup.h"
#include "report/simulate_report.h"
#include "report/table.h"
#include "report/vehicles_report.h"
#include "scenario/names.h"
#include "uncertainty/corridor.h"
#include "vehicle/outline.h"

namespace crashfit::report {

namespace {

using sim::Vec2;
using units::Dimension;
using units::DisplaySystem;

using units::kRadToDeg;
using units::wrap_deg;

// The friction at the contact: between the two vehicles, or between the vehicle and a fixed object.
const char* friction_label(bool with_object) {
  return with_object ? ", vehicle-object friction " : ", inter-vehicle friction ";
}
const char* sliding_note(bool sliding, bool with_object) {
  if (!sliding) return "";
  return with_object ? " (sliding: capped by the vehicle-object friction)" : " (sliding: capped by the inter-vehicle friction)";
}

// Values in display units, with the unit's name for column headers.
struct Display {
  DisplaySystem sys;
  std::string unit(Dimension d) const { return std::string(units::display_unit(d, sys)); }
  std::string num(double si, Dimension d, int decimals) const {
    return fixed(units::from_si(si, units::display_unit(d, sys)), decimals);
  }
  std::string vec(const Vec2& si, Dimension d, int decimals) const {
    return "(" + num(si.x(), d, decimals) + ", " + num(si.y(), d, decimals) + ")";
  }
};

// A report::Table as an HTML table; right-aligned columns get class "num".
std::string html_table(const Table& t, const std::string& caption = "") {
  auto right = [&](std::size_t col) { return col < t.right_align.size() && t.right_align[col]; };
  std::string out = "<table>";
  if (!caption.empty()) out += "<caption>" + xml_escape(caption) + "</caption>";
  out += "<thead><tr>";
  for (std::size_t i = 0; i < t.header.size(); ++i) out += std::string(right(i) ? "<th class=\"num\">" : "<th>") + xml_escape(t.header[i]) + "</th>";
  out += "</tr></thead><tbody>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) out += std::string(right(i) ? "<td class=\"num\">" : "<td>") + xml_escape(row[i]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

// A text report exactly as the CLI prints it, folded away.
std::string as_printed(const std::string& command, const std::string& text) {
  return "<details><summary>The full output of <code>" + xml_escape(command) + "</code></summary><pre>" + xml_escape(text) +
         "</pre></details>\n";
}

// A string for a <script type="application/json"> element: "</" and "<!--" cannot end or confuse
// the element when every '<' is written as the JSON escape \u003c.
std::string script_json(const nlohmann::json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string wheel_modes(const scenario::VehicleDef& v) {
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

std::string correction_status(edr::CorrectionStatus s) {
  switch (s) {
    case edr::CorrectionStatus::Ok: return "ok";
    case edr::CorrectionStatus::NearSingular: return "near-singular";
    case edr::CorrectionStatus::Singular: return "singular";
    case edr::CorrectionStatus::NoImpulse: return "no impulse";
    case edr::CorrectionStatus::InvalidInput: return "invalid input";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------

// The width and height attributes of an SVG's opening tag (0 where absent).
std::pair<double, double> svg_size(const std::string& svg) {
  const std::string tag = svg.substr(0, svg.find('>'));
  auto attribute = [&](const char* name) {
    const std::size_t at = tag.find(std::string(" ") + name + "=\"");
    return at == std::string::npos ? 0.0 : std::atof(tag.c_str() + at + std::strlen(name) + 3);
  };
  return {attribute("width"), attribute("height")};
}

// The events the page draws: the fitted event first when there is one (the reconstruction), then
// the file's own motion ([impact.motion_k], which the fit starts from).
struct ShownEvent {
  std::string id;     // "fitted", "file": the data-event of its plan view and playback data
  std::string label;  // for the choice and the table headings
  const scenario::Scenario* scenario = nullptr;
  const sim::EventResult* event = nullptr;
};

std::vector<ShownEvent> shown_events(const CaseResults& c) {
  std::vector<ShownEvent> out;
  if (c.fit && c.fit->event && c.fit->scenario) {
    out.push_back({"fitted", "the reconstruction: the fitted event at the best point", c.fit->scenario.get(), &*c.fit->event});
    out.push_back({"file", "the file's motion ([impact.motion_k], where the fit starts)", c.scenario, &c.event});
  } else {
    out.push_back({"file", c.fit ? "the file's motion ([impact.motion_k]; the fit found no point to show)" : "the file's motion",
                   c.scenario, &c.event});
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
    const scenario::VehicleDef* veh[] = {st.vehicle_1, st.vehicle_2};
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

// The style of a box that shows an SVG with width and height attributes: as wide as the page
// allows and at most `vh` of the window's height, with the SVG's aspect ratio (no empty bands).
std::string window_fit_style(const std::string& svg, double vh) {
  const auto [w, h] = svg_size(svg);
  if (!(w > 0.0 && h > 0.0)) return "";
  char style[160];
  std::snprintf(style, sizeof style, " style=\"width: min(100%%, calc(%.0fvh * %.4f)); aspect-ratio: %.2f / %.2f\"", vh, w / h, w, h);
  return style;
}

std::string plan_section(const CaseResults& c, const Display& d, const HtmlReportDef& def) {
  const std::vector<ShownEvent> events = shown_events(c);
  std::string out = "<section id=\"plan\"><h2>Plan view and playback</h2>\n";
  if (events.size() > 1) {
    out += "<div class=\"controls\" role=\"radiogroup\" aria-label=\"event shown\"><span>Show</span>";
    for (std::size_t i = 0; i < events.size(); ++i) {
      out += "<label><input type=\"radio\" name=\"event\" value=\"" + events[i].id + "\"" + (i == 0 ? " checked" : "") + "> " +
             xml_escape(events[i].label) + "</label>";
    }
    out += "</div>\n";
  }
  out += "<div class=\"controls\" role=\"toolbar\" aria-label=\"zoom\">"
         "<button id=\"zoom-in\" type=\"button\" title=\"zoom in\">+</button>"
         "<button id=\"zoom-out\" type=\"button\" title=\"zoom out\">&minus;</button>"
         "<button id=\"zoom-reset\" type=\"button\">fit</button>"
         "<span class=\"hint\">wheel to zoom, drag to pan</span></div>\n";
  // Each event's plan view, the first shown and the others hidden until chosen.
  auto plan_views = [&]() {
    std::string v = "<div id=\"plan-view\">";
    for (std::size_t i = 0; i < events.size(); ++i) {
      const std::string what = events[i].id == "fitted" ? "the reconstruction (the fitted event, best point)"
                               : c.fit                  ? "the file's motion (the fit's starting point)"
                                                        : "impact and trajectories to rest";
      const std::string svg = plan_view_svg(*events[i].scenario, *events[i].event, d.sys, def.plan_view, what);
      v += "<div class=\"plan-event\" data-event=\"" + events[i].id + "\"" + (i == 0 ? "" : " hidden") +
           window_fit_style(svg, 65.0) + ">" + svg + "</div>";
    }
    return v + "</div>\n";
  };

  bool any_runs = false;
  for (const auto& ev : events) any_runs = any_runs || ev.event->vehicles.size() == 2;
  if (!any_runs) {
    return out + plan_views() + "<p class=\"warn\">No playback: the impact gave no post-impact state (" +
           xml_escape(sim::status_name(c.event.impact.result.status)) + ").</p></section>\n";
  }
  double t_end_max = 0.0;
  for (const auto& ev : events)
    for (const auto& run : ev.event->vehicles) t_end_max = std::max(t_end_max, run.trajectory.end.t_s);
  out += "<div class=\"controls\" role=\"toolbar\" aria-label=\"playback\">"
         "<button id=\"play\" type=\"button\">&#9654; play</button>"
         "<button id=\"pause\" type=\"button\">&#10074;&#10074; pause</button>"
         "<input id=\"scrubber\" type=\"range\" min=\"0\" max=\"" + fixed(t_end_max, 3) + "\" step=\"any\" value=\"0\" "
         "aria-label=\"time after the impact\">"
         "<span>t = <output id=\"time\">0.00</output> s</span>"
         "<span class=\"speeds\">speed";
  for (const char* k : {"0.1", "0.25", "0.5", "1", "2"}) {
    out += std::string(" <button type=\"button\" class=\"speed\" data-rate=\"") + k + "\" aria-pressed=\"" +
           (std::string(k) == "1" ? "true" : "false") + "\">" + k + "&times;</button>";
  }
  out += "</span></div>\n<div class=\"readouts\">";
  const sim::EventResult& first = *events.front().event;
  for (std::size_t k = 0; k < static_cast<std::size_t>(sim::vehicle_count(first.impact)); ++k) {
    const auto& id = (k == 0 ? first.impact.vehicle_1 : first.impact.vehicle_2)->id;
    out += "<div class=\"readout\" data-id=\"" + xml_escape(id) + "\" style=\"border-color:" + vehicle_colour(static_cast<int>(k)) +
           "\"><b>" + xml_escape(id) + "</b> speed <output class=\"speed-value\">–</output> " + xml_escape(d.unit(Dimension::Speed)) +
           ", yaw rate <output class=\"yaw-value\">–</output> " + xml_escape(d.unit(Dimension::AngularRate)) +
           " <span class=\"state\"></span></div>";
  }
  double interval = 0.0;
  for (const auto& ev : events)
    if (!ev.event->vehicles.empty()) interval = ev.event->vehicles[0].model.def.output_interval_s;
  out += "</div>\n<p class=\"note\">Playback shows the simulated motion from the end of the impact (t = 0) to rest, in "
         "real time at 1&times;; positions and headings are interpolated linearly between the path samples (every " +
         fixed(interval, 3) + " s, CVODE's interpolant). Each vehicle stays at rest once it gets there. At t = 0 the moving "
         "outlines are hidden: they would lie on the light outlines at impact.</p>\n";

  out += plan_views();
  // The playback data, SI (CONVENTIONS.md keys), with the factors to the display units.
  nlohmann::json j;
  j["speed_unit"] = d.unit(Dimension::Speed);
  j["speed_display_per_mps"] = units::from_si(1.0, units::display_unit(Dimension::Speed, d.sys));
  j["yaw_rate_unit"] = d.unit(Dimension::AngularRate);
  j["yaw_rate_display_per_radps"] = units::from_si(1.0, units::display_unit(Dimension::AngularRate, d.sys));
  nlohmann::json list = nlohmann::json::array();
  for (const auto& ev : events) {
    double t_end = 0.0;
    nlohmann::json vehicles = nlohmann::json::array();
    for (const auto& run : ev.event->vehicles) {
      t_end = std::max(t_end, run.trajectory.end.t_s);
      nlohmann::json outline = nlohmann::json::array();
      for (const Vec2& q : vehicle::vehicle_outline(*run.vehicle).vertices_B_m) outline.push_back({q.x(), q.y()});
      nlohmann::json t = nlohmann::json::array(), x = t, y = t, h = t, vx = t, vy = t, w = t;
      for (const auto& smp : run.trajectory.path) {
        t.push_back(smp.t_s), x.push_back(smp.r_W_m.x()), y.push_back(smp.r_W_m.y()), h.push_back(smp.heading_rad);
        vx.push_back(smp.v_W_mps.x()), vy.push_back(smp.v_W_mps.y()), w.push_back(smp.yaw_rate_radps);
      }
      vehicles.push_back({{"id", run.vehicle->id},
                          {"status", sim::status_name(run.trajectory.status)},
                          {"outline_B_m", outline},
                          {"t_s", t},
                          {"x_W_m", x},
                          {"y_W_m", y},
                          {"heading_rad", h},
                          {"vx_W_mps", vx},
                          {"vy_W_mps", vy},
                          {"yaw_rate_radps", w}});
    }
    list.push_back({{"id", ev.id}, {"label", ev.label}, {"t_end_s", t_end}, {"vehicles", vehicles}});
  }
  j["events"] = list;
  out += "<script type=\"application/json\" id=\"playback-data\">" + script_json(j) + "</script>\n";
  return out + "</section>\n";
}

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

std::string correction_section(const CaseResults& c, const Display& d) {
  const scenario::Scenario& s = *c.scenario;
  std::string out = "<section id=\"correction\"><h2>EDR correction to the CG</h2>\n";
  if (!c.correction) return out + "<p>The scenario has no EDRs.</p></section>\n";
  const edr::ScenarioCorrection& k = *c.correction;
  const std::string L = d.unit(Dimension::Length), V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate),
                    A = d.unit(Dimension::Angle);
  out += "<p>The paper's closed form (Scurlock, Rich &amp; Poe, eqs. 71-84): each EDR's Δv, recorded off the CG, "
         "corrected to its vehicle's CG; the closing speed along the known closing direction (Appendix 2). Closing "
         "direction: " + xml_escape(k.closing_direction_basis) + ".</p>\n";
  Table t{{"EDR", "vehicle", "position (" + L + ")", "reading Δv_A (" + V + ")", "|R|", "status", "Δv_CG (" + V + ")",
           "|Δv| (" + V + ")", "Δω (" + W + ")", "PDOF (" + A + ")", "clock", "closing speed (" + V + ")"},
          {},
          {false, false, false, false, true, false, false, true, true, true, true, true}};
  for (const auto& e : k.edrs) {
    std::vector<std::string> row{e.edr->id, e.vehicle->id, d.vec(e.edr->r_BA_m, Dimension::Length, 2),
                                 d.vec(e.edr->dv_A_B_mps, Dimension::Speed, 2), fixed(e.result.det_R, 3),
                                 correction_status(e.result.status)};
    if (const auto& r = e.result.corrected) {
      row.insert(row.end(), {d.vec(r->dv_1_mps, Dimension::Speed, 2), d.num(r->dv_1_mag_mps, Dimension::Speed, 2),
                             d.num(r->domega_1_radps, Dimension::AngularRate, 1), fixed(wrap_deg(r->pdof_1_rad), 1),
                             std::to_string(geom::pdof_clock(r->pdof_1_rad)),
                             e.closing_speed_mps ? d.num(*e.closing_speed_mps, Dimension::Speed, 2) : "unknown"});
    } else {
      row.insert(row.end(), {"", "", "", "", "", ""});
    }
    t.rows.push_back(row);
  }
  for (const auto& a : s.evidence.accelerometers) {
    t.rows.push_back({"accelerometer " + a.id, a.vehicle, d.vec(a.r_BA_m, Dimension::Length, 2), "", "", "measured",
                      d.vec(a.dv_mps, Dimension::Speed, 2), d.num(a.dv_mps.norm(), Dimension::Speed, 2), "", "", "", ""});
  }
  for (const auto& x : s.evidence.impact_speeds) {
    t.rows.push_back({"documented impact speed", x.vehicle, "", "", "", "measured", "", "", "", "", "",
                      d.num(x.speed_mps, Dimension::Speed, 2)});
  }
  out += html_table(t);
  for (const auto& w : correction_warnings(k, c.correction_def)) out += "<p class=\"warn\">" + xml_escape(w) + "</p>\n";
  out += as_printed("crashfit correct", correct_table(s, k, c.correction_def, d.sys));
  return out + "</section>\n";
}

std::string impact_tables(const sim::ImpactStage& st, const Display& d) {
  const sim::ImpactResult& r = st.result;
  const std::string V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate), A = d.unit(Dimension::Angle);
  std::string out;
  if (r.status != sim::ImpactStatus::Ok) {
    out += "<p class=\"warn\">The impulse model refused the impact: " + xml_escape(sim::status_name(r.status)) + ".</p>\n";
  } else {
    out += "<p>Impulse-momentum model (Brach; Kudlich-Slibar), restitution e = " + fixed(st.def.restitution, 3) +
           "; impulse on " + xml_escape(st.vehicle_1->id) + " " + d.vec(r.impulse_W_ns, Dimension::Impulse, 0) + " " +
           xml_escape(d.unit(Dimension::Impulse)) + " (earth frame), impulse ratio P_t/P_n " + fixed(r.impulse_ratio, 3) +
           sliding_note(r.sliding, st.object != nullptr) + "; kinetic energy lost " +
           d.num(r.energy_lost_J, Dimension::Energy, 0) + " " + xml_escape(d.unit(Dimension::Energy)) + ".</p>\n";
    Table t{{"vehicle", "pre-impact velocity (" + V + ")", "Δv own frame (" + V + ")", "|Δv| (" + V + ")", "Δω (" + W + ")",
             "PDOF (" + A + ")", "clock", "post-impact velocity (" + V + ")", "post-impact yaw rate (" + W + ")",
             "EES (" + V + ")"},
            {},
            {false, false, false, true, true, true, true, false, true, true}};
    const sim::BodyState* pre[] = {&st.input.state_1, &st.input.state_2};
    const sim::BodyImpact* b[] = {&r.body_1, &r.body_2};
    const scenario::VehicleDef* v[] = {st.vehicle_1, st.vehicle_2};
    for (int k = 0; k < sim::vehicle_count(st); ++k) {
      t.rows.push_back({v[k]->id, d.vec(pre[k]->v_W_mps, Dimension::Speed, 2), d.vec(b[k]->dv_B_mps, Dimension::Speed, 2),
                        d.num(b[k]->dv_B_mps.norm(), Dimension::Speed, 2), d.num(b[k]->dyaw_rate_radps, Dimension::AngularRate, 1),
                        fixed(wrap_deg(b[k]->pdof_rad), 1), std::to_string(b[k]->pdof_clock),
                        d.vec(b[k]->v_W_post_mps, Dimension::Speed, 2), d.num(b[k]->yaw_rate_post_radps, Dimension::AngularRate, 1),
                        d.num(b[k]->ees_mps, Dimension::Speed, 2)});
    }
    out += html_table(t);
  }
  for (const auto& w : st.warnings) out += "<p class=\"warn\">" + xml_escape(w) + "</p>\n";
  return out;
}

std::string impact_section(const CaseResults& c, const Display& d) {
  const std::vector<ShownEvent> events = shown_events(c);
  std::string out = "<section id=\"impact\"><h2>Impact</h2>\n";
  for (const auto& ev : events) {
    if (events.size() > 1) out += "<h3>" + xml_escape(ev.label) + "</h3>\n";
    out += impact_tables(ev.event->impact, d);
  }
  out += as_printed("crashfit impact", impact_table(*c.scenario, c.event.impact, c.correction, d.sys));
  return out + "</section>\n";
}

std::string rest_tables(const sim::EventResult& e, const Display& d) {
  const std::string L = d.unit(Dimension::Length);
  if (e.vehicles.size() != 2) return "<p class=\"warn\">No trajectories: the impact gave no post-impact state.</p>\n";
  Table t{{"vehicle", "status", "time to rest (s)", "rest CG (" + L + ")", "rest heading (deg)", "CG displacement (" + L + ")",
           "total rotation (deg)", "path length (" + L + ")"},
          {},
          {false, false, true, false, true, true, true, true}};
  Table x{{"vehicle", "quantity", "simulated", "documented", "simulated − documented", "source"}, {},
          {false, false, true, true, true, false}};
  for (const auto& run : e.vehicles) {
    const auto& r = run.trajectory;
    t.rows.push_back({run.vehicle->id, sim::status_name(r.status), fixed(r.time_to_rest_s, 2), d.vec(r.rest_position_W_m, Dimension::Length, 2),
                      fixed(wrap_deg(r.rest_heading_rad), 1), d.num(r.cg_displacement_m, Dimension::Length, 2),
                      fixed(r.total_rotation_rad * kRadToDeg, 1), d.num(r.path_length_m, Dimension::Length, 2)});
    const auto* ev = run.rest_evidence;
    if (!ev) {
      x.rows.push_back({run.vehicle->id, "rest", "", "not documented", "", ""});
      continue;
    }
    if (ev->cg_displacement_m) {
      x.rows.push_back({run.vehicle->id, "CG displacement (" + L + ")", d.num(r.cg_displacement_m, Dimension::Length, 2),
                        d.num(*ev->cg_displacement_m, Dimension::Length, 2),
                        d.num(r.cg_displacement_m - *ev->cg_displacement_m, Dimension::Length, 2), ev->source});
    }
    if (ev->rotation_rad) {
      x.rows.push_back({run.vehicle->id, "total rotation (deg)", fixed(r.total_rotation_rad * kRadToDeg, 1),
                        fixed(*ev->rotation_rad * kRadToDeg, 1), fixed((r.total_rotation_rad - *ev->rotation_rad) * kRadToDeg, 1),
                        ev->source});
    }
    if (ev->position_W_m) {
      x.rows.push_back({run.vehicle->id, "rest CG (" + L + ")", d.vec(r.rest_position_W_m, Dimension::Length, 2),
                        d.vec(*ev->position_W_m, Dimension::Length, 2),
                        "distance " + d.num((r.rest_position_W_m - *ev->position_W_m).norm(), Dimension::Length, 2), ev->source});
    }
    if (ev->heading_rad) {
      x.rows.push_back({run.vehicle->id, "rest heading (deg)", fixed(wrap_deg(r.rest_heading_rad), 1), fixed(wrap_deg(*ev->heading_rad), 1),
                        fixed(wrap_deg(r.rest_heading_rad - *ev->heading_rad), 1), ev->source});
    }
  }
  std::string out = html_table(t, "Simulated trajectories to rest (CVODE)");
  out += html_table(x, "Against the documented rest");
  if (e.secondary_contact) {
    out += "<p class=\"warn\">Secondary contact at t = " + fixed(e.secondary_contact->t_s, 2) + " s between " +
           xml_escape(e.secondary_contact->body_a) + " and " + xml_escape(e.secondary_contact->body_b) + " (reported, not resolved).</p>\n";
  }
  for (const auto& w : e.warnings) out += "<p class=\"warn\">" + xml_escape(w) + "</p>\n";
  return out;
}

std::string rest_section(const CaseResults& c, const Display& d) {
  const std::vector<ShownEvent> events = shown_events(c);
  std::string out = "<section id=\"rest\"><h2>Rest poses against the evidence</h2>\n";
  for (const auto& ev : events) {
    if (events.size() > 1) out += "<h3>" + xml_escape(ev.label) + "</h3>\n";
    out += rest_tables(*ev.event, d);
  }
  if (c.event.vehicles.size() == 2) out += as_printed("crashfit simulate", simulate_table(*c.scenario, c.event, d.sys));
  return out + "</section>\n";
}

// An SVG drawn for a fixed size, made to scale with the page: the viewBox of its own width and
// height (histogram_svg gives none), so CSS can size it without cropping.
std::string scalable(const std::string& svg, double width_px, double height_px) {
  if (svg.rfind("<svg ", 0) != 0 || svg.find(" viewBox=") < svg.find('>')) return svg;
  char box[64];
  std::snprintf(box, sizeof box, "<svg viewBox=\"0 0 %.2f %.2f\" ", width_px, height_px);
  return box + svg.substr(5);
}

// scalable() for an SVG whose opening tag gives its size as width="W" height="H".
std::string scalable(const std::string& svg) {
  const auto [w, h] = svg_size(svg);
  return w > 0.0 && h > 0.0 ? scalable(svg, w, h) : svg;
}

std::string monte_carlo_section(const uncertainty::McResult& mc, const Display& d, const HtmlReportDef& def,
                                const std::string& version) {
  const std::string V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate), A = d.unit(Dimension::Angle);
  std::string out = "<section id=\"monte-carlo\"><h2>Monte Carlo</h2>\n";
  out += "<p>" + std::to_string(mc.end - mc.begin) + " trials per EDR and corridor, the scenario's [uncertainty] inputs "
         "sampled per trial (the paper's Table 3); best estimate from the best inputs, the 2.5 % and 97.5 % percentiles "
         "and the extremes of the trials (the paper's Tables 5 and 7).</p>\n";
  Table t{{"EDR", "vehicle", "corridor", "failed", "quantity", "best", "2.5 %", "median", "97.5 %", "min", "max"},
          {},
          {false, false, false, true, false, true, true, true, true, true, true}};
  struct Shown {
    int q;
    std::string label;
    Dimension dim;
  };
  const Shown shown[] = {{uncertainty::kDvMag, "|Δv| (" + V + ")", Dimension::Speed},
                         {uncertainty::kDomega, "Δω (" + W + ")", Dimension::AngularRate},
                         {uncertainty::kPdof, "PDOF (" + A + ")", Dimension::Angle},
                         {uncertainty::kClosingSpeed, "closing speed (" + V + ")", Dimension::Speed}};
  for (const auto& run : mc.runs) {
    // The corridor's name as the command line spells it (--corridor paper|none|FILE: "custom").
    const std::string corridor =
        run.corridor < mc.corridors.size() ? uncertainty::corridor_model_name(mc.corridors[run.corridor].model) : "none";
    bool first = true;
    for (const Shown& q : shown) {
      if (q.q == uncertainty::kClosingSpeed && !run.closing_speed_known) continue;
      const auto& st = run.stats[static_cast<std::size_t>(q.q)];
      auto at = [&](int per_mille) {
        const auto v = uncertainty::percentile(st, per_mille);
        return v ? d.num(*v, q.dim, 2) : std::string("–");
      };
      t.rows.push_back({first ? run.edr_id : "", first ? run.vehicle_id : "", first ? corridor : "",
                        first ? std::to_string(run.failed_total()) : "", q.label,
                        d.num(run.best.values[static_cast<std::size_t>(q.q)], q.dim, 2), at(25), at(500), at(975), at(0),
                        at(1000)});
      first = false;
    }
  }
  out += html_table(t);
  out += "<div class=\"histograms\">\n";
  for (const auto& run : mc.runs) {
    const auto& h = def.histogram;
    out += "<figure>" + scalable(histogram_svg(mc, run, uncertainty::kDvMag, d.sys, h), h.width_px, h.height_px) + "</figure>\n";
    if (run.closing_speed_known) {
      out += "<figure>" + scalable(histogram_svg(mc, run, uncertainty::kClosingSpeed, d.sys, h), h.width_px, h.height_px) +
             "</figure>\n";
    }
  }
  out += "</div>\n";
  out += as_printed("crashfit mc", mc_table(mc, d.sys, version));
  return out + "</section>\n";
}

std::string fit_section(const FitCase& f, const Display& d, const std::string& version) {
  const optimizer::FitResult& r = f.result;
  const optimizer::FitProblem& p = f.problem;
  std::string out = "<section id=\"fit\"><h2>Fit to the evidence</h2>\n";
  out += "<p>Configuration " + xml_escape(p.variant.empty() ? std::string("[fit]") : "[fit.variants." + p.variant + "]") +
         (p.description.empty() ? "" : ": " + xml_escape(p.description)) + ". " + xml_escape(independence_text(p)) + "</p>\n";
  out += "<p>" + std::to_string(r.evaluations) + " simulations of the event (" + std::to_string(r.failed_evaluations) +
         " failed, penalised and counted), " + fixed(r.wall_s, 2) + " s; global stage: " + xml_escape(r.global_status) +
         "; local stage: " + xml_escape(r.local_status) + ". Profile: the range of each parameter with the objective within " +
         fixed(r.options.profile_threshold, 1) + " of the best, the other parameters re-optimised (" +
         std::to_string(r.profile_evaluations) + " more simulations, " + fixed(r.profile_wall_s, 2) + " s).</p>\n";
  if (!r.solver_failure.empty()) out += "<p class=\"failed\">Solver failure: " + xml_escape(r.solver_failure) + "</p>\n";
  if (!r.best.ok) {
    return out + "<p class=\"failed\">No evaluation succeeded: " + xml_escape(r.best.failure) + "</p>\n" +
           as_printed("crashfit fit", fit_table(p, r, f.cross_check, d.sys, version)) + "</section>\n";
  }
  if (!r.quality.consistent) {
    out += "<p class=\"failed\">The fit does not reproduce the evidence: " + xml_escape(r.quality.reason) + ".</p>\n";
  }
  Table pt{{"parameter", "unit", "profile low", "profile high", "determined by the evidence", "best", "initial", "lower bound",
            "upper bound"},
           {},
           {false, false, true, true, false, true, true, true, true}};
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    const auto& q = p.parameters[i];
    const int dec = q.dimension == Dimension::Dimensionless ? 3 : 2;
    auto v = [&](double si, int decimals) { return parameter_value(q, d.sys, si, decimals); };
    std::string lo = "–", hi = "–";
    if (i < r.profiles.size()) {
      lo = v(r.profiles[i].lower, dec) + (r.profiles[i].lower_at_bound ? " (bound)" : "");
      hi = v(r.profiles[i].upper, dec) + (r.profiles[i].upper_at_bound ? " (bound)" : "");
    }
    pt.rows.push_back({q.name, parameter_unit(q, d.sys), lo, hi, determination_text(r, i), v(r.x_best[i], dec + 1),
                       v(q.def.initial, dec), v(q.def.lower, dec), v(q.def.upper, dec)});
  }
  out += html_table(pt, "Free parameters: the profile intervals, whether the evidence determines each, the best values");
  Table tt{{"target", "component", "simulated", "documented", "tolerance", "residual"}, {}, {false, false, true, true, true, true}};
  for (const auto& t : r.best.targets) {
    bool first = true;
    for (const auto& res : t.residuals) {
      const std::string u = d.unit(res.dimension);
      tt.rows.push_back({first ? t.name : "", res.name + (u.empty() ? "" : " (" + u + ")"), d.num(res.simulated, res.dimension, 2),
                         d.num(res.documented, res.dimension, 2), d.num(res.tolerance, res.dimension, 2), fixed(res.scaled, 3)});
      first = false;
    }
  }
  tt.rows.push_back({"objective (Σ residual²)", "", "", "", "", fixed(r.best.objective, 4)});
  out += html_table(tt, "Targets: residual = (simulated − documented) / tolerance");
  out += "<p>Quality: largest |residual| " + fixed(r.quality.max_abs_residual, 3) + " (limit " +
         fixed(r.options.inconsistent_residual, 1) + "), objective " + fixed(r.quality.objective, 4) + " (limit " +
         fixed(r.quality.objective_limit, 2) + ", the " + fixed(100.0 * (1.0 - r.options.inconsistent_probability), 1) +
         " % quantile of chi-square with " + std::to_string(r.quality.residuals) + " degrees of freedom): " +
         (r.quality.consistent ? "the fit reproduces the evidence." : "<span class=\"failed\">inconsistent</span>.") + "</p>\n";
  const std::string V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate);
  Table ct{{"vehicle", "source", "fit Δv (" + V + ")", "measured Δv (" + V + ")", "|difference| (" + V + ")", "fit Δω (" + W + ")",
            "measured Δω (" + W + ")", "note"},
           {},
           {false, false, true, true, true, true, true, false}};
  auto pair = [&](const Vec2& v) { return "(" + d.num(v.x(), Dimension::Speed, 2) + ", " + d.num(v.y(), Dimension::Speed, 2) + ")"; };
  for (const auto& row : f.cross_check) {
    const bool has_dv = row.dv_measured_B_mps.has_value();
    ct.rows.push_back({row.vehicle, row.source, has_dv ? pair(row.dv_fit_B_mps) : "", has_dv ? pair(*row.dv_measured_B_mps) : "",
                       has_dv ? d.num((row.dv_fit_B_mps - *row.dv_measured_B_mps).norm(), Dimension::Speed, 2) : "",
                       d.num(row.domega_fit_radps, Dimension::AngularRate, 1),
                       row.domega_measured_radps ? d.num(*row.domega_measured_radps, Dimension::AngularRate, 1) : "", row.note});
  }
  out += html_table(ct, "Cross-check: the fitted Δv and Δω at the CG (vehicle frame at impact) beside each EDR corrected to "
                        "the CG with the fitted geometry (eqs. 61-84) and the laboratory instruments");
  out += "<p class=\"note\">" + xml_escape(independence_text(p));
  bool undetermined = false;
  for (const auto& pr : r.profiles) undetermined = undetermined || !pr.determined;
  if (undetermined) out += " " + xml_escape(best_point_caveat());
  out += "</p>\n<div class=\"histograms\">\n";
  if (!r.profiles.empty()) {
    out += "<figure class=\"wide\">" + scalable(fit_profiles_svg(p, r, d.sys)) +
           "<figcaption>Profiles: the objective above the best against each parameter, the others re-optimised; the "
           "interval is where it stays within " + fixed(r.options.profile_threshold, 0) + "</figcaption></figure>\n";
  }
  out += "<figure>" + scalable(fit_trace_svg(r)) + "<figcaption>Convergence: the objective of each evaluation and the best so far"
         "</figcaption></figure>\n</div>\n";
  out += as_printed("crashfit fit", fit_table(p, r, f.cross_check, d.sys, version));
  return out + "</section>\n";
}

std::string posterior_section(const optimizer::FitProblem& p, const inference::EventPosterior& r, const Display& d) {
  std::string out = "<section id=\"posterior\"><h2>Posterior: what the evidence determines</h2>\n";
  out += "<p>The free parameters of the fit as a distribution given its targets, on the full simulator: each target's "
         "residual Gaussian with its tolerance (or its own sigma) as σ, each parameter's prior as the file gives it "
         "(uniform over its bounds unless stated). " + xml_escape(sampler_line(r)) + "</p>\n";
  for (const auto& w : r.warnings) out += "<p class=\"failed\">Warning: " + xml_escape(w) + "</p>\n";
  if (r.parameters.empty()) return out + "</section>\n";
  out += html_table(posterior_quantity_table(p, r, d.sys),
                    "Each quantity: its prior's central 95 % beside the posterior's median and central 95 % and 90 % intervals");
  if (!r.predictive.empty()) {
    out += html_table(posterior_predictive_table(r, d.sys), "The posterior predictive of every target (" +
                                                                std::to_string(r.predictive.front().draws) +
                                                                " nearly independent draws simulated to rest)");
  }
  for (const std::string& line : probability_lines(r)) out += "<p>" + xml_escape(line) + "</p>\n";
  out += "<figure>" + posterior_corner_svg(p, r, d.sys) +
         "<figcaption>Corner plot: each parameter's marginal (2.5, 50 and 97.5 % marked, the prior's 95 % shaded, a documented "
         "speed as a reference line) and every pair's scatter. Separate clouds are separate modes.</figcaption></figure>\n";
  out += "<figure>" + posterior_trace_svg(p, r, d.sys) +
         "<figcaption>Trace of every parameter: one line per ensemble (the walkers' average, the chains R̂ compares). "
         "Ensembles that stay apart have not mixed.</figcaption></figure>\n";
  return out + "</section>\n";
}

std::string maps_section(const CaseResults& c, const MapCase& m, const Display& d) {
  const scenario::Scenario& s = *c.scenario;
  std::string out = "<section id=\"maps\"><h2>Where an EDR can be trusted: position maps</h2>\n";
  out += "<p>The paper's Figures 27-32 for " + xml_escape(m.truth.vehicle->name) + ": the EDR correction to the CG (eqs. 81-82) of "
         "a reading taken at each position of the vehicle, with the true Δv from the accelerometer " +
         xml_escape(m.truth.accelerometer->id) + " at the CG, degraded by the EDR error model (threshold, offset, corridor). Seen "
         "from above, x forward to the right; the paper's figures are seen from below. Each figure shows the outline, the "
         "R0 line and point, the impulse centroid and direction, the zero corridors and the zero box.</p>\n";
  out += "<div class=\"maps\">\n";
  const MapViewDef view = map_view_defaults();
  for (const auto& f : m.figures) {
    out += "<figure>" + scalable(map_svg(s, m.truth, f, d.sys, view)) + "<figcaption>" + xml_escape(f.title) + "</figcaption></figure>\n";
  }
  out += "</div>\n";
  out += as_printed("crashfit map", map_table(s, m.truth, m.figures, d.sys));
  return out + "</section>\n";
}

std::string provenance_section(const CaseResults& c, const Provenance& p) {
  const scenario::Scenario& s = *c.scenario;
  Table t{{"item", "value"}, {}, {}};
  t.rows.push_back({"crashfit version", p.version});
  t.rows.push_back({"scenario file", s.file});
  t.rows.push_back({"scenario SHA-256", p.scenario_sha256});
  t.rows.push_back({"seed", std::to_string(s.seed)});
  const auto& st = c.event.impact;
  char rcond[32];
  std::snprintf(rcond, sizeof rcond, "%.3g", st.def.singular_K_rcond);
  t.rows.push_back({"impulse model", "restitution " + fixed(st.def.restitution, 3) + friction_label(st.object != nullptr) +
                                         (std::isinf(st.def.friction_cap) ? std::string("none") : fixed(st.def.friction_cap, 2)) +
                                         ", K refused at 4·det K/(tr K)² ≤ " + rcond});
  if (c.correction) {
    t.rows.push_back({"EDR correction", "|R| refused at ≤ " + fixed(c.correction_def.singular_det_R, 3) + ", flagged below " +
                                            fixed(c.correction_def.warn_det_R, 3)});
  }
  for (const auto& run : c.event.vehicles) {
    const auto& d = run.model.def;
    char tol[256];
    std::snprintf(tol, sizeof tol,
                  "CVODE %s, rtol %.3g, atol %.3g, t_max %.3g s, output every %.3g s, max step %.3g s, rest below "
                  "%.3g m/s and %.3g deg/s; %ld steps, %ld RHS evaluations",
                  d.method == sim::TrajectoryMethod::Adams ? "Adams" : "BDF", d.rtol, d.atol, d.t_max_s,
                  d.output_interval_s, d.max_step_s, d.rest_speed_mps, d.rest_yaw_rate_radps * kRadToDeg,
                  run.trajectory.steps, run.trajectory.rhs_evaluations);
    t.rows.push_back({"trajectory of " + run.vehicle->id, tol});
  }
  if (c.monte_carlo) {
    t.rows.push_back({"Monte Carlo", std::to_string(c.monte_carlo->total_trials) + " trials per EDR and corridor, " +
                                         std::to_string(c.monte_carlo->threads) + " threads (the result does not depend on "
                                         "them), " + fixed(c.monte_carlo->wall_time_s, 2) + " s"});
  }
  t.rows.push_back({"wall time", fixed(p.wall_time_s, 2) + " s"});
  if (c.fit) {
    const auto& r = c.fit->result;
    t.rows.push_back({"Fit", "configuration " + (c.fit->problem.variant.empty() ? std::string("[fit]") : "[fit.variants." + c.fit->problem.variant + "]") +
                                 "; " + std::to_string(r.evaluations) + " evaluations and " + std::to_string(r.profile_evaluations) +
                                 " for the profiles (deterministic: the same scenario gives the same answer), " +
                                 fixed(r.wall_s + r.profile_wall_s, 2) + " s"});
  }
  std::string out = "<section id=\"provenance\"><h2>Provenance</h2>\n" + html_table(t);
  out += "<p>Reproduce this page (the same version and scenario file give the same numbers; only the wall time "
         "differs):</p><pre id=\"command-line\">" + xml_escape(p.command_line) + "</pre>\n";
  out += "<p>Check the scenario file: <code>sha256sum " + xml_escape(s.file) + "</code> prints the hash above.</p>\n";
  return out + "</section>\n";
}

constexpr const char* kStyle = R"CSS(
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 1200px; padding: 0 16px 40px; color: #222; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: 4px; margin-top: 1.6em; }
nav a { margin-right: 12px; }
table { border-collapse: collapse; margin: 8px 0 16px; font-size: 0.9em; }
caption { text-align: left; font-weight: bold; padding: 4px 0; }
th, td { border: 1px solid #ddd; padding: 3px 6px; vertical-align: top; }
th { background: #f3f3f3; }
.num { text-align: right; font-variant-numeric: tabular-nums; }
#plan-view { touch-action: none; cursor: grab; }
#plan-view .plan-event { border: 1px solid #ccc; overflow: hidden; margin: 0 auto; }
#plan-view .plan-event[hidden] { display: none; }
#plan-view svg { display: block; width: 100%; height: 100%; }
#reconstruction { border-left: 6px solid #0072B2; padding: 2px 12px; background: #f6f9fc; }
label { margin-right: 12px; }
.controls { display: flex; flex-wrap: wrap; gap: 8px; align-items: center; margin: 8px 0; }
.controls button { font-size: 1em; padding: 2px 10px; }
.speed[aria-pressed="true"] { font-weight: bold; background: #cde; }
#scrubber { flex: 1 1 300px; }
.readouts { display: flex; flex-wrap: wrap; gap: 12px; }
.readout { border-left: 6px solid; padding: 2px 8px; font-variant-numeric: tabular-nums; }
.hint, .note { color: #555; font-size: 0.9em; }
.warn { color: #a00; }
pre { background: #f7f7f7; padding: 8px; overflow-x: auto; font-size: 0.8em; }
.histograms { display: flex; flex-wrap: wrap; gap: 8px; }
.histograms figure { margin: 0; flex: 1 1 45%; }
.histograms figure.wide { flex: 1 1 100%; }
.histograms svg { width: 100%; height: auto; }
.maps { display: flex; flex-wrap: wrap; gap: 8px; }
.maps figure { margin: 0; flex: 1 1 45%; }
.maps svg { width: 100%; height: auto; }
.failed { color: #a00; font-weight: bold; }
)CSS";

// The page's script: zoom and pan by the SVG viewBox, and playback of the embedded path samples.
// An earth-frame point is placed as the plan view places it (report/plan_view.h, playback_layer):
// px = (X − origin_x)·scale, py = top + (Y − origin_y)·scale, the outline's vertices taken to the
// earth frame by x_W = Rot(ψ)·x_B + r_W (vehicle/outline.h).
constexpr const char* kScript = R"JS(
(function () {
  'use strict';
  var holder = document.getElementById('plan-view');
  var dataEl = document.getElementById('playback-data');
  var data = dataEl ? JSON.parse(dataEl.textContent) : { events: [] };
  var scrubber = document.getElementById('scrubber'), timeOut = document.getElementById('time');
  var svg = null, full = null, fullText = '', view = null;
  var ev = null, layer = null, ox = 0, oy = 0, scale = 1, top = 0, vehicles = [];
  var t = 0, rate = 1, playing = false, last = null;

  function applyView() { svg.setAttribute('viewBox', view.join(' ')); }
  function zoom(factor, cx, cy) {
    var w = view[2] * factor, h = view[3] * factor;
    if (w > full[2] * 4 || w < full[2] / 50) return;
    view = [cx - (cx - view[0]) * factor, cy - (cy - view[1]) * factor, w, h];
    applyView();
  }
  function centre() { return [view[0] + view[2] / 2, view[1] + view[3] / 2]; }
  // A screen point in the drawing's coordinates (the letterboxing of preserveAspectRatio included).
  function toSvg(evt) {
    var p = svg.createSVGPoint();
    p.x = evt.clientX;
    p.y = evt.clientY;
    p = p.matrixTransform(svg.getScreenCTM().inverse());
    return [p.x, p.y];
  }
  document.getElementById('zoom-in').addEventListener('click', function () { var c = centre(); zoom(1 / 1.5, c[0], c[1]); });
  document.getElementById('zoom-out').addEventListener('click', function () { var c = centre(); zoom(1.5, c[0], c[1]); });
  document.getElementById('zoom-reset').addEventListener('click', function () {
    view = full.slice();
    svg.setAttribute('viewBox', fullText);
  });
  holder.addEventListener('wheel', function (evt) {
    evt.preventDefault();
    var p = toSvg(evt);
    zoom(evt.deltaY < 0 ? 1 / 1.2 : 1.2, p[0], p[1]);
  }, { passive: false });
  var drag = null;
  holder.addEventListener('pointerdown', function (evt) { drag = toSvg(evt); holder.setPointerCapture(evt.pointerId); });
  holder.addEventListener('pointermove', function (evt) {
    if (!drag) return;
    var p = toSvg(evt);
    view[0] -= p[0] - drag[0];
    view[1] -= p[1] - drag[1];
    applyView();
  });
  holder.addEventListener('pointerup', function () { drag = null; });

  // The sample interval [i, i+1] holding t, and the fraction of the way through it.
  function locate(ts, time) {
    if (time <= ts[0]) return [0, 0];
    var n = ts.length;
    if (time >= ts[n - 1]) return [n - 1, 0];
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (ts[mid] <= time) lo = mid; else hi = mid; }
    return [lo, (time - ts[lo]) / (ts[hi] - ts[lo])];
  }
  function lerp(a, i, f) { return f === 0 ? a[i] : a[i] + (a[i + 1] - a[i]) * f; }
  // The vehicles at time t. At t = 0 the moving outlines are hidden: they would lie on the outlines
  // at impact and the impact point.
  function draw() {
    vehicles.forEach(function (v) {
      var d = v.data, at = locate(d.t_s, t), i = at[0], f = at[1];
      var x = lerp(d.x_W_m, i, f), y = lerp(d.y_W_m, i, f), psi = lerp(d.heading_rad, i, f);
      var c = Math.cos(psi), s = Math.sin(psi);
      var pts = d.outline_B_m.map(function (p) {
        var X = c * p[0] - s * p[1] + x, Y = s * p[0] + c * p[1] + y;
        return ((X - ox) * scale).toFixed(2) + ',' + (top + (Y - oy) * scale).toFixed(2);
      });
      v.shape.setAttribute('points', pts.join(' '));
      v.shape.setAttribute('visibility', t > 0 ? 'visible' : 'hidden');
      var vx = lerp(d.vx_W_mps, i, f), vy = lerp(d.vy_W_mps, i, f);
      if (v.speed) v.speed.textContent = (Math.hypot(vx, vy) * data.speed_display_per_mps).toFixed(1);
      if (v.yaw) v.yaw.textContent = (lerp(d.yaw_rate_radps, i, f) * data.yaw_rate_display_per_radps).toFixed(1);
      if (v.state) v.state.textContent = t >= d.t_s[d.t_s.length - 1] ? '(' + d.status + ')' : '';
    });
    if (timeOut) timeOut.textContent = t.toFixed(2);
    if (scrubber) scrubber.value = t;
  }
  // Shows one event's plan view and binds the playback to its paths.
  function select(id) {
    holder.querySelectorAll('.plan-event').forEach(function (p) { p.hidden = p.dataset.event !== id; });
    svg = holder.querySelector('.plan-event[data-event="' + id + '"] svg');
    fullText = svg.getAttribute('viewBox');
    full = fullText.split(/\s+/).map(Number);
    view = full.slice();
    playing = false;
    t = 0;
    ev = data.events.filter(function (e) { return e.id === id; })[0] || null;
    layer = svg.querySelector('g.playback');
    vehicles = [];
    if (!ev || !layer) return;
    ox = Number(layer.dataset.originXM); oy = Number(layer.dataset.originYM);
    scale = Number(layer.dataset.pxPerM); top = Number(layer.dataset.topPx);
    vehicles = ev.vehicles.map(function (v) {
      var r = document.querySelector('.readout[data-id="' + v.id + '"]');
      return {
        data: v,
        shape: layer.querySelector('.playback-vehicle[data-id="' + v.id + '"]'),
        speed: r && r.querySelector('.speed-value'),
        yaw: r && r.querySelector('.yaw-value'),
        state: r && r.querySelector('.state')
      };
    });
    if (scrubber) scrubber.max = ev.t_end_s;
    draw();
  }
  function frame(now) {
    if (!playing) return;
    if (last !== null) t = Math.min(ev.t_end_s, t + (now - last) / 1000 * rate);
    last = now;
    draw();
    if (t >= ev.t_end_s) { playing = false; return; }
    requestAnimationFrame(frame);
  }
  if (scrubber) {
    document.getElementById('play').addEventListener('click', function () {
      if (playing || !ev || vehicles.length === 0) return;
      if (t >= ev.t_end_s) t = 0;
      playing = true;
      last = null;
      requestAnimationFrame(frame);
    });
    document.getElementById('pause').addEventListener('click', function () { playing = false; });
    scrubber.addEventListener('input', function () { playing = false; t = Number(scrubber.value); draw(); });
    document.querySelectorAll('.speed').forEach(function (b) {
      b.addEventListener('click', function () {
        rate = Number(b.dataset.rate);
        document.querySelectorAll('.speed').forEach(function (o) { o.setAttribute('aria-pressed', o === b ? 'true' : 'false'); });
      });
    });
  }
  document.querySelectorAll('input[name="event"]').forEach(function (r) {
    r.addEventListener('change', function () { if (r.checked) select(r.value); });
  });
  var checked = document.querySelector('input[name="event"]:checked');
  select(checked ? checked.value : holder.querySelector('.plan-event').dataset.event);
})();
)JS";

}  // namespace

FitCase fit_case(optimizer::FitProblem problem, optimizer::FitResult result) {
  FitCase f{std::move(problem), std::move(result), std::make_unique<scenario::Scenario>(), std::nullopt, {}};
  sim::EventResult event;
  if (optimizer::evaluate(f.problem, f.result.x_best, f.scenario.get(), &event).ok) {
    f.cross_check = fit_cross_check(*f.scenario, event);
    f.event = std::move(event);
  } else {
    f.scenario.reset();
  }
  return f;
}

HtmlReportDef html_report_defaults() {
  HtmlReportDef def{plan_view_defaults(), histogram_svg_defaults()};
  def.plan_view.playback_layer = true;
  def.plan_view.font_px = 22.0;
  return def;
}

std::string html_report(const CaseResults& c, const Provenance& p, DisplaySystem display, const HtmlReportDef& def) {
  const scenario::Scenario& s = *c.scenario;
  const Display d{display};
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                     // Nothing may be fetched: the page is the whole report.
                     "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
                     "script-src 'unsafe-inline'; img-src data:\">\n"
                     "<meta name=\"generator\" content=\"crashfit " + xml_escape(p.version) + "\">\n"
                     "<title>" + xml_escape(s.name) + ": crashfit case report</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  page += "<header><h1>" + xml_escape(s.name) + "</h1><p>crashfit case report, version " + xml_escape(p.version) + ". Display units: " +
          (display == DisplaySystem::US ? "US customary (mph, ft, lbf, deg)" : "SI (km/h, m, kg, deg)") + ".</p>\n"
          "<nav><a href=\"#summary\">Summary</a><a href=\"#plan\">Plan view</a><a href=\"#correction\">EDR correction</a>"
          "<a href=\"#impact\">Impact</a><a href=\"#rest\">Rest</a>" +
          std::string(c.monte_carlo ? "<a href=\"#monte-carlo\">Monte Carlo</a>" : "") +
          std::string(c.fit ? "<a href=\"#fit\">Fit</a>" : "") +
          std::string(c.fit && c.posterior ? "<a href=\"#posterior\">Posterior</a>" : "") + std::string(c.maps ? "<a href=\"#maps\">EDR maps</a>" : "") +
          "<a href=\"#provenance\">Provenance</a></nav></header>\n<main>\n";
  page += summary_section(c, d);
  page += plan_section(c, d, def);
  page += correction_section(c, d);
  page += impact_section(c, d);
  page += rest_section(c, d);
  if (c.monte_carlo) page += monte_carlo_section(*c.monte_carlo, d, def, p.version);
  if (c.fit) page += fit_section(*c.fit, d, p.version);
  if (c.fit && c.posterior) page += posterior_section(c.fit->problem, *c.posterior, d);
  if (c.maps) page += maps_section(c, *c.maps, d);
  page += provenance_section(c, p);
  page += "</main>\n<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace crashfit::report

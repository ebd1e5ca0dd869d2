#include "html_parts.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "markup.h"
#include "report/plan_view.h"
#include "vehicle/outline.h"

namespace crashfit::report::html {

namespace {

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

// The style of a box that shows an SVG with width and height attributes: as wide as the page
// allows and at most `vh` of the window's height, with the SVG's aspect ratio (no empty bands).
std::string window_fit_style(const std::string& svg, double vh) {
  const auto [w, h] = svg_size(svg);
  if (!(w > 0.0 && h > 0.0)) return "";
  char style[160];
  std::snprintf(style, sizeof style, " style=\"width: min(100%%, calc(%.0fvh * %.4f)); aspect-ratio: %.2f / %.2f\"", vh, w / h, w, h);
  return style;
}

}  // namespace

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

}  // namespace crashfit::report::html

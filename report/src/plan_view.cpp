#include "report/plan_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "markup.h"
#include "report/table.h"
#include "svg.h"
#include "sim/fixed_object.h"
#include "vehicle/outline.h"

namespace crashfit::report {

namespace {

using sim::Vec2;

// Colours of vehicle 1 and vehicle 2, distinguishable for the common colour-vision deficiencies
// (Okabe & Ito's palette).
constexpr const char* kColour[] = {"#0072B2", "#D55E00"};

struct Frame {
  double min_x, min_y, scale, top;  // scale in px per m; top: px above the drawing for the titles
  double px(double x) const { return (x - min_x) * scale; }
  double py(double y) const { return top + (y - min_y) * scale; }
};

std::string num(double v) { return svg_number(v, 2); }

// For the playback layer's scale: enough digits that the script's placement agrees with the
// drawing's to far below a pixel.
std::string precise(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string polygon(const Frame& f, const std::vector<Vec2>& pts, const std::string& attrs) {
  std::string d;
  for (const Vec2& p : pts) d += num(f.px(p.x())) + "," + num(f.py(p.y())) + " ";
  return "<polygon points=\"" + d + "\" " + attrs + "/>\n";
}


// A label drawn last, over the fills and the playback layer, with a white halo so that it reads on
// any colour.
std::string label(double x, double y, const std::string& colour, const std::string& text, const std::string& cls, double font_px) {
  return "<text class=\"" + cls + "\" x=\"" + num(x) + "\" y=\"" + num(y) + "\" fill=\"" + colour + "\" stroke=\"white\" stroke-width=\"" +
         num(font_px / 4.0) + "\" paint-order=\"stroke\">" + xml_escape(text) + "</text>\n";
}

// 1, 2 or 5 times a power of ten, about a fifth of `extent`.
double nice_length(double extent) {
  const double target = extent / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

}  // namespace

PlanViewDef plan_view_defaults() { return {1000.0, 0.25, false, 13.0}; }

const char* vehicle_colour(int k) { return kColour[k == 0 ? 0 : 1]; }

std::string plan_view_svg(const scenario::Scenario& s, const sim::EventResult& e, units::DisplaySystem display,
                          const PlanViewDef& def, const std::string& what) {
  // One vehicle after an impact with a fixed object, which is drawn as a grey body (a wall as a
  // strip 0.3 m deep behind its face between its two points).
  const int count = sim::vehicle_count(e.impact);
  const bool have_runs = static_cast<int>(e.vehicles.size()) == count;
  std::vector<vehicle::Outline> outlines;
  outlines.push_back(vehicle::vehicle_outline(*e.impact.vehicle_1));
  if (count == 2) outlines.push_back(vehicle::vehicle_outline(*e.impact.vehicle_2));
  std::vector<Vec2> object_W;
  if (e.impact.object != nullptr) object_W = sim::object_polygon_W(*e.impact.object, e.impact.input.state_1.r_W_m, 0.0, 0.3);
  const sim::BodyState* pre[] = {&e.impact.input.state_1, &e.impact.input.state_2};

  // Extent: everything drawn.
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  auto grow = [&](const Vec2& p) {
    lo_x = std::min(lo_x, p.x()), lo_y = std::min(lo_y, p.y()), hi_x = std::max(hi_x, p.x()), hi_y = std::max(hi_y, p.y());
  };
  for (const Vec2& p : object_W) grow(p);
  for (int k = 0; k < count; ++k) {
    for (const Vec2& p : vehicle::place(outlines[static_cast<std::size_t>(k)], pre[k]->r_W_m, pre[k]->heading_rad)) grow(p);
    if (have_runs) {
      const auto& t = e.vehicles[static_cast<std::size_t>(k)].trajectory;
      for (const auto& smp : t.path) grow(smp.r_W_m);
      for (const Vec2& p : vehicle::place(outlines[static_cast<std::size_t>(k)], t.end.r_W_m, t.end.heading_rad)) grow(p);
      if (const auto* r = e.vehicles[static_cast<std::size_t>(k)].rest_evidence) {
        if (r->position_W_m) grow(*r->position_W_m);
        if (r->cg_displacement_m && !r->position_W_m) {
          grow(pre[k]->r_W_m + Vec2(*r->cg_displacement_m, *r->cg_displacement_m));
          grow(pre[k]->r_W_m - Vec2(*r->cg_displacement_m, *r->cg_displacement_m));
        }
      }
    }
  }
  const double margin = 0.08 * std::max(hi_x - lo_x, hi_y - lo_y) + 1.0;
  lo_x -= margin, lo_y -= margin, hi_x += margin, hi_y += margin;
  // The caption, folded to the width: sans-serif averages under 0.54 of its size a character.
  const double fs = def.font_px, title_fs = def.font_px * 16.0 / 13.0;
  const auto chars = static_cast<std::size_t>(std::max(40.0, (def.width_px - 20.0) / (0.54 * fs)));
  std::vector<std::string> caption = wrap_words(
      "Plan view seen from above, to scale: X to the right, Y down the page; a positive yaw turns clockwise.", chars);
  for (const auto& line : wrap_words("Light: at impact; outlines every " + fixed(def.outline_interval_s, 2) +
                                   " s; dark: at rest; dashed: the documented rest (a circle: CG distance only); arrows: the "
                                   "impulse on each vehicle (PDOF)." +
                                   std::string(def.playback_layer ? " Playback: the outline with a black edge, shown once it starts." : ""),
                               chars)) {
    caption.push_back(line);
  }
  const std::vector<std::string> title = wrap_words(s.name + ": " + what, static_cast<std::size_t>(chars * 13 / 16));
  const double header_px = 0.9 * fs + 1.5 * title_fs * static_cast<double>(title.size()) +
                           1.4 * fs * static_cast<double>(caption.size()) + 0.3 * fs;
  const Frame f{lo_x, lo_y, def.width_px / (hi_x - lo_x), header_px};
  const double height_px = f.py(hi_y) + 40.0;

  std::string svg = svg_open(num(def.width_px), num(height_px), num(fs), "0 0 " + num(def.width_px) + " " + num(height_px));
  double y_text = 0.0;
  for (const auto& line : title) {
    y_text += 1.5 * title_fs;
    svg += "<text class=\"caption\" x=\"10\" y=\"" + num(y_text) + "\" font-size=\"" + num(title_fs) + "\">" + xml_escape(line) + "</text>\n";
  }
  y_text += 0.15 * fs;
  for (const auto& line : caption) {
    y_text += 1.4 * fs;
    svg += "<text class=\"caption\" x=\"10\" y=\"" + num(y_text) + "\" fill=\"#444\">" + xml_escape(line) + "</text>\n";
  }
  std::string labels;  // drawn last, on top of everything

  if (s.road) {
    for (const auto& z : s.road->zones) {
      svg += polygon(f, z.polygon_W_m, "fill=\"#d9f0d3\" stroke=\"#7fbf7b\"");
      labels += label(f.px(z.polygon_W_m[0].x()), f.py(z.polygon_W_m[0].y()) - 4, "#1b7837", z.name + " (μ " + fixed(z.friction, 2) + ")",
                      "label", fs);
    }
    for (const auto& o : s.road->obstacles) svg += polygon(f, o.polygon_W_m, "fill=\"#999\" stroke=\"#333\"");
  }

  if (!object_W.empty()) {
    svg += polygon(f, object_W, "class=\"fixed-object\" fill=\"#999\" stroke=\"#333\" stroke-width=\"2\"");
    labels += label(f.px(object_W[0].x()) + 4, f.py(object_W[0].y()) - 4, "#333", e.impact.object->name + " (fixed)", "label", fs);
  }
  for (int k = 0; k < count; ++k) {
    const auto& outline = outlines[static_cast<std::size_t>(k)];
    const std::string colour = kColour[k];
    const auto* v = k == 0 ? e.impact.vehicle_1 : e.impact.vehicle_2;
    svg += "<g class=\"vehicle\" data-id=\"" + xml_escape(v->id) + "\">\n";
    svg += polygon(f, vehicle::place(outline, pre[k]->r_W_m, pre[k]->heading_rad),
                   "class=\"at-impact\" fill=\"" + colour + "\" fill-opacity=\"0.25\" stroke=\"" + colour + "\" stroke-width=\"2\"");
    if (have_runs) {
      const auto& run = e.vehicles[static_cast<std::size_t>(k)];
      const auto& t = run.trajectory;
      std::string pts;
      for (const auto& smp : t.path) pts += num(f.px(smp.r_W_m.x())) + "," + num(f.py(smp.r_W_m.y())) + " ";
      svg += "<polyline class=\"cg-path\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
      const double dt = run.model.def.output_interval_s;
      const auto every = static_cast<std::size_t>(std::max(1.0, std::round(def.outline_interval_s / dt)));
      for (std::size_t i = every; i < t.path.size(); i += every) {
        svg += polygon(f, vehicle::place(outline, t.path[i].r_W_m, t.path[i].heading_rad),
                       "fill=\"none\" stroke=\"" + colour + "\" stroke-opacity=\"0.35\"");
      }
      svg += polygon(f, vehicle::place(outline, t.end.r_W_m, t.end.heading_rad),
                     "class=\"at-rest\" fill=\"" + colour + "\" fill-opacity=\"0.5\" stroke=\"" + colour + "\" stroke-width=\"2.5\"");
      // The documented rest: a ghost outline for a full pose; for a partial pose (distance and
      // rotation only) the circle of positions at the documented CG displacement.
      if (const auto* r = run.rest_evidence) {
        if (r->position_W_m && r->heading_rad) {
          svg += polygon(f, vehicle::place(outline, *r->position_W_m, *r->heading_rad),
                         "class=\"evidence-rest\" fill=\"none\" stroke=\"" + colour + "\" stroke-dasharray=\"6,4\" stroke-width=\"2\"");
        } else if (r->cg_displacement_m) {
          svg += "<circle class=\"evidence-rest\" cx=\"" + num(f.px(pre[k]->r_W_m.x())) + "\" cy=\"" + num(f.py(pre[k]->r_W_m.y())) +
                 "\" r=\"" + num(*r->cg_displacement_m * f.scale) + "\" fill=\"none\" stroke=\"" + colour +
                 "\" stroke-dasharray=\"6,4\"/>\n";
        }
      }
      labels += label(f.px(t.end.r_W_m.x()) + 8, f.py(t.end.r_W_m.y()) - 8, colour, v->id + " at rest", "label", fs);
    }
    svg += "</g>\n";
  }
  // The impact point and the direction of the impulse on each vehicle (its PDOF, CONVENTIONS.md):
  // +P on vehicle 1, −P on vehicle 2 (Newton's third law), each drawn in its vehicle's colour a
  // third of vehicle 1's length long whatever its size.
  const Vec2 p = e.impact.input.contact.p_W_m;
  if (e.impact.result.status == sim::ImpactStatus::Ok && e.impact.result.impulse_W_ns.norm() > 0) {
    for (int k = 0; k < count; ++k) {
      const Vec2 dir = (k == 0 ? 1.0 : -1.0) * e.impact.result.impulse_W_ns.normalized();
      const Vec2 tip = p + dir * e.impact.vehicle_1->length_m / 3.0;
      const std::string colour = kColour[k];
      svg += "<line class=\"pdof\" x1=\"" + num(f.px(p.x())) + "\" y1=\"" + num(f.py(p.y())) + "\" x2=\"" + num(f.px(tip.x())) +
             "\" y2=\"" + num(f.py(tip.y())) + "\" stroke=\"" + colour + "\" stroke-width=\"2\"/>\n";
      const Vec2 back = -dir * 0.35, side(-back.y() * 0.5, back.x() * 0.5);
      svg += polygon(f, {tip, tip + back + side, tip + back - side}, "fill=\"" + colour + "\"");
      labels += label(f.px(tip.x()) + 6, f.py(tip.y()) + 4, colour, "PDOF of " + (k == 0 ? e.impact.vehicle_1 : e.impact.vehicle_2)->id,
                      "label", fs);
    }
  }

  // The impact point over the arrows that start at it.
  svg += "<circle class=\"impact-point\" cx=\"" + num(f.px(p.x())) + "\" cy=\"" + num(f.py(p.y())) + "\" r=\"4\" fill=\"black\"/>\n";

  // The playback layer, over the drawing and under the labels: each vehicle at its impact pose,
  // hidden until the page's script moves it (at t = 0 it would cover the outlines at impact and the
  // impact point that it coincides with).
  if (def.playback_layer) {
    svg += "<g class=\"playback\" data-origin-x-m=\"" + precise(f.min_x) + "\" data-origin-y-m=\"" +
           precise(f.min_y) + "\" data-px-per-m=\"" + precise(f.scale) + "\" data-top-px=\"" +
           precise(f.top) + "\">\n";
    for (int k = 0; k < count; ++k) {
      const std::string colour = kColour[k];
      const auto* v = k == 0 ? e.impact.vehicle_1 : e.impact.vehicle_2;
      svg += polygon(f, vehicle::place(outlines[static_cast<std::size_t>(k)], pre[k]->r_W_m, pre[k]->heading_rad),
                     "class=\"playback-vehicle\" data-id=\"" + xml_escape(v->id) + "\" fill=\"" + colour +
                         "\" fill-opacity=\"0.7\" stroke=\"black\" stroke-width=\"1.5\" visibility=\"hidden\"");
    }
    svg += "</g>\n";
  }

  svg += "<g class=\"labels\">\n" + labels + "</g>\n";

  // Scale bar in display units, and the axes marker.
  const bool us = display == units::DisplaySystem::US;
  const double unit_m = us ? units::to_si(1.0, "ft") : 1.0;
  const double bar_units = nice_length((hi_x - lo_x) / unit_m);
  const double bar_px = bar_units * unit_m * f.scale;
  const double y0 = height_px - 20;
  svg += "<line x1=\"20\" y1=\"" + num(y0) + "\" x2=\"" + num(20 + bar_px) + "\" y2=\"" + num(y0) +
         "\" stroke=\"black\" stroke-width=\"3\"/>\n";
  svg += "<text x=\"" + num(24 + bar_px) + "\" y=\"" + num(y0 + 4) + "\">" + fixed(bar_units, 0) + (us ? " ft" : " m") + "</text>\n";
  const double ax = def.width_px - 70;
  svg += "<line x1=\"" + num(ax) + "\" y1=\"" + num(y0 - 40) + "\" x2=\"" + num(ax + 40) + "\" y2=\"" + num(y0 - 40) +
         "\" stroke=\"black\"/><text x=\"" + num(ax + 44) + "\" y=\"" + num(y0 - 36) + "\">X</text>\n";
  svg += "<line x1=\"" + num(ax) + "\" y1=\"" + num(y0 - 40) + "\" x2=\"" + num(ax) + "\" y2=\"" + num(y0) +
         "\" stroke=\"black\"/><text x=\"" + num(ax - 4) + "\" y=\"" + num(y0 + 14) + "\">Y</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace crashfit::report

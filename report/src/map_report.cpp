#include "report/map_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "markup.h"
#include "provenance.h"
#include "report/table.h"
#include "svg.h"
#include "scenario/names.h"
#include "vehicle/outline.h"

namespace crashfit::report {
namespace {

using edr::Vec2;
using units::Dimension;

std::string num(double v) { return svg_number(v, 1); }

// Viridis (van der Walt & Smith, matplotlib's default colour map: perceptually uniform and
// readable with the common colour-vision deficiencies), sampled at 0, 0.25, 0.5, 0.75, 1.
std::string viridis(double t) {
  static constexpr std::array<std::array<double, 3>, 5> k = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(static_cast<int>(t), 3);
  const double u = t - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround(k[i][0] + u * (k[i + 1][0] - k[i][0]))),
                static_cast<int>(std::lround(k[i][1] + u * (k[i + 1][1] - k[i][1]))),
                static_cast<int>(std::lround(k[i][2] + u * (k[i + 1][2] - k[i][2]))));
  return buf;
}

// 1, 2 or 5 times a power of ten, at or above v (> 0).
double nice_ceiling(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

// Where the R0 line crosses the centre line y = 0 (x in B), when it is not parallel to it.
std::optional<double> centre_line_crossing(const edr::R0Line& l) {
  if (std::abs(l.direction.y()) < 1e-12) return std::nullopt;
  return l.point_m.x() - l.point_m.y() * l.direction.x() / l.direction.y();
}

// The part of the line p + u·d inside the box [lo, hi] (Liang–Barsky clipping), if any.
std::optional<std::array<Vec2, 2>> clip(const Vec2& p, const Vec2& d, const Vec2& lo, const Vec2& hi) {
  double u0 = -1e9, u1 = 1e9;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (p[k] < lo[k] || p[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    u0 = std::max(u0, a);
    u1 = std::min(u1, b);
  }
  if (u0 > u1) return std::nullopt;
  return std::array<Vec2, 2>{p + u0 * d, p + u1 * d};
}

const char* degradation_name(edr::MapDegradation d) {
  switch (d) {
    case edr::MapDegradation::None: return "none";
    case edr::MapDegradation::UpperCorridor: return "upper_corridor";
    case edr::MapDegradation::UpperCorridorLongitudinal: return "upper_corridor_longitudinal";
  }
  return "none";
}

// The value a panel shows at a cell: |Δv_CG,Est| component k, or |Δv_A,true| component k for
// Figure 28. nullopt where there is no estimate.
std::optional<double> panel_value(const edr::MapFigure& f, const edr::MapCell& c, int k) {
  if (f.shows_readings) return std::abs(c.reading_true_mps[k]);
  if (!c.defined) return std::nullopt;
  return std::abs(c.dv_cg_est_mps[k]);
}

}  // namespace

MapViewDef map_view_defaults() { return {}; }

std::string map_svg(const scenario::Scenario& s, const edr::MapTruth& truth, const edr::MapFigure& f,
                    units::DisplaySystem display, const MapViewDef& def) {
  const edr::PositionMap& m = f.map;
  const edr::MapGrid& g = m.grid;
  const std::string su(units::display_unit(Dimension::Speed, display));
  const std::string lu(units::display_unit(Dimension::Length, display));
  const double h = 0.5 * g.step_m;
  const Vec2 lo(g.x0_m - h, g.y0_m - h);
  const Vec2 hi(g.x0_m + (g.nx - 1) * g.step_m + h, g.y0_m + (g.ny - 1) * g.step_m + h);
  const double scale = def.map_width_px / (hi.x() - lo.x());  // px per m
  const double map_h = (hi.y() - lo.y()) * scale;
  const double left = 70.0, top = 70.0, gap = 90.0, bar_x = left + def.map_width_px + 40.0;
  const double width = bar_x + 230.0, height = top + 2.0 * map_h + gap + 170.0;
  // The scale's top, a round number in the display unit.
  const double v_max = nice_ceiling(units::from_si(def.scale_factor * m.input.dv_cg_true_mps.norm(), su));
  const double v_max_si = units::to_si(v_max, su);

  std::string o;
  o += svg_open(num(width), num(height), "13");
  o += "<text x=\"" + num(left) + "\" y=\"24\" font-size=\"16\" font-weight=\"bold\">" + xml_escape(f.title) + "</text>\n";
  o += "<text x=\"" + num(left) + "\" y=\"44\">" + xml_escape(s.name) + ", " + xml_escape(truth.vehicle->name) + ": true Δv at the CG (" +
       fixed(units::from_si(m.input.dv_cg_true_mps.x(), su), 2) + ", " + fixed(units::from_si(m.input.dv_cg_true_mps.y(), su), 2) +
       ") " + su + (f.id.rfind("fig32", 0) == 0 ? "" : " from accelerometer \"" + xml_escape(truth.accelerometer->id) + "\"") +
       "; corridor threshold " + fixed(units::from_si(m.input.corridor.threshold_mps, "kph"), 1) + " kph, offset " +
       fixed(units::from_si(m.input.corridor.offset_mps, "kph"), 1) + " kph</text>\n";

  const vehicle::Outline outline = vehicle::vehicle_outline(*truth.vehicle);
  for (int k = 0; k < 2; ++k) {
    const double y_top = top + k * (map_h + gap);
    const auto px = [&](double x) { return left + (x - lo.x()) * scale; };
    const auto py = [&](double y) { return y_top + (y - lo.y()) * scale; };
    const std::string what = f.shows_readings ? std::string(k == 0 ? "|Δv_A,x| (true reading)" : "|Δv_A,y| (true reading)")
                                              : std::string(k == 0 ? "|Δv_x| estimated at the CG" : "|Δv_y| estimated at the CG");
    o += "<text x=\"" + num(left) + "\" y=\"" + num(y_top - 8) + "\" font-weight=\"bold\">" + what + " (" + su + ")</text>\n";
    o += "<g shape-rendering=\"crispEdges\">\n";
    // Cells, merged along each row where the colour band is the same.
    for (int j = 0; j < g.ny; ++j) {
      int i = 0;
      while (i < g.nx) {
        const auto v = panel_value(f, m.cells[j * g.nx + i], k);
        const int band = v ? std::min(def.colour_bands - 1, static_cast<int>(*v / v_max_si * def.colour_bands)) : -1;
        int i_end = i + 1;
        while (i_end < g.nx) {
          const auto w = panel_value(f, m.cells[j * g.nx + i_end], k);
          const int b = w ? std::min(def.colour_bands - 1, static_cast<int>(*w / v_max_si * def.colour_bands)) : -1;
          if (b != band) break;
          ++i_end;
        }
        const std::string fill = band < 0 ? "#bbbbbb" : viridis((band + 0.5) / def.colour_bands);
        const Vec2 p = g.position(i, j);
        o += "<rect x=\"" + num(px(p.x() - h)) + "\" y=\"" + num(py(p.y() - h)) + "\" width=\"" +
             num((i_end - i) * g.step_m * scale + 0.5) + "\" height=\"" + num(g.step_m * scale + 0.5) + "\" fill=\"" + fill + "\"/>\n";
        i = i_end;
      }
    }
    o += "</g>\n";
    // Zero corridors: the Δv_A,x corridor is a band in y, the Δv_A,y corridor a band in x. Figure 28
    // highlights the one of each panel's component, as the paper does in yellow.
    if (m.zero) {
      const auto& z = *m.zero;
      const double xa = std::clamp(z.x_lo_m, lo.x(), hi.x()), xb = std::clamp(z.x_hi_m, lo.x(), hi.x());
      const double ya = std::clamp(z.y_lo_m, lo.y(), hi.y()), yb = std::clamp(z.y_hi_m, lo.y(), hi.y());
      if (f.shows_readings) {
        if (k == 0 && yb > ya)
          o += "<rect x=\"" + num(px(lo.x())) + "\" y=\"" + num(py(ya)) + "\" width=\"" + num(def.map_width_px) + "\" height=\"" +
               num((yb - ya) * scale) + "\" fill=\"yellow\" fill-opacity=\"0.55\"/>\n";
        if (k == 1 && xb > xa)
          o += "<rect x=\"" + num(px(xa)) + "\" y=\"" + num(py(lo.y())) + "\" width=\"" + num((xb - xa) * scale) + "\" height=\"" +
               num(map_h) + "\" fill=\"yellow\" fill-opacity=\"0.55\"/>\n";
      }
      const std::string dash = " stroke=\"#ffb000\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\"/>\n";
      for (double x : {z.x_lo_m, z.x_hi_m})
        if (x > lo.x() && x < hi.x())
          o += "<line x1=\"" + num(px(x)) + "\" y1=\"" + num(py(lo.y())) + "\" x2=\"" + num(px(x)) + "\" y2=\"" + num(py(hi.y())) + "\"" + dash;
      for (double y : {z.y_lo_m, z.y_hi_m})
        if (y > lo.y() && y < hi.y())
          o += "<line x1=\"" + num(px(lo.x())) + "\" y1=\"" + num(py(y)) + "\" x2=\"" + num(px(hi.x())) + "\" y2=\"" + num(py(y)) + "\"" + dash;
      o += "<rect x=\"" + num(px(z.x_lo_m)) + "\" y=\"" + num(py(z.y_lo_m)) + "\" width=\"" + num(z.box_side_m * scale) +
           "\" height=\"" + num(z.box_side_m * scale) + "\" fill=\"none\" stroke=\"white\" stroke-width=\"2.5\"/>\n";
    }
    // Outline, CG, R0 line and point, impulse centroid and direction.
    std::string pts;
    for (const Vec2& v : outline.vertices_B_m) pts += num(px(v.x())) + "," + num(py(v.y())) + " ";
    o += "<polygon points=\"" + pts + "\" fill=\"none\" stroke=\"black\" stroke-width=\"2\"/>\n";
    o += "<circle cx=\"" + num(px(0)) + "\" cy=\"" + num(py(0)) + "\" r=\"4\" fill=\"black\"/>\n";
    o += "<text x=\"" + num(px(0) + 6) + "\" y=\"" + num(py(0) - 6) + "\">CG</text>\n";
    if (m.r0_line) {
      if (const auto seg = clip(m.r0_line->point_m, m.r0_line->direction, lo, hi)) {
        o += "<line x1=\"" + num(px((*seg)[0].x())) + "\" y1=\"" + num(py((*seg)[0].y())) + "\" x2=\"" + num(px((*seg)[1].x())) +
             "\" y2=\"" + num(py((*seg)[1].y())) + "\" stroke=\"#ff2020\" stroke-width=\"2.5\"/>\n";
      }
    }
    if (m.r0_point_m && m.r0_point_m->x() > lo.x() && m.r0_point_m->x() < hi.x() && m.r0_point_m->y() > lo.y() &&
        m.r0_point_m->y() < hi.y()) {
      o += "<circle cx=\"" + num(px(m.r0_point_m->x())) + "\" cy=\"" + num(py(m.r0_point_m->y())) +
           "\" r=\"6\" fill=\"#ff2020\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
    }
    const Vec2 ic = m.input.r_P_m;
    o += "<path d=\"M" + num(px(ic.x()) - 7) + "," + num(py(ic.y()) - 7) + " l14,14 m0,-14 l-14,14\" stroke=\"white\" stroke-width=\"3\"/>\n";
    const double n = m.input.dv_cg_true_mps.norm();
    if (n > 0.0) {
      const Vec2 d = m.input.dv_cg_true_mps / n;
      const Vec2 tip = ic + 0.6 * d;  // 0.6 m: long enough to read the direction at this scale
      const Vec2 side(-d.y(), d.x());
      const Vec2 b1 = tip - 0.12 * d + 0.05 * side, b2 = tip - 0.12 * d - 0.05 * side;
      o += "<line x1=\"" + num(px(ic.x())) + "\" y1=\"" + num(py(ic.y())) + "\" x2=\"" + num(px(tip.x())) + "\" y2=\"" +
           num(py(tip.y())) + "\" stroke=\"white\" stroke-width=\"3\"/>\n";
      o += "<polygon points=\"" + num(px(tip.x())) + "," + num(py(tip.y())) + " " + num(px(b1.x())) + "," + num(py(b1.y())) + " " +
           num(px(b2.x())) + "," + num(py(b2.y())) + "\" fill=\"white\"/>\n";
    }
    o += "<text x=\"" + num(px(ic.x()) + 8) + "\" y=\"" + num(py(ic.y()) - 8) + "\" fill=\"white\">IC</text>\n";
    // Axes: ticks every foot (US) or half metre (SI), labels in the display length unit.
    const double tick = display == units::DisplaySystem::US ? units::to_si(1.0, "ft") : 0.5;
    o += "<rect x=\"" + num(left) + "\" y=\"" + num(y_top) + "\" width=\"" + num(def.map_width_px) + "\" height=\"" + num(map_h) +
         "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double x = std::ceil(lo.x() / tick) * tick; x <= hi.x(); x += tick) {
      o += "<line x1=\"" + num(px(x)) + "\" y1=\"" + num(y_top + map_h) + "\" x2=\"" + num(px(x)) + "\" y2=\"" + num(y_top + map_h + 5) +
           "\" stroke=\"#444\"/>\n<text x=\"" + num(px(x)) + "\" y=\"" + num(y_top + map_h + 18) + "\" text-anchor=\"middle\">" +
           fixed(units::from_si(x, lu), 1) + "</text>\n";
    }
    for (double y = std::ceil(lo.y() / tick) * tick; y <= hi.y(); y += tick) {
      o += "<line x1=\"" + num(left - 5) + "\" y1=\"" + num(py(y)) + "\" x2=\"" + num(left) + "\" y2=\"" + num(py(y)) +
           "\" stroke=\"#444\"/>\n<text x=\"" + num(left - 8) + "\" y=\"" + num(py(y) + 4) + "\" text-anchor=\"end\">" +
           fixed(units::from_si(y, lu), 1) + "</text>\n";
    }
    o += "<text x=\"" + num(left + def.map_width_px / 2) + "\" y=\"" + num(y_top + map_h + 36) +
         "\" text-anchor=\"middle\">x (" + lu + "), forward →   ·   y (" + lu + "), towards the right side, down the page</text>\n";
  }
  // Colour scale.
  const double bar_h = 2.0 * map_h + gap, band_h = bar_h / def.colour_bands;
  for (int b = 0; b < def.colour_bands; ++b) {
    o += "<rect x=\"" + num(bar_x) + "\" y=\"" + num(top + bar_h - (b + 1) * band_h) + "\" width=\"24\" height=\"" + num(band_h + 0.5) +
         "\" fill=\"" + viridis((b + 0.5) / def.colour_bands) + "\"/>\n";
  }
  for (int b = 0; b <= def.colour_bands; b += 4) {
    const double y = top + bar_h - b * band_h;
    o += "<text x=\"" + num(bar_x + 30) + "\" y=\"" + num(y + 4) + "\">" + fixed(v_max * b / def.colour_bands, 1) +
         (b == def.colour_bands ? " or more" : "") + "</text>\n";
  }
  o += "<text x=\"" + num(bar_x) + "\" y=\"" + num(top - 8) + "\">" + su + "</text>\n";
  o += "<rect x=\"" + num(bar_x) + "\" y=\"" + num(top + bar_h + 10) + "\" width=\"24\" height=\"12\" fill=\"#bbbbbb\"/>\n";
  o += "<text x=\"" + num(bar_x + 30) + "\" y=\"" + num(top + bar_h + 21) + "\">no estimate (|R| ≈ 0)</text>\n";
  // Legend and orientation note.
  const double ly = top + bar_h + 50;
  o += "<text x=\"" + num(left) + "\" y=\"" + num(ly) +
       "\">Red line: R0 line (|R| = 0, eqs. 106-107); red dot: R0 point (eqs. 113-117); IC and arrow: impulse centroid and "
       "direction of the impulse on the vehicle;</text>\n";
  o += "<text x=\"" + num(left) + "\" y=\"" + num(ly + 20) +
       "\">orange dashed: the zero corridors (a reading component below the threshold); white square: the zero box (side "
       "2·Δv_threshold/|Δω|).</text>\n";
  o += "<text x=\"" + num(left) + "\" y=\"" + num(ly + 40) +
       "\">Seen from above: x (forward) to the right, y (the vehicle's right side) down the page, a positive yaw turns clockwise.</text>\n";
  o += "<text x=\"" + num(left) + "\" y=\"" + num(ly + 60) +
       "\">The paper's Figures 27-32 are drawn seen from below the vehicle: they are mirrored top-to-bottom relative to this picture.</text>\n";
  o += "</svg>\n";
  return o;
}

std::string map_table(const scenario::Scenario& s, const edr::MapTruth& truth, const std::vector<edr::MapFigure>& figs,
                      units::DisplaySystem display) {
  const std::string su(units::display_unit(Dimension::Speed, display));
  const std::string lu(units::display_unit(Dimension::Length, display));
  const std::string fine = display == units::DisplaySystem::US ? "in" : "cm";
  const auto sp = [&](double v) { return fixed(units::from_si(v, su), 2); };
  const auto len = [&](double v) { return fixed(units::from_si(v, lu), 2); };
  std::string o = s.name + ": EDR position maps (the paper's Figures 27-32) for " + truth.vehicle->name + "\n";
  o += "  true Δv at the CG: (" + sp(truth.accelerometer->dv_mps.x()) + ", " + sp(truth.accelerometer->dv_mps.y()) + ") " + su +
       ", accelerometer \"" + truth.accelerometer->id + "\" (" +
       std::string(scenario::name(truth.accelerometer->frame)) + ")\n";
  o += "  impulse centroid (" + len(truth.r_P_m.x()) + ", " + len(truth.r_P_m.y()) + ") " + lu + ", k² = " +
       fixed(units::from_si(units::from_si(truth.k_sq_m2, lu), lu), 2) + " " + lu + "²\n";  // m² to lu²: once per length
  if (!figs.empty() && figs.front().map.r0_line) {
    if (const auto x = centre_line_crossing(*figs.front().map.r0_line)) {
      o += "  R0 line crosses the centre line at x = " + len(*x) + " " + lu + ", " +
           fixed(units::from_si(truth.vehicle->cg_to_front_axle_m - *x, fine), 1) + " " + fine + " behind the front axle\n";
    }
  }
  o += "\n";
  Table t;
  t.header = {"figure", "true Δv_x (" + su + ")", "true Δv_y (" + su + ")", "Δω (deg/s)", "R0 point (" + lu + ")",
              "zero box side (" + fine + ")", "box x (" + lu + ")", "box y (" + lu + ")"};
  t.right_align = {false, true, true, true, true, true, true, true};
  for (const auto& f : figs) {
    const auto& m = f.map;
    std::vector<std::string> row = {f.id, sp(m.input.dv_cg_true_mps.x()), sp(m.input.dv_cg_true_mps.y())};
    if (m.zero) {
      row.push_back(fixed(units::from_si(m.zero->domega_radps, "deg/s"), 1));
      row.push_back(m.r0_point_m ? "(" + len(m.r0_point_m->x()) + ", " + len(m.r0_point_m->y()) + ")" : "-");
      row.push_back(fixed(units::from_si(m.zero->box_side_m, fine), 1));
      row.push_back(len(m.zero->x_lo_m) + " .. " + len(m.zero->x_hi_m));
      row.push_back(len(m.zero->y_lo_m) + " .. " + len(m.zero->y_hi_m));
    } else {
      row.insert(row.end(), {"0.0", "-", "-", "-", "-"});
    }
    t.rows.push_back(row);
  }
  o += render(t);
  o += "\n";
  for (const auto& f : figs) o += "  " + f.id + ": " + f.title + "\n";
  return o;
}

nlohmann::json map_json(const scenario::Scenario& s, const edr::MapTruth& truth, const std::vector<edr::MapFigure>& figs,
                        const edr::PositionMapDef& def, const std::string& version) {
  using nlohmann::json;
  json j = provenance_json(version, s.name, s.file);
  j["vehicle"] = {{"id", truth.vehicle->id},
                  {"k_sq_m2", truth.k_sq_m2},
                  {"impulse_centroid_m", json_vec(truth.r_P_m)},
                  {"cg_to_front_axle_m", truth.vehicle->cg_to_front_axle_m}};
  j["truth"] = {{"accelerometer", truth.accelerometer->id},
                {"frame", std::string(scenario::name(truth.accelerometer->frame))},
                {"dv_cg_mps", json_vec(truth.accelerometer->dv_mps)}};
  j["settings"] = {{"grid_step_m", def.grid_step_m}, {"singular_det_R", def.singular_det_R}};
  if (!figs.empty()) {
    const auto& g = figs.front().map.grid;
    json xs = json::array(), ys = json::array();
    for (int i = 0; i < g.nx; ++i) xs.push_back(g.position(i, 0).x());
    for (int k = 0; k < g.ny; ++k) ys.push_back(g.position(0, k).y());
    j["grid"] = {{"x_m", xs}, {"y_m", ys}, {"layout", "rows of constant y, values[row][column] at (x_m[column], y_m[row])"}};
  }
  json fj = json::array();
  for (const auto& f : figs) {
    const auto& m = f.map;
    json x{{"id", f.id},
           {"title", f.title},
           {"degradation", degradation_name(m.input.degradation)},
           {"corrections_added", m.input.add_corrections},
           {"dv_cg_true_mps", json_vec(m.input.dv_cg_true_mps)},
           {"corridor", {{"threshold_mps", m.input.corridor.threshold_mps}, {"offset_mps", m.input.corridor.offset_mps},
                         {"upper_fraction", m.input.corridor.upper_fraction}}}};
    if (m.r0_line) {
      x["r0_line"] = {{"point_m", json_vec(m.r0_line->point_m)}, {"direction", json_vec(m.r0_line->direction)}};
      if (const auto c = centre_line_crossing(*m.r0_line)) x["r0_line"]["centre_line_crossing_x_m"] = *c;
    }
    x["r0_point_m"] = m.r0_point_m ? json_vec(*m.r0_point_m) : json(nullptr);
    if (m.zero) {
      x["domega_radps"] = m.zero->domega_radps;
      x["zero_corridors"] = {{"dv_A_y_zero_x_range_m", {m.zero->x_lo_m, m.zero->x_hi_m}},
                             {"dv_A_x_zero_y_range_m", {m.zero->y_lo_m, m.zero->y_hi_m}}};
      x["zero_box"] = {{"centre_m", json_vec(m.zero->box_centre_m)}, {"side_m", m.zero->box_side_m}};
    }
    const auto rows = [&](auto value) {
      json out = json::array();
      for (int r = 0; r < m.grid.ny; ++r) {
        json row = json::array();
        for (int c = 0; c < m.grid.nx; ++c) row.push_back(value(m.cells[r * m.grid.nx + c]));
        out.push_back(row);
      }
      return out;
    };
    if (f.shows_readings) {
      x["reading_true_x_mps"] = rows([](const edr::MapCell& c) { return json(c.reading_true_mps.x()); });
      x["reading_true_y_mps"] = rows([](const edr::MapCell& c) { return json(c.reading_true_mps.y()); });
    } else {
      x["dv_cg_est_x_mps"] = rows([](const edr::MapCell& c) { return c.defined ? json(c.dv_cg_est_mps.x()) : json(nullptr); });
      x["dv_cg_est_y_mps"] = rows([](const edr::MapCell& c) { return c.defined ? json(c.dv_cg_est_mps.y()) : json(nullptr); });
    }
    fj.push_back(x);
  }
  j["figures"] = fj;
  return j;
}

}  // namespace crashfit::report

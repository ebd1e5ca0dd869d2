#include "report/pulse_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <vector>

#include "provenance.h"
#include "report/table.h"
#include "svg.h"

namespace crashfit::report {
namespace {

using edr::Vec2;
using units::Dimension;

std::string num(double v) { return svg_number(v, 1); }

// One panel: several series against time, with its own vertical range.
struct Series {
  std::string label;
  std::string colour;
  std::vector<double> y;
};

std::string panel(const std::vector<double>& t, const std::vector<Series>& series, const std::string& title, double x0, double y0,
                  double w, double h, const std::string& t_unit) {
  double lo = 0.0, hi = 0.0;
  for (const auto& s : series)
    for (double v : s.y) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (hi - lo <= 0.0) hi = lo + 1.0;
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double t0 = t.front(), t1 = t.back() > t.front() ? t.back() : t.front() + 1.0;
  const auto px = [&](double tt) { return x0 + (tt - t0) / (t1 - t0) * w; };
  const auto py = [&](double v) { return y0 + (hi - v) / (hi - lo) * h; };
  std::string o = "<rect x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
                  "\" fill=\"none\" stroke=\"#444\"/>\n";
  o += "<text x=\"" + num(x0) + "\" y=\"" + num(y0 - 8) + "\" font-weight=\"bold\">" + title + "</text>\n";
  o += "<line x1=\"" + num(x0) + "\" y1=\"" + num(py(0)) + "\" x2=\"" + num(x0 + w) + "\" y2=\"" + num(py(0)) + "\" stroke=\"#aaa\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4.0;
    o += "<text x=\"" + num(x0 - 6) + "\" y=\"" + num(py(v) + 4) + "\" text-anchor=\"end\">" + fixed(v, 2) + "</text>\n";
    const double tt = t0 + (t1 - t0) * k / 4.0;
    o += "<text x=\"" + num(px(tt)) + "\" y=\"" + num(y0 + h + 16) + "\" text-anchor=\"middle\">" + fixed(units::from_si(tt, t_unit), 1) + "</text>\n";
  }
  o += "<text x=\"" + num(x0 + w) + "\" y=\"" + num(y0 + h + 32) + "\" text-anchor=\"end\">t (" + t_unit + ")</text>\n";
  double lx = x0 + 10;
  for (const auto& s : series) {
    std::string d;
    const std::size_t stride = std::max<std::size_t>(1, s.y.size() / 2000);  // at most ~2000 points a curve
    for (std::size_t k = 0; k < s.y.size(); k += stride) d += (d.empty() ? "M" : " L") + num(px(t[k])) + "," + num(py(s.y[k]));
    d += " L" + num(px(t.back())) + "," + num(py(s.y.back()));
    o += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"1.8\"/>\n";
    o += "<text x=\"" + num(lx) + "\" y=\"" + num(y0 + 16) + "\" fill=\"" + s.colour + "\">" + s.label + "</text>\n";
    lx += 9.0 * static_cast<double>(s.label.size()) + 20.0;
  }
  return o;
}

}  // namespace

std::string pulse_table(const scenario::Scenario& s, const PulseContext& c, const edr::PulseAnalysis& a,
                        units::DisplaySystem display) {
  const std::string su(units::display_unit(Dimension::Speed, display));
  const std::string lu(units::display_unit(Dimension::Length, display));
  const auto sp = [&](double v) { return fixed(units::from_si(v, su), 2); };
  std::string o = s.name + ": crash pulse of EDR \"" + c.edr->id + "\" on " + c.vehicle->name + "\n";
  o += "  position (" + fixed(units::from_si(c.edr->r_BA_m.x(), lu), 2) + ", " + fixed(units::from_si(c.edr->r_BA_m.y(), lu), 2) +
       ") " + lu + "; module axes yawed " + fixed(units::from_si(c.mounting_yaw_rad, "deg"), 1) + " deg from the vehicle's" +
       (c.mounting_from_scenario ? " (scenario mounting_yaw)" : " (the scenario gives no mounting_yaw: module axes taken as the vehicle's)") +
       "\n";
  o += "  " + std::to_string(a.traces.t_s.size()) + " samples over " + fixed(units::from_si(a.duration_s, "ms"), 1) + " ms; " +
       (c.def.cfc_hz > 0.0 ? "SAE J211-1 CFC " + fixed(c.def.cfc_hz, 0) + " filter" : std::string("no filter")) + "\n";
  if (a.rotation_rad) {
    o += "  rotation during the record " + fixed(units::from_si(*a.rotation_rad, "deg"), 2) + " deg, Δω " +
         fixed(units::from_si(*a.domega_radps, "deg/s"), 1) + " deg/s\n";
  } else {
    o += "  no yaw_rate column: only the vehicle-frame Δv and the closed-form correction\n";
  }
  o += "\n";
  Table t;
  t.header = {"quantity", "Δv_x (" + su + ")", "Δv_y (" + su + ")", "equation"};
  t.right_align = {false, true, true, false};
  t.rows.push_back({"at the EDR, vehicle frame (local)", sp(a.dv_local_mps.x()), sp(a.dv_local_mps.y()), "∫ a_B dt"});
  if (a.dv_global_mps)
    t.rows.push_back({"at the EDR, earth frame (global)", sp(a.dv_global_mps->x()), sp(a.dv_global_mps->y()), "∫ Rot(ψ)·a_B dt"});
  if (a.dv_cg_continuous_mps)
    t.rows.push_back({"at the CG, continuous-time correction", sp(a.dv_cg_continuous_mps->x()), sp(a.dv_cg_continuous_mps->y()),
                      "eqs. 49-50"});
  if (a.dv_cg_instantaneous_mps)
    t.rows.push_back({"at the CG, instantaneous correction", sp(a.dv_cg_instantaneous_mps->x()),
                      sp(a.dv_cg_instantaneous_mps->y()), "eq. 55"});
  if (c.closed_form && c.closed_form->corrected) {
    const auto& k = *c.closed_form->corrected;
    t.rows.push_back({"at the CG, closed form from the local Δv", sp(k.dv_1_mps.x()), sp(k.dv_1_mps.y()), "eqs. 81-82"});
  }
  if (c.dv_cg_simulated_mps)
    t.rows.push_back({"at the CG, simulated (synthetic truth)", sp(c.dv_cg_simulated_mps->x()), sp(c.dv_cg_simulated_mps->y()),
                      "finite impact"});
  t.rows.push_back({"the EDR's recorded reading (scenario)", sp(c.edr->dv_A_B_mps.x()), sp(c.edr->dv_A_B_mps.y()), ""});
  for (const auto& acc : s.evidence.accelerometers) {
    if (acc.vehicle != c.vehicle->id) continue;
    t.rows.push_back({"accelerometer \"" + acc.id + "\" (scenario)", sp(acc.dv_mps.x()), sp(acc.dv_mps.y()), ""});
  }
  o += render(t);
  if (!c.synthetic_source.empty()) o += "\nSynthetic pulse: " + c.synthetic_source + "\n";
  if (c.closed_form && c.closed_form->status == edr::CorrectionStatus::NearSingular) {
    o += "\nWarning: the closed form's |R| = " + fixed(c.closed_form->det_R, 3) + " is small: the EDR is near the R0 line\n";
  }
  return o;
}

nlohmann::json pulse_json(const scenario::Scenario& s, const PulseContext& c, const edr::PulseAnalysis& a,
                          const std::string& version) {
  using nlohmann::json;
  json j = provenance_json(version, s.name, s.file);
  j["vehicle"] = c.vehicle->id;
  j["edr"] = {{"id", c.edr->id}, {"position_m", json_vec(c.edr->r_BA_m)}, {"mounting_yaw_rad", c.mounting_yaw_rad},
              {"mounting_from_scenario", c.mounting_from_scenario}};
  j["filter"] = {{"cfc_hz", c.def.cfc_hz}};
  j["samples"] = a.traces.t_s.size();
  j["duration_s"] = a.duration_s;
  j["dv_local_mps"] = json_vec(a.dv_local_mps);
  const auto opt = [](const std::optional<Vec2>& v) { return v ? json_vec(*v) : json(nullptr); };
  j["dv_global_mps"] = opt(a.dv_global_mps);
  j["rotation_rad"] = a.rotation_rad ? json(*a.rotation_rad) : json(nullptr);
  j["domega_radps"] = a.domega_radps ? json(*a.domega_radps) : json(nullptr);
  j["dv_cg_continuous_mps"] = opt(a.dv_cg_continuous_mps);
  j["dv_cg_instantaneous_mps"] = opt(a.dv_cg_instantaneous_mps);
  j["dv_cg_closed_form_mps"] =
      c.closed_form && c.closed_form->corrected ? json_vec(c.closed_form->corrected->dv_1_mps) : json(nullptr);
  j["dv_cg_simulated_mps"] = opt(c.dv_cg_simulated_mps);
  j["synthetic_source"] = c.synthetic_source.empty() ? json(nullptr) : json(c.synthetic_source);
  return j;
}

std::string pulse_svg(const PulseContext& c, const edr::PulseAnalysis& a, units::DisplaySystem display) {
  const std::string su(units::display_unit(Dimension::Speed, display));
  const std::string au(units::display_unit(Dimension::Acceleration, display));
  const auto& tr = a.traces;
  const auto comp = [&](const std::vector<Vec2>& v, int k, const std::string& unit) {
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& x : v) out.push_back(units::from_si(x[k], unit));
    return out;
  };
  const double w = 900, h = 220, left = 80, top = 60, gap = 80;
  std::string o = svg_open(num(left + w + 40), num(top + 3 * h + 2 * gap + 70), "13");
  o += "<text x=\"" + num(left) + "\" y=\"24\" font-size=\"16\" font-weight=\"bold\">Crash pulse of EDR \"" + c.edr->id + "\" (" +
       (c.def.cfc_hz > 0.0 ? "CFC " + fixed(c.def.cfc_hz, 0) : std::string("unfiltered")) + ")</text>\n";
  o += panel(tr.t_s, {{"a_x", "#0072B2", comp(tr.a_B_mps2, 0, au)}, {"a_y", "#D55E00", comp(tr.a_B_mps2, 1, au)}},
             "Acceleration at the EDR, vehicle axes (" + au + ")", left, top, w, h, "ms");
  std::vector<Series> dv = {{"Δv_x local", "#0072B2", comp(tr.dv_B_mps, 0, su)}, {"Δv_y local", "#D55E00", comp(tr.dv_B_mps, 1, su)}};
  if (!tr.dv_W_mps.empty()) {
    dv.push_back({"Δv_x global", "#56B4E9", comp(tr.dv_W_mps, 0, su)});
    dv.push_back({"Δv_y global", "#E69F00", comp(tr.dv_W_mps, 1, su)});
  }
  o += panel(tr.t_s, dv, "Δv at the EDR (" + su + ")", left, top + h + gap, w, h, "ms");
  if (!tr.heading_rad.empty()) {
    std::vector<double> psi;
    for (double v : tr.heading_rad) psi.push_back(units::from_si(v, "deg"));
    o += panel(tr.t_s, {{"heading ψ (deg)", "#009E73", psi}}, "Rotation during the pulse (deg, positive clockwise seen from above)", left,
               top + 2 * (h + gap), w, h, "ms");
  } else {
    o += "<text x=\"" + num(left) + "\" y=\"" + num(top + 2 * (h + gap) + 20) + "\">No yaw rate in the file.</text>\n";
  }
  o += "</svg>\n";
  return o;
}

namespace {

std::string sci(double v) { return scientific(v, 1); }

// The sweep's duration and error at a rotation, by linear interpolation between the two points
// around it; nullopt outside the sweep.
struct AtRotation {
  double duration_s = 0.0;
  double error_mps = 0.0;
};
std::optional<AtRotation> at_rotation(const sim::ApproximationErrorSweep& sw, double rotation_rad) {
  const auto& p = sw.points;
  const double x = std::abs(rotation_rad);
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double x0 = std::abs(p[k - 1].rotation_rad), x1 = std::abs(p[k].rotation_rad);
    if (!(x0 <= x && x <= x1) || !(x1 > x0)) continue;
    const double u = (x - x0) / (x1 - x0);
    return AtRotation{p[k - 1].duration_s + u * (p[k].duration_s - p[k - 1].duration_s),
                      p[k - 1].error_instantaneous_mps + u * (p[k].error_instantaneous_mps - p[k - 1].error_instantaneous_mps)};
  }
  return std::nullopt;
}

const sim::ApproximationErrorSweep& selected_sweep(const ApproximationErrorContext& c) {
  for (const auto& cv : c.curves)
    if (cv.edr == c.edr) return cv.sweep;
  return c.curves.front().sweep;
}

// Table rows: 1 ms, 10 ms and every 25 ms.
bool table_row(double duration_s) {
  const double ms = duration_s * 1e3;
  const long k = std::lround(ms);
  return std::abs(ms - static_cast<double>(k)) < 1e-9 && (k == 1 || k == 10 || k % 25 == 0);
}

// A round axis step: 1, 2, 2.5 or 5 times a power of ten, giving at most about `ticks` steps.
double axis_step(double range, int ticks) { return nice_step(range, ticks, {1.0, 2.0, 2.5, 5.0}); }

}  // namespace

std::string approximation_error_table(const scenario::Scenario& s, const ApproximationErrorContext& c,
                                      units::DisplaySystem display) {
  const std::string su(units::display_unit(Dimension::Speed, display));
  const sim::ApproximationErrorSweep& sel = selected_sweep(c);
  std::string o = s.name + ": error of the instantaneous correction (eq. 55) against the rotation during the pulse\n";
  o += "  " + c.vehicle->name + "; the impulse model's impulse spread over a " + std::string(sim::pulse_shape_name(c.def.shape)) +
       " pulse of duration T (sim/finite_impact.h), " +
       std::to_string(std::lround(c.def.duration_s / c.def.sample_period_s)) +
       " samples per pulse, unfiltered; error = |Δv_CG by eq. 55 − simulated Δv_CG|\n\n";
  Table t;
  t.header = {"T (ms)", "rotation (deg)", "Δω (deg/s)"};
  for (const auto& cv : c.curves) t.header.push_back("EDR " + cv.edr->id + " (" + su + ")");
  t.header.push_back("EDR " + c.edr->id + " (% of |Δv_CG|)");
  t.header.push_back("eqs. 49-50, worst (" + su + ")");
  t.right_align.assign(t.header.size(), true);
  double worst_continuous = 0.0;
  for (const auto& cv : c.curves)
    for (const auto& p : cv.sweep.points) worst_continuous = std::max(worst_continuous, p.error_continuous_mps);
  for (std::size_t k = 0; k < sel.points.size(); ++k) {
    const sim::ApproximationErrorPoint& p = sel.points[k];
    if (!table_row(p.duration_s)) continue;
    std::vector<std::string> row = {fixed(p.duration_s * 1e3, 0), fixed(units::from_si(p.rotation_rad, "deg"), 2),
                                    fixed(units::from_si(p.domega_radps, "deg/s"), 1)};
    double worst = 0.0;
    for (const auto& cv : c.curves) {
      row.push_back(fixed(units::from_si(cv.sweep.points[k].error_instantaneous_mps, su), 3));
      worst = std::max(worst, cv.sweep.points[k].error_continuous_mps);
    }
    row.push_back(fixed(100.0 * p.error_instantaneous_mps / p.dv_cg_true_mps.norm(), 1));
    row.push_back(sci(units::from_si(worst, su)));
    t.rows.push_back(row);
  }
  if (c.measured_rotation_rad) {
    const auto m = at_rotation(sel, *c.measured_rotation_rad);
    if (m) {
      std::vector<std::string> row = {fixed(m->duration_s * 1e3, 1), fixed(units::from_si(*c.measured_rotation_rad, "deg"), 2) + " *",
                                      ""};
      for (const auto& cv : c.curves) row.push_back(fixed(units::from_si(at_rotation(cv.sweep, *c.measured_rotation_rad)->error_mps, su), 3));
      row.push_back(fixed(100.0 * m->error_mps / sel.points.front().dv_cg_true_mps.norm(), 1));
      row.push_back("");
      t.rows.push_back(row);
    }
  }
  o += render(t);
  if (c.measured_rotation_rad) {
    o += "\n* the rotation during the pulse measured on " + c.vehicle->id + " (scenario evidence.yaw_rate pulse_rotation), " +
         (at_rotation(sel, *c.measured_rotation_rad) ? "interpolated linearly between the sweep's durations"
                                                     : "outside the sweep's range: not interpolated") +
         "\n";
  }
  o += "The continuous-time correction's worst error over the sweep: " + sci(units::from_si(worst_continuous, su)) + " " + su + "\n";
  return o;
}

nlohmann::json approximation_error_json(const scenario::Scenario& s, const ApproximationErrorContext& c,
                                        const std::string& version) {
  using nlohmann::json;
  json j = provenance_json(version, s.name, s.file);
  j["vehicle"] = c.vehicle->id;
  j["edr"] = c.edr->id;
  j["pulse"] = {{"shape", sim::pulse_shape_name(c.def.shape)},
                {"samples_per_pulse", std::lround(c.def.duration_s / c.def.sample_period_s)},
                {"rtol", c.def.rtol},
                {"atol", c.def.atol},
                {"filter_cfc_hz", 0.0}};
  j["measured_rotation_rad"] = c.measured_rotation_rad ? json(*c.measured_rotation_rad) : json(nullptr);
  json edrs = json::array();
  for (const auto& cv : c.curves) {
    json pts = json::array();
    for (const auto& p : cv.sweep.points) {
      pts.push_back({{"duration_s", p.duration_s},
                     {"rotation_rad", p.rotation_rad},
                     {"domega_radps", p.domega_radps},
                     {"dv_cg_true_mps", json_vec(p.dv_cg_true_mps)},
                     {"dv_cg_instantaneous_mps", json_vec(p.dv_cg_instantaneous_mps)},
                     {"dv_cg_continuous_mps", json_vec(p.dv_cg_continuous_mps)},
                     {"error_instantaneous_mps", p.error_instantaneous_mps},
                     {"error_continuous_mps", p.error_continuous_mps}});
    }
    json e = {{"id", cv.edr->id}, {"position_m", json_vec(cv.edr->r_BA_m)}, {"points", pts}};
    if (c.measured_rotation_rad) {
      const auto m = at_rotation(cv.sweep, *c.measured_rotation_rad);
      e["at_measured_rotation"] = m ? json{{"duration_s", m->duration_s}, {"error_instantaneous_mps", m->error_mps}} : json(nullptr);
    }
    edrs.push_back(e);
  }
  j["edrs"] = edrs;
  return j;
}

std::string approximation_error_svg(const scenario::Scenario& s, const ApproximationErrorContext& c,
                                    units::DisplaySystem display) {
  const std::string su(units::display_unit(Dimension::Speed, display));
  const sim::ApproximationErrorSweep& sel = selected_sweep(c);
  double x_max = 0.0, y_max = 0.0;
  for (const auto& cv : c.curves)
    for (const auto& p : cv.sweep.points) {
      x_max = std::max(x_max, std::abs(units::from_si(p.rotation_rad, "deg")));
      y_max = std::max(y_max, units::from_si(p.error_instantaneous_mps, su));
    }
  const double x_step = axis_step(std::max(x_max, 1e-9), 8), y_step = axis_step(std::max(y_max, 1e-9), 6);
  x_max = x_step * std::ceil(x_max / x_step);
  y_max = y_step * std::ceil(y_max / y_step);
  const double left = 90, top = 110, w = 720, h = 380;
  const auto px = [&](double deg) { return left + deg / x_max * w; };
  const auto py = [&](double v) { return top + h - v / y_max * h; };
  std::string o = svg_open(num(left + w + 230), num(top + h + 90), "13");
  o += "<text x=\"" + num(left) + "\" y=\"24\" font-size=\"16\" font-weight=\"bold\">Error of the instantaneous correction (eq. 55) "
       "against the rotation during the pulse</text>\n";
  o += "<text x=\"" + num(left) + "\" y=\"44\">" + s.name + ", " + c.vehicle->name + ": the impulse model's impulse spread over a " +
       sim::pulse_shape_name(c.def.shape) + " pulse of duration T.</text>\n";
  o += "<text x=\"" + num(left) + "\" y=\"62\">The continuous-time correction (eqs. 49-50) of the same pulses is exact to within "
       "1e-6 of |Δv_CG|.</text>\n";
  o += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double v = 0.0; v <= x_max + 1e-9 * x_max; v += x_step) {
    o += "<line x1=\"" + num(px(v)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(px(v)) + "\" y2=\"" + num(top + h) +
         "\" stroke=\"#e4e4e4\"/>\n";
    o += "<text x=\"" + num(px(v)) + "\" y=\"" + num(top + h + 18) + "\" text-anchor=\"middle\">" + fixed(v, x_step < 1.0 ? 1 : 0) +
         "</text>\n";
  }
  for (double v = 0.0; v <= y_max + 1e-9 * y_max; v += y_step) {
    o += "<line x1=\"" + num(left) + "\" y1=\"" + num(py(v)) + "\" x2=\"" + num(left + w) + "\" y2=\"" + num(py(v)) +
         "\" stroke=\"#e4e4e4\"/>\n";
    o += "<text x=\"" + num(left - 6) + "\" y=\"" + num(py(v) + 4) + "\" text-anchor=\"end\">" + fixed(v, y_step < 1.0 ? 2 : 1) +
         "</text>\n";
  }
  o += "<text x=\"" + num(left + w / 2) + "\" y=\"" + num(top + h + 40) +
       "\" text-anchor=\"middle\">rotation of the vehicle during the pulse (deg, positive clockwise seen from above)</text>\n";
  o += "<text x=\"" + num(left - 60) + "\" y=\"" + num(top + h / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 " +
       num(left - 60) + " " + num(top + h / 2) + ")\">|Δv_CG by eq. 55 − true Δv_CG| (" + su + ")</text>\n";
  // Top axis: the pulse duration, at the rotations the sweep reached.
  for (const auto& p : sel.points) {
    const long ms = std::lround(p.duration_s * 1e3);
    if (std::abs(p.duration_s * 1e3 - static_cast<double>(ms)) > 1e-9 || ms % 50 != 0) continue;
    const double x = px(std::abs(units::from_si(p.rotation_rad, "deg")));
    o += "<line x1=\"" + num(x) + "\" y1=\"" + num(top) + "\" x2=\"" + num(x) + "\" y2=\"" + num(top - 6) + "\" stroke=\"#444\"/>\n";
    o += "<text x=\"" + num(x) + "\" y=\"" + num(top - 10) + "\" text-anchor=\"middle\">" + std::to_string(ms) + "</text>\n";
  }
  o += "<text x=\"" + num(left + w) + "\" y=\"" + num(top - 26) + "\" text-anchor=\"end\">pulse duration T (ms)</text>\n";
  const char* colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};
  o += "<text x=\"" + num(left + w + 12) + "\" y=\"" + num(top + 14) + "\">EDR, position (" +
       std::string(units::display_unit(Dimension::Length, display)) + ")</text>\n";
  double ly = top + 34;
  for (std::size_t i = 0; i < c.curves.size(); ++i) {
    const auto& cv = c.curves[i];
    const std::string col = colours[i % 6];
    const bool bold = cv.edr == c.edr;
    std::string d = "M" + num(px(0)) + "," + num(py(0));  // eq. 55 is exact for an instantaneous impact
    for (const auto& p : cv.sweep.points) {
      d += " L" + num(px(std::abs(units::from_si(p.rotation_rad, "deg")))) + "," + num(py(units::from_si(p.error_instantaneous_mps, su)));
    }
    o += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + col + "\" stroke-width=\"" + (bold ? "3" : "1.8") + "\"/>\n";
    o += "<text x=\"" + num(left + w + 12) + "\" y=\"" + num(ly + 4) + "\" fill=\"" + col + "\"" +
         (bold ? " font-weight=\"bold\"" : "") + ">EDR " + cv.edr->id + " (" + fixed(units::from_si(cv.edr->r_BA_m.x(), units::display_unit(Dimension::Length, display)), 2) +
         ", " + fixed(units::from_si(cv.edr->r_BA_m.y(), units::display_unit(Dimension::Length, display)), 2) + ")</text>\n";
    ly += 20;
    if (c.measured_rotation_rad) {
      if (const auto m = at_rotation(cv.sweep, *c.measured_rotation_rad)) {
        const double x = px(std::abs(units::from_si(*c.measured_rotation_rad, "deg"))), y = py(units::from_si(m->error_mps, su));
        o += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"4\" fill=\"" + col + "\"/>\n";
        o += "<text x=\"" + num(x - 8) + "\" y=\"" + num(y - 6) + "\" text-anchor=\"end\" fill=\"" + col + "\">" + fixed(units::from_si(m->error_mps, su), 2) +
             " " + su + "</text>\n";
      }
    }
  }
  if (c.measured_rotation_rad) {
    const double deg = std::abs(units::from_si(*c.measured_rotation_rad, "deg"));
    if (deg <= x_max) {
      const double x = px(deg);
      o += "<line x1=\"" + num(x) + "\" y1=\"" + num(top) + "\" x2=\"" + num(x) + "\" y2=\"" + num(top + h) +
           "\" stroke=\"#444\" stroke-dasharray=\"6,4\"/>\n";
      const auto m = at_rotation(sel, *c.measured_rotation_rad);
      o += "<text x=\"" + num(x + 6) + "\" y=\"" + num(top + 16) + "\">measured: " + fixed(deg, 1) + " deg" +
           (m ? " (T ≈ " + fixed(m->duration_s * 1e3, 0) + " ms)" : std::string()) + "</text>\n";
    }
  }
  o += "<text x=\"" + num(left) + "\" y=\"" + num(top + h + 70) +
       "\" fill=\"#555\">Generated by crashfit pulse --sweep (report/pulse_report.cpp); unfiltered synthetic pulses, " +
       std::to_string(std::lround(c.def.duration_s / c.def.sample_period_s)) + " samples per pulse.</text>\n";
  o += "</svg>\n";
  return o;
}

}  // namespace crashfit::report

#include "report/mc_histogram.h"

#include <algorithm>
#include <cmath>

#include "report/format.h"
#include "markup.h"
#include "mc_quantity.h"
#include "svg.h"
#include "uncertainty/corridor.h"

namespace crashfit::report {

namespace {

using namespace mc;  // the quantities as the outputs show them (report/src/mc_quantity.h)

// Short names for headers, long ones for pictures, stems for file names.
const char* short_name(int q) {
  switch (q) {
    case uncertainty::kDvX: return "Δv_x";
    case uncertainty::kDvY: return "Δv_y";
    case uncertainty::kDvMag: return "|Δv|";
    case uncertainty::kDomega: return "Δω";
    case uncertainty::kPdof: return "PDOF";
    case uncertainty::kClosingSpeed: return "closing speed";
    default: break;
  }
  return "?";
}
const char* long_name(int q) {
  switch (q) {
    case uncertainty::kDvX: return "Δv at the CG, x component (eqs. 81-82)";
    case uncertainty::kDvY: return "Δv at the CG, y component (eqs. 81-82)";
    case uncertainty::kDvMag: return "|Δv| at the CG";
    case uncertainty::kDomega: return "Δω, the yaw-rate change (eq. 67), positive clockwise seen from above";
    case uncertainty::kPdof: return "PDOF, direction of the impulse from +x towards +y (eq. 84)";
    case uncertainty::kClosingSpeed: return "closing speed along the closing direction (eq. 101, Appendix 2)";
    default: break;
  }
  return "?";
}
const char* file_stem(int q) {
  switch (q) {
    case uncertainty::kDvX: return "dv_cg_x";
    case uncertainty::kDvY: return "dv_cg_y";
    case uncertainty::kDvMag: return "dv_cg_magnitude";
    case uncertainty::kDomega: return "domega";
    case uncertainty::kPdof: return "pdof";
    case uncertainty::kClosingSpeed: return "closing_speed";
    default: break;
  }
  return "?";
}

std::string num(double x) { return svg_number(x, 2); }

}  // namespace

HistogramSvgDef histogram_svg_defaults() { return {}; }

std::string histogram_svg(const McResult& r, const RunResult& run, int q, DisplaySystem sys,
                          const HistogramSvgDef& def) {
  const Display d{sys};
  const Dimension dim = dimension_of(q);
  const std::string unit = d.unit(dim);
  const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
  const std::string corridor = uncertainty::corridor_model_name(r.corridors[run.corridor].model);
  const double W = def.width_px, H = def.height_px;
  const double left = 80, right = 20, top = 78, bottom = 58;
  const double pw = W - left - right, ph = H - top - bottom;
  std::string svg = svg_open(num(W), num(H), "12");
  svg += "<text x=\"10\" y=\"20\" font-size=\"13\">" +
         xml_escape("EDR " + run.edr_id + " (" + run.vehicle_id + "), corridor " + corridor + ": " + long_name(q) +
                ", in " + unit) +
         "</text>\n";
  const std::uint64_t n = has_values(run, q) ? st.count : 0;
  if (n == 0) {
    svg += "<text x=\"10\" y=\"44\">" +
           xml_escape("No trial gave this quantity (" + std::to_string(run.trials) + " trials, " +
                  std::to_string(run.failed_total()) + " failed)") +
           "</text>\n</svg>\n";
    return svg;
  }
  double lo = d.conv(st.min, dim), hi = d.conv(st.max, dim);
  if (!(hi > lo)) {
    const double pad = std::max(1e-9, 1e-3 * std::abs(lo));
    lo -= pad;
    hi += pad;
  }
  const int nb = std::max(1, def.bins);
  const double bw = (hi - lo) / nb;
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(nb), 0);
  for (const auto& b : st.hist.bins) {
    const double x = d.conv(std::clamp(uncertainty::bin_centre(b.key), st.min, st.max), dim);
    const int i = std::clamp(static_cast<int>(std::floor((x - lo) / bw)), 0, nb - 1);
    counts[static_cast<std::size_t>(i)] += b.count;
  }
  const std::uint64_t cmax = *std::max_element(counts.begin(), counts.end());
  const double p25 = d.conv(*uncertainty::percentile(st, 25), dim);
  const double p975 = d.conv(*uncertainty::percentile(st, 975), dim);
  const int dec = decimals_of(q) + 1;
  std::string sub = "Histogram of " + std::to_string(n) + " Monte Carlo trials (" + std::to_string(run.trials) +
                    " run, " + std::to_string(run.failed_total()) + " failed), " + std::to_string(nb) + " bins of " +
                    fixed(bw, dec + 1) + " " + unit + " from the minimum to the maximum.";
  svg += "<text x=\"10\" y=\"40\" fill=\"#333\">" + xml_escape(sub) + "</text>\n";
  std::string legend = "Red: best estimate";
  if (has_best(run, q))
    legend += " " + fixed(d.conv(run.best.values[static_cast<std::size_t>(q)], dim), dec) + " " + unit;
  legend +=
      ". Blue dashed: 2.5 % and 97.5 % percentiles, " + fixed(p25, dec) + " and " + fixed(p975, dec) + " " + unit + ".";
  svg += "<text x=\"10\" y=\"58\" fill=\"#333\">" + xml_escape(legend) + "</text>\n";

  auto px = [&](double x) { return left + (x - lo) / (hi - lo) * pw; };
  auto py = [&](double c) { return top + ph - c / static_cast<double>(cmax) * ph; };
  for (int i = 0; i < nb; ++i) {
    const std::uint64_t c = counts[static_cast<std::size_t>(i)];
    if (c == 0) continue;
    const double x0 = px(lo + i * bw), x1 = px(lo + (i + 1) * bw);
    svg += "<rect x=\"" + num(x0) + "\" y=\"" + num(py(static_cast<double>(c))) + "\" width=\"" +
           num(std::max(0.5, x1 - x0 - 0.5)) + "\" height=\"" + num(top + ph - py(static_cast<double>(c))) +
           "\" fill=\"#9aa9bd\"/>\n";
  }
  // Axes, ticks and labels.
  svg += "<line x1=\"" + num(left) + "\" y1=\"" + num(top + ph) + "\" x2=\"" + num(left + pw) + "\" y2=\"" +
         num(top + ph) + "\" stroke=\"black\"/>\n<line x1=\"" + num(left) + "\" y1=\"" + num(top) + "\" x2=\"" +
         num(left) + "\" y2=\"" + num(top + ph) + "\" stroke=\"black\"/>\n";
  const double xs = nice_step(hi - lo, 6);
  for (double x = std::ceil(lo / xs) * xs; x <= hi + 1e-9 * xs; x += xs) {
    svg += "<line x1=\"" + num(px(x)) + "\" y1=\"" + num(top + ph) + "\" x2=\"" + num(px(x)) + "\" y2=\"" +
           num(top + ph + 5) + "\" stroke=\"black\"/><text x=\"" + num(px(x)) + "\" y=\"" + num(top + ph + 18) +
           "\" text-anchor=\"middle\">" + tick_label(x, xs) + "</text>\n";
  }
  const double ys = nice_step(static_cast<double>(cmax), 5);
  for (double c = 0; c <= static_cast<double>(cmax) + 1e-9; c += ys) {
    svg += "<line x1=\"" + num(left - 5) + "\" y1=\"" + num(py(c)) + "\" x2=\"" + num(left) + "\" y2=\"" + num(py(c)) +
           "\" stroke=\"black\"/><text x=\"" + num(left - 8) + "\" y=\"" + num(py(c) + 4) + "\" text-anchor=\"end\">" +
           tick_label(c, ys) + "</text>\n";
  }
  svg += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(H - 14) + "\" text-anchor=\"middle\">" +
         xml_escape(std::string(short_name(q)) + " (" + unit + ")") + "</text>\n";
  svg += "<text x=\"16\" y=\"" + num(top + ph / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " +
         num(top + ph / 2) + ")\">trials per bin</text>\n";
  // The markers.
  auto vline = [&](double x, const std::string& style) {
    if (x < lo || x > hi) return;
    svg += "<line x1=\"" + num(px(x)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(px(x)) + "\" y2=\"" + num(top + ph) +
           "\" " + style + "/>\n";
  };
  vline(p25, "stroke=\"#1f4fbf\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"");
  vline(p975, "stroke=\"#1f4fbf\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"");
  if (has_best(run, q))
    vline(d.conv(run.best.values[static_cast<std::size_t>(q)], dim), "stroke=\"#c0392b\" stroke-width=\"2\"");
  svg += "</svg>\n";
  return svg;
}

std::vector<std::pair<std::string, std::string>> mc_histograms(const McResult& r, DisplaySystem display,
                                                               const HistogramSvgDef& def) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const RunResult& run : r.runs) {
    for (int q = 0; q < uncertainty::kQuantities; ++q) {
      if (q == uncertainty::kClosingSpeed && !run.closing_speed_known) continue;
      out.emplace_back("mc_" + run.vehicle_id + "_" + run.edr_id + "_" + file_stem(q) + "_corridor-" +
                           uncertainty::corridor_model_name(r.corridors[run.corridor].model) + ".svg",
                       histogram_svg(r, run, q, display, def));
    }
  }
  return out;
}

}  // namespace crashfit::report

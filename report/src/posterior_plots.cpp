#include "posterior_plots.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "markup.h"
#include "report/table.h"
#include "svg.h"
#include "uncertainty/mcmc_diagnostics.h"

namespace crashfit::report {

namespace {

// The look of the other pictures: histogram_svg's bars, percentile lines and best-estimate line
// (report/src/mc_report.cpp), and plan_view's colours, Okabe & Ito's palette, for the ensembles
// (distinguishable for the common colour-vision deficiencies; the yellow, faint on white, last).
constexpr const char* kBarFill = "#9aa9bd";
constexpr const char* kQuantileColour = "#1f4fbf";
constexpr const char* kReferenceColour = "#c0392b";
constexpr const char* kPriorFill = "#e6e6e6";
constexpr const char* kPriorEdge = "#777";
constexpr const char* kPointFill = "#333";
constexpr std::array<const char*, 8> kEnsembleColour{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                    "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFontPx = 12.0, kTitlePx = 14.0, kTickPx = 11.0;

std::string num(double x) { return fixed(x, 2); }

// The opening of a picture, as fit_trace_svg's (no viewBox: html_report's scalable() adds one).
std::string picture_open(double width, double height) {
  return svg_open(fixed(std::ceil(width), 0), fixed(std::ceil(height), 0), fixed(kFontPx, 0));
}

std::string no_draws_svg(const std::string& title) {
  return picture_open(360, 56) + "<text class=\"caption\" x=\"10\" y=\"22\" font-size=\"" + fixed(kTitlePx, 0) + "\">" +
         xml_escape(title) + "</text>\n<text class=\"caption\" x=\"10\" y=\"42\" fill=\"#444\">no draws</text>\n</svg>\n";
}

// Characters of 12 px sans-serif in `width` px (a character averages under 0.54 of the font size,
// as plan_view.cpp measures).
std::size_t chars_in(double width) { return static_cast<std::size_t>(std::max(30.0, (width - 20.0) / (0.54 * kFontPx))); }

// A displayed interval of values, never empty: [lo, hi] plus 5 % each side; a single value gets
// ±0.1 % of itself (at least ±0.001) so it sits mid-panel; nothing (lo > hi) gives [−1, 1].
struct Range {
  double lo = -1.0, hi = 1.0;
  double step = 0.5;  // between ticks
  double at(double v, double from_px, double length_px) const { return from_px + length_px * (v - lo) / (hi - lo); }
  bool contains(double v) const { return v >= lo && v <= hi; }
};

Range make_range(double lo, double hi) {
  Range r;
  if (lo <= hi) {
    const double pad = hi > lo ? 0.05 * (hi - lo) : 1e-3 * std::max(std::abs(lo), 1.0);
    r.lo = lo - pad;
    r.hi = hi + pad;
  }
  r.step = nice_step(r.hi - r.lo, 4);
  return r;
}

// The tick values inside a range.
std::vector<double> ticks(const Range& r) {
  std::vector<double> t;
  const double k0 = std::ceil(r.lo / r.step);
  for (int k = 0; k < 40; ++k) {
    const double v = (k0 + k) * r.step;
    if (v > r.hi) break;
    t.push_back(v);
  }
  return t;
}

// Ticks under a panel (x) or left of it (y), with their values.
std::string x_ticks(const Range& r, double ax, double aw, double y_axis, int dec) {
  std::string s;
  for (double v : ticks(r)) {
    const double x = r.at(v, ax, aw);
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(y_axis) + "\" x2=\"" + num(x) + "\" y2=\"" + num(y_axis + 4) +
         "\" stroke=\"black\"/><text class=\"tick-x\" x=\"" + num(x) + "\" y=\"" + num(y_axis + 15) +
         "\" font-size=\"" + fixed(kTickPx, 0) + "\" text-anchor=\"middle\">" + fixed(v, dec) + "</text>\n";
  }
  return s;
}
std::string y_ticks(const Range& r, double ay, double ah, double x_axis, int dec) {
  std::string s;
  for (double v : ticks(r)) {
    const double y = ay + ah - r.at(v, 0.0, ah);
    s += "<line x1=\"" + num(x_axis - 4) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x_axis) + "\" y2=\"" + num(y) +
         "\" stroke=\"black\"/><text class=\"tick-y\" x=\"" + num(x_axis - 6) + "\" y=\"" + num(y + 4) +
         "\" font-size=\"" + fixed(kTickPx, 0) + "\" text-anchor=\"end\">" + fixed(v, dec) + "</text>\n";
  }
  return s;
}

// Lines with their attributes (a class, data-*) and style.
std::string vline(const std::string& attrs, double x, double y0, double y1, const std::string& style) {
  return "<line " + attrs + " x1=\"" + num(x) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x) + "\" y2=\"" + num(y1) +
         "\" " + style + "/>\n";
}
std::string hline(const std::string& attrs, double y, double x0, double x1, const std::string& style) {
  return "<line " + attrs + " x1=\"" + num(x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y) +
         "\" " + style + "/>\n";
}
std::string frame(double x, double y, double w, double h) {
  return "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
         "\" fill=\"none\" stroke=\"black\"/>\n";
}
std::string stroke(const char* colour, const char* width) {
  return std::string("stroke=\"") + colour + "\" stroke-width=\"" + width + "\"";
}
std::string centred_note(double x, double y, const std::string& text) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"middle\" fill=\"#a00\">" + xml_escape(text) + "</text>\n";
}

// What a corner plot needs of one axis.
struct AxisView {
  std::vector<double> sorted;  // the finite values, ascending
  std::size_t non_finite = 0;
  Range range;
  int dec = 0;  // decimals of its tick labels
};

AxisView view_of(const PosteriorAxis& a) {
  AxisView v;
  for (double x : a.values) {
    if (std::isfinite(x)) {
      v.sorted.push_back(x);
    } else {
      ++v.non_finite;
    }
  }
  std::sort(v.sorted.begin(), v.sorted.end());
  double lo = v.sorted.empty() ? kInf : v.sorted.front(), hi = v.sorted.empty() ? -kInf : v.sorted.back();
  if (a.reference && std::isfinite(*a.reference)) {
    lo = std::min(lo, *a.reference);
    hi = std::max(hi, *a.reference);
  }
  v.range = make_range(lo, hi);
  v.dec = decimals_for(v.range.step);
  return v;
}

// A diagonal panel: the marginal histogram and its markers, in the box (ax, ay, P, P).
std::string marginal_panel(const PosteriorAxis& a, const AxisView& v, std::size_t i, double ax, double ay, double P,
                           int bins) {
  std::string s = "<g class=\"panel marginal\" data-panel=\"" + std::to_string(i) + " " + std::to_string(i) + "\">\n";
  const Range& r = v.range;
  auto X = [&](double x) { return r.at(x, ax, P); };
  if (std::isfinite(a.prior_lo) && std::isfinite(a.prior_hi) && a.prior_lo <= a.prior_hi) {
    const double lo = std::max(a.prior_lo, r.lo), hi = std::min(a.prior_hi, r.hi);
    if (lo <= hi) {
      s += "<rect class=\"prior\" x=\"" + num(X(lo)) + "\" y=\"" + num(ay) + "\" width=\"" + num(std::max(0.5, X(hi) - X(lo))) +
           "\" height=\"" + num(P) + "\" fill=\"" + kPriorFill + "\"/>\n";
    }
    for (double e : {a.prior_lo, a.prior_hi}) {
      if (r.contains(e)) s += vline("class=\"prior-end\"", X(e), ay + P - 8, ay + P, stroke(kPriorEdge, "2"));
    }
  }
  if (v.sorted.empty()) {
    s += centred_note(ax + P / 2, ay + P / 2, "no finite draws");
  } else {
    // Bins between the smallest and the largest draw; a constant column is one bar.
    const double mn = v.sorted.front(), mx = v.sorted.back();
    const int nb = mx > mn ? bins : 1;
    const double bw = mx > mn ? (mx - mn) / nb : 0.0;
    std::vector<std::size_t> counts(static_cast<std::size_t>(nb), 0);
    for (double x : v.sorted) {
      const int k = mx > mn ? std::clamp(static_cast<int>(std::floor((x - mn) / bw)), 0, nb - 1) : 0;
      ++counts[static_cast<std::size_t>(k)];
    }
    const double cmax = static_cast<double>(*std::max_element(counts.begin(), counts.end()));
    for (int k = 0; k < nb; ++k) {
      const std::size_t c = counts[static_cast<std::size_t>(k)];
      if (c == 0) continue;
      const double half = P / (2.0 * bins);  // a constant column's bar: one bin's width of the panel
      const double x0 = mx > mn ? X(mn + k * bw) : X(mn) - half, x1 = mx > mn ? X(mn + (k + 1) * bw) : X(mn) + half;
      const double h = 0.9 * P * static_cast<double>(c) / cmax;
      s += "<rect x=\"" + num(x0) + "\" y=\"" + num(ay + P - h) + "\" width=\"" + num(std::max(0.5, x1 - x0 - 0.5)) + "\" height=\"" +
           num(h) + "\" fill=\"" + kBarFill + "\"/>\n";
    }
    const std::span<const double> sorted(v.sorted);
    const double q025 = uncertainty::quantile_sorted(sorted, 0.025), q50 = uncertainty::quantile_sorted(sorted, 0.5),
                 q975 = uncertainty::quantile_sorted(sorted, 0.975);
    const std::string dashed = stroke(kQuantileColour, "1.5") + " stroke-dasharray=\"6 4\"";
    s += vline("class=\"quantile\" data-p=\"0.025\"", X(q025), ay, ay + P, dashed);
    s += vline("class=\"quantile\" data-p=\"0.5\"", X(q50), ay, ay + P, stroke(kQuantileColour, "1.5"));
    s += vline("class=\"quantile\" data-p=\"0.975\"", X(q975), ay, ay + P, dashed);
    s += "<text class=\"interval\" x=\"" + num(ax + P / 2) + "\" y=\"" + num(ay - 4) + "\" font-size=\"" + fixed(kTickPx, 0) +
         "\" text-anchor=\"middle\" fill=\"" + kQuantileColour + "\">" + fixed(q50, v.dec + 1) + " [" + fixed(q025, v.dec + 1) +
         ", " + fixed(q975, v.dec + 1) + "]</text>\n";
  }
  if (a.reference && std::isfinite(*a.reference)) {
    s += vline("class=\"reference\"", X(*a.reference), ay, ay + P, stroke(kReferenceColour, "2"));
  }
  return s + frame(ax, ay, P, P) + "</g>\n";
}

// A pair panel: axis c (x) against axis r (y), thinned to at most max_points points.
std::string pair_panel(const std::vector<PosteriorAxis>& axes, const std::vector<AxisView>& views, std::size_t r, std::size_t c,
                       double ax, double ay, double P, std::size_t max_points) {
  std::string s = "<g class=\"panel pair\" data-panel=\"" + std::to_string(r) + " " + std::to_string(c) + "\">\n";
  const std::vector<double>& xs = axes[c].values;
  const std::vector<double>& ys = axes[r].values;
  const std::size_t n = std::min(xs.size(), ys.size());
  std::vector<std::size_t> both;
  for (std::size_t j = 0; j < n; ++j) {
    if (std::isfinite(xs[j]) && std::isfinite(ys[j])) both.push_back(j);
  }
  const Range& rx = views[c].range;
  const Range& ry = views[r].range;
  auto X = [&](double x) { return rx.at(x, ax, P); };
  auto Y = [&](double y) { return ay + P - ry.at(y, 0.0, P); };
  const std::size_t m = std::min(both.size(), max_points);
  if (both.empty()) {
    s += centred_note(ax + P / 2, ay + P / 2, "no finite pairs");
  } else if (m > 0) {
    s += std::string("<g class=\"points\" fill=\"") + kPointFill + "\" fill-opacity=\"0.35\">\n";
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = both[j * both.size() / m];  // an even stride through the chain layout
      s += "<circle cx=\"" + fixed(X(xs[k]), 1) + "\" cy=\"" + fixed(Y(ys[k]), 1) + "\" r=\"1.2\"/>\n";
    }
    s += "</g>\n";
  }
  const std::string ref = "class=\"reference\"", ref_style = stroke(kReferenceColour, "1.5");
  if (axes[c].reference && std::isfinite(*axes[c].reference)) s += vline(ref, X(*axes[c].reference), ay, ay + P, ref_style);
  if (axes[r].reference && std::isfinite(*axes[r].reference)) s += hline(ref, Y(*axes[r].reference), ax, ax + P, ref_style);
  return s + frame(ax, ay, P, P) + "</g>\n";
}

}  // namespace

CornerPlotDef corner_plot_defaults() { return CornerPlotDef{}; }

std::string corner_plot_svg(const std::vector<PosteriorAxis>& axes, const CornerPlotDef& def) {
  const std::size_t d = axes.size();
  std::size_t n = 0;
  for (const PosteriorAxis& a : axes) {
    assert(a.values.size() == axes.front().values.size());
    n = std::max(n, a.values.size());
  }
  if (d == 0 || n == 0) return no_draws_svg("Corner plot of the posterior");
  const double P = def.panel_px >= 40.0 ? def.panel_px : 40.0;
  const int bins = std::max(1, def.bins);
  const double gap = 8.0, left = 80.0, right = 16.0, bottom = 56.0;
  const double grid = static_cast<double>(d) * P + static_cast<double>(d - 1) * gap;
  const double width = std::max(360.0, left + grid + right);

  std::vector<AxisView> views;
  for (const PosteriorAxis& a : axes) views.push_back(view_of(a));
  bool thinned = false;  // some pair has more draws with both values finite than max_points
  for (std::size_t r = 1; r < d; ++r) {
    for (std::size_t c = 0; c < r; ++c) {
      std::size_t both = 0;
      for (std::size_t j = 0; j < std::min(axes[r].values.size(), axes[c].values.size()); ++j) {
        both += std::isfinite(axes[r].values[j]) && std::isfinite(axes[c].values[j]);
      }
      thinned = thinned || both > def.max_points;
    }
  }

  std::string text = d > 1 ? "Diagonal: each quantity's histogram" : "The histogram of the draws";
  // "2.5 %" with a no-break space, so that a folded caption keeps the number and its sign together.
  text += ", its 2.5\u00a0%, 50\u00a0% and 97.5\u00a0% quantiles in blue (written above: median [2.5\u00a0%, 97.5\u00a0%]), "
          "the reference in red, the prior's 95\u00a0% interval shaded grey.";
  if (d > 1) {
    text += " Below it: every pair of quantities, ";
    text += thinned ? "at most " + std::to_string(def.max_points) +
                          " points each, an even stride through the draws with both values finite."
                    : "every draw with both values finite.";
  }
  std::vector<std::string> caption = wrap_words(text, chars_in(width));
  for (std::size_t i = 0; i < d; ++i) {
    if (views[i].non_finite == 0) continue;
    for (const std::string& line : wrap_words(axes[i].label + ": " + std::to_string(views[i].non_finite) + " of " +
                                            std::to_string(axes[i].values.size()) + " values not finite, left out.",
                                        chars_in(width))) {
      caption.push_back(line);
    }
  }
  const double top = 10.0 + 1.5 * kTitlePx + 1.4 * kFontPx * static_cast<double>(caption.size()) + 22.0;
  const double height = top + grid + bottom;

  std::string s = picture_open(width, height);
  double y_text = 10.0 + kTitlePx;
  s += "<text class=\"caption\" x=\"10\" y=\"" + num(y_text) + "\" font-size=\"" + fixed(kTitlePx, 0) +
       "\">Posterior: " + std::to_string(n) + " draws</text>\n";
  y_text += 0.5 * kTitlePx;
  for (const std::string& line : caption) {
    y_text += 1.4 * kFontPx;
    s += "<text class=\"caption\" x=\"10\" y=\"" + num(y_text) + "\" fill=\"#444\">" + xml_escape(line) + "</text>\n";
  }
  auto x0 = [&](std::size_t c) { return left + static_cast<double>(c) * (P + gap); };
  auto y0 = [&](std::size_t r) { return top + static_cast<double>(r) * (P + gap); };
  for (std::size_t r = 0; r < d; ++r) {
    for (std::size_t c = 0; c < r; ++c) s += pair_panel(axes, views, r, c, x0(c), y0(r), P, def.max_points);
    s += marginal_panel(axes[r], views[r], r, x0(r), y0(r), P, bins);
  }
  // The outer panels' scales and labels: x under the bottom row, y left of the first column.
  const double y_bottom = y0(d - 1) + P;
  for (std::size_t c = 0; c < d; ++c) {
    s += x_ticks(views[c].range, x0(c), P, y_bottom, views[c].dec);
    s += "<text class=\"axis-label\" x=\"" + num(x0(c) + P / 2) + "\" y=\"" + num(y_bottom + 36) + "\" text-anchor=\"middle\">" +
         xml_escape(axes[c].label) + "</text>\n";
  }
  for (std::size_t r = 1; r < d; ++r) {
    s += y_ticks(views[r].range, y0(r), P, left, views[r].dec);
    const double yc = y0(r) + P / 2;
    s += "<text class=\"axis-label\" x=\"16\" y=\"" + num(yc) + "\" transform=\"rotate(-90 16 " + num(yc) +
         ")\" text-anchor=\"middle\">" + xml_escape(axes[r].label) + "</text>\n";
  }
  return s + "</svg>\n";
}

TracePlotDef trace_plot_defaults() { return TracePlotDef{}; }

std::string trace_plot_svg(const uncertainty::PosteriorPart& part, const std::vector<std::string>& labels,
                           const std::vector<double>& scale, const std::vector<double>& offset, const TracePlotDef& def) {
  const std::size_t d = uncertainty::dimension(part), W = part.sampling_walkers, K = part.runs.size();
  assert(labels.size() == d && scale.size() == d && offset.size() == d);
  // The steps an ensemble holds (its stored steps, or fewer if its draws are short).
  auto steps_of = [&](const uncertainty::EnsembleDraws& e) {
    assert(e.theta.size() == e.stored_steps * W * d);
    return std::min<std::size_t>(e.stored_steps, W * d == 0 ? 0 : e.theta.size() / (W * d));
  };
  std::size_t S = 0;
  for (const auto& e : part.runs) S = std::max(S, steps_of(e));
  if (d == 0 || K == 0 || W == 0 || S == 0) return no_draws_svg("Trace of the posterior's ensembles");

  const double width = def.width_px >= 300.0 ? def.width_px : 300.0, row = def.row_px >= 60.0 ? def.row_px : 60.0;
  const double left = 70.0, right = 20.0, bottom = 44.0, pw = width - left - right;
  // At most two drawn steps per px of the plot's width.
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(static_cast<double>(S) / (2.0 * pw))));
  // The single walkers drawn: walker 0 of each ensemble, then walker 1, ...
  std::vector<std::pair<std::size_t, std::size_t>> faint;  // (run, walker)
  for (std::size_t j = 0; j < def.max_walkers_drawn && j / K < W; ++j) faint.emplace_back(j % K, j / K);

  std::string text = "Each line: one ensemble's walker average at each stored step (the chains that R̂ compares)";
  text += faint.empty() ? "." : "; faint: " + std::to_string(faint.size()) + " single walker" + (faint.size() == 1 ? "" : "s") + ".";
  text += " " + std::to_string(K) + " ensemble" + (K == 1 ? "" : "s") + " of " + std::to_string(W) + " walkers" +
          (W < part.walkers ? " (of " + std::to_string(part.walkers) + " in the warm-up)" : std::string()) + ", " +
          std::to_string(S) + " stored steps after " + std::to_string(part.warmup_steps) + " warm-up steps, " +
          (part.thin > 1 ? "one step in " + std::to_string(part.thin) + " stored." : "every step stored.");
  if (stride > 1) text += " One stored step in " + std::to_string(stride) + " drawn.";
  std::vector<std::string> caption = wrap_words(text, chars_in(width));

  auto label_of = [&](std::size_t i) { return i < labels.size() ? labels[i] : part.names[i]; };
  auto scale_of = [&](std::size_t i) { return i < scale.size() ? scale[i] : 1.0; };
  auto offset_of = [&](std::size_t i) { return i < offset.size() ? offset[i] : 0.0; };
  for (std::size_t i = 0; i < d; ++i) {
    std::size_t bad = 0, all = 0;
    for (const auto& e : part.runs) {
      const std::size_t n = steps_of(e) * W;
      all += n;
      for (std::size_t r = 0; r < n; ++r) bad += !std::isfinite(e.theta[r * d + i] * scale_of(i) + offset_of(i));
    }
    if (bad == 0) continue;
    for (const std::string& line : wrap_words(label_of(i) + ": " + std::to_string(bad) + " of " + std::to_string(all) +
                                            " draws not finite, left out of the averages.",
                                        chars_in(width))) {
      caption.push_back(line);
    }
  }
  // The legend: a swatch and the ensemble's index, folded to the width.
  const double entry_px = 96.0;
  const std::size_t per_line = std::max<std::size_t>(1, static_cast<std::size_t>((width - 20.0) / entry_px));
  const std::size_t legend_lines = (K + per_line - 1) / per_line;
  const double legend_top = 10.0 + 1.5 * kTitlePx + 1.4 * kFontPx * static_cast<double>(caption.size()) + 10.0;
  const double top = legend_top + 16.0 * static_cast<double>(legend_lines) + 4.0;
  const double height = top + static_cast<double>(d) * row + bottom;

  std::string s = picture_open(width, height);
  double y_text = 10.0 + kTitlePx;
  s += "<text class=\"caption\" x=\"10\" y=\"" + num(y_text) + "\" font-size=\"" + fixed(kTitlePx, 0) +
       "\">Trace of the posterior's ensembles</text>\n";
  y_text += 0.5 * kTitlePx;
  for (const std::string& line : caption) {
    y_text += 1.4 * kFontPx;
    s += "<text class=\"caption\" x=\"10\" y=\"" + num(y_text) + "\" fill=\"#444\">" + xml_escape(line) + "</text>\n";
  }
  auto colour = [&](std::size_t k) { return kEnsembleColour[part.runs[k].index % kEnsembleColour.size()]; };
  for (std::size_t k = 0; k < K; ++k) {
    const double x = 10.0 + entry_px * static_cast<double>(k % per_line), y = legend_top + 16.0 * static_cast<double>(k / per_line) + 8.0;
    s += hline("class=\"legend\"", y - 4, x, x + 18, stroke(colour(k), "2"));
    s += "<text x=\"" + num(x + 22) + "\" y=\"" + num(y) + "\">ensemble " + std::to_string(part.runs[k].index) + "</text>\n";
  }

  auto X = [&](std::size_t t) { return left + pw * (S > 1 ? static_cast<double>(t) / static_cast<double>(S - 1) : 0.5); };
  for (std::size_t i = 0; i < d; ++i) {
    const double y_row = top + static_cast<double>(i) * row, ay = y_row + 20.0, ah = row - 30.0;
    const double sc = scale_of(i), off = offset_of(i);
    auto value = [&](const uncertainty::EnsembleDraws& e, std::size_t t, std::size_t w) { return e.theta[(t * W + w) * d + i] * sc + off; };
    // The walker averages at the drawn steps (NaN where no walker is finite), and the range of all drawn.
    std::vector<std::vector<double>> means(K);
    double lo = kInf, hi = -kInf;
    auto extend = [&](double v) {
      if (!std::isfinite(v)) return;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    };
    for (std::size_t k = 0; k < K; ++k) {
      const auto& e = part.runs[k];
      for (std::size_t t = 0; t < steps_of(e); t += stride) {
        double sum = 0.0;
        std::size_t used = 0;
        for (std::size_t w = 0; w < W; ++w) {
          const double v = value(e, t, w);
          if (std::isfinite(v)) {
            sum += v;
            ++used;
          }
        }
        const double m = used > 0 ? sum / static_cast<double>(used) : std::numeric_limits<double>::quiet_NaN();
        means[k].push_back(m);
        extend(m);
      }
    }
    for (const auto& [k, w] : faint) {
      for (std::size_t t = 0; t < steps_of(part.runs[k]); t += stride) extend(value(part.runs[k], t, w));
    }
    const Range r = make_range(lo, hi);
    auto Y = [&](double v) { return ay + ah - r.at(v, 0.0, ah); };
    s += "<text class=\"row-label\" x=\"" + num(left) + "\" y=\"" + num(y_row + 14) + "\" font-size=\"13\">" + xml_escape(label_of(i)) +
         "</text>\n";
    if (lo > hi) {
      s += centred_note(left + pw / 2, ay + ah / 2, "no finite draws");
    } else {
      for (const auto& [k, w] : faint) {
        std::string pts;
        for (std::size_t t = 0; t < steps_of(part.runs[k]); t += stride) {
          const double v = value(part.runs[k], t, w);
          if (std::isfinite(v)) pts += fixed(X(t), 1) + "," + fixed(Y(v), 1) + " ";
        }
        s += "<polyline class=\"walker\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + colour(k) +
             "\" stroke-width=\"0.6\" stroke-opacity=\"0.35\"/>\n";
      }
      for (std::size_t k = 0; k < K; ++k) {
        std::string pts;
        for (std::size_t j = 0; j < means[k].size(); ++j) {
          if (std::isfinite(means[k][j])) pts += fixed(X(j * stride), 1) + "," + fixed(Y(means[k][j]), 1) + " ";
        }
        s += "<polyline class=\"ensemble-mean\" data-ensemble=\"" + std::to_string(part.runs[k].index) + "\" points=\"" + pts +
             "\" fill=\"none\" stroke=\"" + colour(k) + "\" stroke-width=\"1.5\"/>\n";
      }
      s += y_ticks(r, ay, ah, left, decimals_for(r.step));
    }
    s += frame(left, ay, pw, ah);
  }
  // The x axis: stored steps, under the last row.
  const double y_axis = top + static_cast<double>(d - 1) * row + 20.0 + (row - 30.0);
  Range steps;
  steps.lo = 0.0;
  steps.hi = static_cast<double>(S - 1);
  steps.step = S > 1 ? std::max(1.0, nice_step(steps.hi, 8)) : 1.0;
  for (double v : ticks(steps)) {
    const double x = X(static_cast<std::size_t>(v));
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(y_axis) + "\" x2=\"" + num(x) + "\" y2=\"" + num(y_axis + 4) +
         "\" stroke=\"black\"/><text class=\"tick-x\" x=\"" + num(x) + "\" y=\"" + num(y_axis + 15) + "\" font-size=\"" +
         fixed(kTickPx, 0) + "\" text-anchor=\"middle\">" + fixed(v, 0) + "</text>\n";
  }
  s += "<text class=\"axis-label\" x=\"" + num(left + pw / 2) + "\" y=\"" + num(height - 10) +
       "\" text-anchor=\"middle\">stored step (0 to " + std::to_string(S - 1) + ")</text>\n";
  return s + "</svg>\n";
}

}  // namespace crashfit::report

// The posterior's pictures (report/src/posterior_plots.h), checked by what a reader must find in them:
//   - every picture is well-formed XML with one <svg> root (a small tag checker, itself tested);
//   - a corner plot of d quantities has d(d+1)/2 panels, d marginals and d(d−1)/2 pairs;
//   - a marginal's 2.5/50/97.5 % lines sit where its own x axis's ticks put the quantiles
//     computed here in closed form;
//   - a pair panel shows min(N, max_points) points, spread over the whole chain layout;
//   - a trace plot has one line per ensemble and parameter, and its lines are walker averages;
//   - labels are XML-escaped; no "nan" or "inf" appears for any edge case (a constant column, one
//     draw, non-finite values, all values non-finite, no axes, one axis, no runs);
//   - the same input gives the same text.
#include "posterior_plots.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/support/defaults.h"
#include "uncertainty/ensemble_sampler.h"

namespace crashfit::report {
namespace report_posterior_plots_test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Well-formed as this project writes XML (no comments, CDATA or declarations): every tag closed in
// order, one root element and it is <svg>, attribute quotes balanced, no bare '<' or '&' in text or
// attributes. Empty when well-formed, else what is wrong.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  for (;;) {
    const std::size_t lt = s.find('<', i);
    const std::string text = s.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    for (std::size_t a = text.find('&'); a != std::string::npos; a = text.find('&', a + 1)) {
      const std::size_t semi = text.find(';', a);
      const std::string ent = semi == std::string::npos ? "" : text.substr(a, semi - a + 1);
      if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&#39;") return "bare & in text";
    }
    if (open.empty() && text.find_first_not_of(" \n") != std::string::npos) return "text outside the root";
    if (lt == std::string::npos) break;
    // The tag ends at the first '>' outside quotes.
    std::size_t gt = lt + 1;
    bool quoted = false;
    for (; gt < s.size() && (quoted || s[gt] != '>'); ++gt) {
      if (s[gt] == '"') quoted = !quoted;
      if (s[gt] == '<') return "'<' inside a tag";
    }
    if (gt >= s.size()) return "unterminated tag";
    const std::string tag = s.substr(lt + 1, gt - lt - 1);
    for (std::size_t a = tag.find('&'); a != std::string::npos; a = tag.find('&', a + 1)) {
      const std::string rest = tag.substr(a, 6);
      if (rest.rfind("&amp;", 0) != 0 && rest.rfind("&lt;", 0) != 0 && rest.rfind("&gt;", 0) != 0 && rest.rfind("&quot;", 0) != 0 &&
          rest.rfind("&#39;", 0) != 0) {
        return "bare & in a tag";
      }
    }
    if (tag.empty()) return "empty tag";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "</" + name + "> closes " + (open.empty() ? "nothing" : open.back());
      open.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
      if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return "bad tag name in <" + tag + ">";
      if (open.empty()) {
        if (++roots > 1) return "a second root <" + name + ">";
        if (name != "svg") return "root is <" + name + ">";
      }
      if (tag.back() != '/') open.push_back(name);
    }
    i = gt + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> not closed";
  if (roots != 1) return "no root";
  return "";
}

// No "nan" or "inf" in any case: neither a number's text nor a word of a caption.
bool has_non_finite_text(const std::string& svg) {
  std::string lower;
  for (char c : svg) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
}

// The numeric attribute `name` of the element that starts at or before `at`.
double attribute(const std::string& svg, std::size_t at, const std::string& name) {
  const std::size_t start = svg.rfind('<', at), end = svg.find('>', at);
  const std::string tag = svg.substr(start, end - start);
  const std::size_t p = tag.find(" " + name + "=\"");
  EXPECT_NE(p, std::string::npos) << name << " in " << tag;
  return p == std::string::npos ? kNaN : std::stod(tag.substr(p + name.size() + 3));
}

// The text content of the element whose start tag contains `at`.
std::string content(const std::string& svg, std::size_t at) {
  const std::size_t gt = svg.find('>', at);
  return svg.substr(gt + 1, svg.find('<', gt) - gt - 1);
}

struct Tick {
  double px, value;
};
std::vector<Tick> ticks(const std::string& svg, const std::string& cls, const std::string& coordinate) {
  std::vector<Tick> t;
  const std::string key = "class=\"" + cls + "\"";
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    t.push_back({attribute(svg, at, coordinate), std::stod(content(svg, at))});
  }
  return t;
}

// The (x, y) pairs of a points="..." attribute.
std::vector<std::pair<double, double>> points_of(const std::string& svg, std::size_t at) {
  const std::size_t p = svg.find("points=\"", at) + 8;
  std::string list = svg.substr(p, svg.find('"', p) - p);
  std::vector<std::pair<double, double>> pts;
  std::size_t i = 0;
  while (i < list.size()) {
    const std::size_t comma = list.find(',', i), space = list.find(' ', comma);
    if (comma == std::string::npos) break;
    pts.emplace_back(std::stod(list.substr(i, comma - i)), std::stod(list.substr(comma + 1, space - comma - 1)));
    i = space == std::string::npos ? list.size() : space + 1;
  }
  return pts;
}

PosteriorAxis axis(const std::string& label, std::vector<double> values) {
  PosteriorAxis a;
  a.label = label;
  a.values = std::move(values);
  return a;
}

// A part of K ensembles × S stored steps × W walkers × d parameters, θ from f(k, t, w, i).
template <class F>
uncertainty::PosteriorPart part_of(std::size_t K, std::size_t S, std::size_t W, std::size_t d, F f) {
  uncertainty::PosteriorPart p;
  for (std::size_t i = 0; i < d; ++i) p.names.push_back("theta[" + std::to_string(i) + "]");
  p.walkers = W;
  p.sampling_walkers = W;
  p.ensembles = K;
  for (std::size_t k = 0; k < K; ++k) {
    uncertainty::EnsembleDraws e;
    e.index = k;
    e.stored_steps = S;
    for (std::size_t t = 0; t < S; ++t) {
      for (std::size_t w = 0; w < W; ++w) {
        for (std::size_t i = 0; i < d; ++i) e.theta.push_back(f(k, t, w, i));
      }
    }
    p.runs.push_back(std::move(e));
  }
  return p;
}

std::vector<double> grid(std::size_t n, double step) {
  std::vector<double> v;
  for (std::size_t j = 0; j < n; ++j) v.push_back(step * static_cast<double>(j));
  return v;
}

TEST(PosteriorPlots, DefaultsAreTheDocumentedOnes) {
  const CornerPlotDef c{}, cd = corner_plot_defaults();
  test::expect_default(c.max_points, cd.max_points, std::size_t{1000}, "max_points");
  test::expect_default(c.panel_px, cd.panel_px, 180.0, "panel_px");
  test::expect_default(c.bins, cd.bins, 30, "bins");
  const TracePlotDef t{}, td = trace_plot_defaults();
  test::expect_default(t.width_px, td.width_px, 800.0, "width_px");
  test::expect_default(t.row_px, td.row_px, 150.0, "row_px");
  test::expect_default(t.max_walkers_drawn, td.max_walkers_drawn, std::size_t{8}, "max_walkers_drawn");
}

TEST(PosteriorPlots, TheTagCheckerFindsBrokenMarkup) {
  EXPECT_EQ(xml_problem("<svg><g><line/></g></svg>\n"), "");
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg></svg><svg></svg>"), "");
  EXPECT_NE(xml_problem("<g></g>"), "");
  EXPECT_NE(xml_problem("<svg><text>a < b</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text x=\"1>2</text></svg>"), "");
}

TEST(PosteriorPlots, CornerPlotHasOnePanelPerPairAndMarginal) {
  for (std::size_t d = 1; d <= 4; ++d) {
    std::vector<PosteriorAxis> axes;
    for (std::size_t i = 0; i < d; ++i) {
      std::vector<double> v;
      for (std::size_t j = 0; j < 400; ++j) v.push_back(std::sin(0.37 * static_cast<double>(j * (i + 1))));
      axes.push_back(axis("q" + std::to_string(i), v));
    }
    const std::string svg = corner_plot_svg(axes, corner_plot_defaults());
    EXPECT_EQ(xml_problem(svg), "") << d;
    EXPECT_EQ(count(svg, "data-panel="), static_cast<int>(d * (d + 1) / 2)) << d;
    EXPECT_EQ(count(svg, "class=\"panel marginal\""), static_cast<int>(d)) << d;
    EXPECT_EQ(count(svg, "class=\"panel pair\""), static_cast<int>(d * (d - 1) / 2)) << d;
    EXPECT_EQ(count(svg, "class=\"quantile\""), static_cast<int>(3 * d)) << d;
    // Each quantity labels its column, and its row unless it is the first.
    EXPECT_EQ(count(svg, "class=\"axis-label\""), static_cast<int>(2 * d - 1)) << d;
    EXPECT_FALSE(has_non_finite_text(svg)) << d;
  }
}

// The draws 0, 1, ..., 999 (in a scrambled order): the type-7 p-quantile is 999·p, i.e. 24.975,
// 499.5 and 974.025. The lines must sit where the x axis's own ticks put those values.
TEST(PosteriorPlots, MarginalQuantilesSitAtTheirValuesOnTheAxis) {
  std::vector<double> v;
  for (std::size_t j = 0; j < 1000; ++j) v.push_back(static_cast<double>((j * 337) % 1000));  // 337 is prime to 1000
  PosteriorAxis a = axis("x (m)", v);
  a.reference = 1500.0;  // widens the axis: the markers must follow the axis, not the draws' span
  a.prior_lo = 100.0;
  a.prior_hi = 900.0;
  const std::string svg = corner_plot_svg({a}, corner_plot_defaults());
  ASSERT_EQ(xml_problem(svg), "");
  const std::vector<Tick> t = ticks(svg, "tick-x", "x");
  ASSERT_GE(t.size(), 3u);
  // The axis map from its outer ticks; the inner ticks on it (to the 0.005 px of the printed
  // coordinates, twice: measured at most 0.0033 px).
  const double b = (t.back().px - t.front().px) / (t.back().value - t.front().value), a0 = t.front().px - b * t.front().value;
  for (const Tick& k : t) EXPECT_NEAR(k.px, a0 + b * k.value, 0.011) << k.value;
  for (const auto& [p, q] : std::vector<std::pair<std::string, double>>{{"0.025", 24.975}, {"0.5", 499.5}, {"0.975", 974.025}}) {
    const std::size_t at = svg.find("data-p=\"" + p + "\"");
    ASSERT_NE(at, std::string::npos) << p;
    // Printed to 0.01 px and the map from two printed ticks: within 0.02 px (measured: at most 0.0054 px).
    EXPECT_NEAR(attribute(svg, at, "x1"), a0 + b * q, 0.02) << p;
    EXPECT_NEAR(attribute(svg, at, "x2"), a0 + b * q, 0.02) << p;
  }
  const std::size_t ref = svg.find("class=\"reference\"");
  ASSERT_NE(ref, std::string::npos);
  EXPECT_NEAR(attribute(svg, ref, "x1"), a0 + b * 1500.0, 0.02);  // measured 0 px
  // The prior's band from 100 to 900.
  const std::size_t band = svg.find("class=\"prior\"");
  ASSERT_NE(band, std::string::npos);
  EXPECT_NEAR(attribute(svg, band, "x"), a0 + b * 100.0, 0.02);                                 // measured 0.0007 px
  EXPECT_NEAR(attribute(svg, band, "x") + attribute(svg, band, "width"), a0 + b * 900.0, 0.03);  // measured 0.004 px
  EXPECT_NE(svg.find(">499.5 [25.0, 974.0]<"), std::string::npos);  // median [2.5 %, 97.5 %] above the panel
}

TEST(PosteriorPlots, ScatterShowsMinOfDrawsAndMaxPoints) {
  struct Case {
    std::size_t n, max_points;
  };
  for (const Case c : {Case{5000, 1000}, Case{300, 1000}, Case{5000, 7}, Case{1000, 1000}, Case{1001, 1000}}) {
    CornerPlotDef def = corner_plot_defaults();
    def.max_points = c.max_points;
    const std::vector<double> x = grid(c.n, 1.0);
    std::vector<double> y;
    for (double v : x) y.push_back(std::cos(v));
    const std::string svg = corner_plot_svg({axis("x", x), axis("y", y)}, def);
    EXPECT_EQ(xml_problem(svg), "");
    const std::size_t shown = std::min(c.n, c.max_points);
    EXPECT_EQ(count(svg, "<circle"), static_cast<int>(shown)) << c.n << " " << c.max_points;
    // Spread over the whole chain layout (x is the draw's index): the points span the draws' x
    // range less at most one stride (a stride of N/shown draws), and the 0.1 px of the printed
    // coordinates.
    double lo = kInf, hi = -kInf;
    for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) {
      lo = std::min(lo, attribute(svg, at, "cx"));
      hi = std::max(hi, attribute(svg, at, "cx"));
    }
    const std::vector<Tick> t = ticks(svg, "tick-x", "x");
    ASSERT_GE(t.size(), 2u);
    const double px_per_draw = (t[1].px - t[0].px) / (t[1].value - t[0].value);
    const double span_draws = (hi - lo) / px_per_draw;
    EXPECT_GE(span_draws, static_cast<double>(c.n - 1) - static_cast<double>(c.n) / static_cast<double>(shown) - 0.1 / px_per_draw)
        << c.n << " " << c.max_points;
  }
  // Draws with a non-finite value in either column are not drawn: 5000 − 10 − 5 of them.
  std::vector<double> x = grid(5000, 1.0), y = grid(5000, 2.0);
  for (std::size_t j = 0; j < 10; ++j) x[j * 37] = kNaN;
  for (std::size_t j = 0; j < 5; ++j) y[j * 41 + 1] = kInf;
  CornerPlotDef def = corner_plot_defaults();
  def.max_points = 10000;
  const std::string svg = corner_plot_svg({axis("x", x), axis("y", y)}, def);
  EXPECT_EQ(count(svg, "<circle"), 4985);
  EXPECT_NE(svg.find("x: 10 of 5000 values not finite, left out."), std::string::npos);
  EXPECT_NE(svg.find("y: 5 of 5000 values not finite, left out."), std::string::npos);
  EXPECT_FALSE(has_non_finite_text(svg));
}

// A short run of the real sampler on a 2-D normal: 4 ensembles of 8 walkers.
uncertainty::PosteriorPart gaussian_run() {
  uncertainty::Target t;
  t.lo = {-10.0, -10.0};
  t.hi = {10.0, 10.0};
  t.log_density = [](const double* x, void*) {
    return uncertainty::Evaluation{-0.5 * (x[0] * x[0] + 4.0 * x[1] * x[1] - 2.0 * x[0] * x[1]), true};
  };
  uncertainty::SamplerConfig c;
  c.seed = 7;
  c.walkers = 8;
  c.ensembles = 4;
  c.warmup_steps = 20;
  c.steps = 60;
  c.threads = 1;
  c.names = {"a", "b"};
  return uncertainty::run_sampler(t, c);
}

TEST(PosteriorPlots, TraceHasOneLinePerEnsembleAndParameter) {
  const uncertainty::PosteriorPart p = gaussian_run();
  ASSERT_EQ(p.runs.size(), 4u);
  const std::string svg = trace_plot_svg(p, {"a (m)", "b (m/s)"}, {1.0, 3.6}, {0.0, 0.0}, trace_plot_defaults());
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "class=\"ensemble-mean\""), 4 * 2);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(count(svg, "class=\"ensemble-mean\" data-ensemble=\"" + std::to_string(k) + "\""), 2) << k;
  EXPECT_EQ(count(svg, "class=\"walker\""), 8 * 2);  // max_walkers_drawn of the 32 walkers, per parameter
  EXPECT_EQ(count(svg, "<polyline"), 4 * 2 + 8 * 2);
  // Each line has a point per stored step (60, below the width).
  for (std::size_t at = svg.find("class=\"ensemble-mean\""); at != std::string::npos; at = svg.find("class=\"ensemble-mean\"", at + 1)) {
    EXPECT_EQ(points_of(svg, at).size(), 60u);
  }
  EXPECT_FALSE(has_non_finite_text(svg));
  TracePlotDef none = trace_plot_defaults();
  none.max_walkers_drawn = 0;
  EXPECT_EQ(count(trace_plot_svg(p, {"a", "b"}, {1.0, 1.0}, {0.0, 0.0}, none), "<polyline"), 4 * 2);
}

// One ensemble, two walkers: at step 0 they are at 0 and 10, at step 1 at 2 and 4; display = 2θ + 1.
// The ensemble's line is at the averages 11 and 7, the walkers' lines at 1, 21 and 5, 9, on the
// row's own y ticks.
TEST(PosteriorPlots, TraceLinesAreWalkerAveragesInDisplayUnits) {
  const double theta[2][2] = {{0.0, 10.0}, {2.0, 4.0}};
  const auto p = part_of(1, 2, 2, 1, [&](std::size_t, std::size_t t, std::size_t w, std::size_t) { return theta[t][w]; });
  const std::string svg = trace_plot_svg(p, {"v"}, {2.0}, {1.0}, trace_plot_defaults());
  ASSERT_EQ(xml_problem(svg), "");
  const std::vector<Tick> t = ticks(svg, "tick-y", "y");
  ASSERT_GE(t.size(), 2u);
  // A tick label's baseline is 4 px below its tick.
  const double b = (t.back().px - t.front().px) / (t.back().value - t.front().value), a0 = t.front().px - 4.0 - b * t.front().value;
  auto y_of = [&](double v) { return a0 + b * v; };
  const std::size_t mean = svg.find("class=\"ensemble-mean\"");
  ASSERT_NE(mean, std::string::npos);
  const auto m = points_of(svg, mean);
  ASSERT_EQ(m.size(), 2u);
  // Printed to 0.1 px, the map from ticks printed to 0.01 px: within 0.06 px (measured: at most
  // 0.019 px for the averages, 0.046 px for the walkers).
  EXPECT_NEAR(m[0].second, y_of(11.0), 0.06);
  EXPECT_NEAR(m[1].second, y_of(7.0), 0.06);
  EXPECT_LT(m[0].first, m[1].first);  // stored step 0, then 1
  std::vector<std::vector<std::pair<double, double>>> walkers;
  for (std::size_t at = svg.find("class=\"walker\""); at != std::string::npos; at = svg.find("class=\"walker\"", at + 1)) {
    walkers.push_back(points_of(svg, at));
  }
  ASSERT_EQ(walkers.size(), 2u);
  EXPECT_NEAR(walkers[0][0].second, y_of(1.0), 0.06);
  EXPECT_NEAR(walkers[0][1].second, y_of(5.0), 0.06);
  EXPECT_NEAR(walkers[1][0].second, y_of(21.0), 0.06);
  EXPECT_NEAR(walkers[1][1].second, y_of(9.0), 0.06);
}

// Many stored steps: at most two points per px of the width, the caption says which steps.
TEST(PosteriorPlots, LongTracesAreThinnedToTheWidth) {
  const auto p = part_of(2, 5000, 4, 1, [](std::size_t k, std::size_t t, std::size_t w, std::size_t) {
    return std::sin(0.01 * static_cast<double>(t)) + 0.1 * static_cast<double>(w + k);
  });
  const std::string svg = trace_plot_svg(p, {"v"}, {1.0}, {0.0}, trace_plot_defaults());
  EXPECT_EQ(xml_problem(svg), "");
  // 710 px of plot: one step in ⌈5000/1420⌉ = 4, 1250 points.
  const std::size_t mean = svg.find("class=\"ensemble-mean\"");
  ASSERT_NE(mean, std::string::npos);
  EXPECT_EQ(points_of(svg, mean).size(), 1250u);
  EXPECT_NE(svg.find("One stored step in 4 drawn."), std::string::npos);
}

TEST(PosteriorPlots, LabelsAreEscaped) {
  const std::string label = "a<b & \"c\" 'd'";
  const std::string escaped = "a&lt;b &amp; &quot;c&quot; &#39;d&#39;";
  std::vector<double> x = grid(50, 1.0);
  x[3] = kNaN;  // the caption names the label too
  const std::string corner = corner_plot_svg({axis(label, x), axis("y", grid(50, 0.5))}, corner_plot_defaults());
  EXPECT_EQ(xml_problem(corner), "");
  EXPECT_EQ(corner.find("a<b"), std::string::npos);
  EXPECT_EQ(count(corner, escaped), 2);  // its column's label and the caption of its non-finite value (row 0 has no y label)
  const auto p = part_of(4, 10, 4, 1, [](std::size_t k, std::size_t t, std::size_t w, std::size_t) {
    return static_cast<double>(k + t + w);
  });
  const std::string trace = trace_plot_svg(p, {label}, {1.0}, {0.0}, trace_plot_defaults());
  EXPECT_EQ(xml_problem(trace), "");
  EXPECT_EQ(trace.find("a<b"), std::string::npos);
  EXPECT_EQ(count(trace, escaped), 1);
}

TEST(PosteriorPlots, EdgeCasesGiveFiniteWellFormedPictures) {
  struct Case {
    const char* name;
    std::vector<PosteriorAxis> axes;
  };
  PosteriorAxis with_bad_marks = axis("z", grid(20, 1.0));
  with_bad_marks.reference = kNaN;
  with_bad_marks.prior_lo = -kInf;
  with_bad_marks.prior_hi = 3.0;
  PosteriorAxis far_prior = axis("w", grid(20, 1.0));
  far_prior.prior_lo = 1e6;
  far_prior.prior_hi = 2e6;
  const std::vector<Case> cases{
      {"constant column", {axis("c", std::vector<double>(100, 3.0)), axis("x", grid(100, 1.0))}},
      {"constant zero column", {axis("c", std::vector<double>(100, 0.0))}},
      {"one draw", {axis("a", {2.5}), axis("b", {-1.0}), axis("c", {0.0})}},
      {"non-finite values", {axis("a", {1.0, kNaN, 2.0, kInf, -kInf, 4.0}), axis("b", {kNaN, 1.0, 2.0, 3.0, 4.0, 5.0})}},
      {"a column of no finite value", {axis("a", {kNaN, kNaN, kNaN}), axis("b", {1.0, 2.0, 3.0})}},
      {"no axes", {}},
      {"axes of no values", {axis("a", {}), axis("b", {})}},
      {"one axis", {axis("a", grid(500, 0.01))}},
      {"reference NaN, prior half-open", {with_bad_marks}},
      {"prior off the axis", {far_prior, axis("v", grid(20, 2.0))}},
  };
  for (const Case& c : cases) {
    const std::string svg = corner_plot_svg(c.axes, corner_plot_defaults());
    EXPECT_EQ(xml_problem(svg), "") << c.name;
    EXPECT_FALSE(has_non_finite_text(svg)) << c.name << "\n" << svg;
  }
  EXPECT_NE(corner_plot_svg({}, corner_plot_defaults()).find(">no draws<"), std::string::npos);
  EXPECT_NE(corner_plot_svg({axis("a", {}), axis("b", {})}, corner_plot_defaults()).find(">no draws<"), std::string::npos);
  const std::string one = corner_plot_svg({axis("a", grid(500, 0.01))}, corner_plot_defaults());
  EXPECT_EQ(count(one, "data-panel="), 1);
  EXPECT_EQ(count(one, "<circle"), 0);
  const std::string bad = corner_plot_svg(cases[3].axes, corner_plot_defaults());
  EXPECT_NE(bad.find("a: 3 of 6 values not finite, left out."), std::string::npos);
  EXPECT_NE(bad.find("b: 1 of 6 values not finite, left out."), std::string::npos);
  EXPECT_EQ(count(bad, "<circle"), 2);  // only draws 3 and 6 have both values finite
  EXPECT_NE(corner_plot_svg(cases[4].axes, corner_plot_defaults()).find(">no finite draws<"), std::string::npos);

  struct TraceCase {
    const char* name;
    uncertainty::PosteriorPart part;
  };
  auto constant = [](std::size_t, std::size_t, std::size_t, std::size_t) { return 5.0; };
  std::vector<TraceCase> traces{
      {"one step, one walker", part_of(1, 1, 1, 1, constant)},
      {"constant", part_of(4, 30, 6, 2, constant)},
      {"no runs", part_of(0, 30, 6, 2, constant)},
      {"no stored steps", part_of(4, 0, 6, 2, constant)},
      {"no parameters", part_of(4, 30, 6, 0, constant)},
      {"non-finite draws", part_of(2, 30, 4, 2, [](std::size_t k, std::size_t t, std::size_t w, std::size_t i) {
         if (t == 3 && i == 0) return kNaN;           // a whole step of parameter 0: no average there
         if (w == 1 && t == 7) return kInf;            // one walker
         return static_cast<double>(k + t + w + i);
       })},
      {"every draw non-finite", part_of(2, 5, 4, 1, [](std::size_t, std::size_t, std::size_t, std::size_t) { return kNaN; })},
  };
  for (const TraceCase& c : traces) {
    const std::size_t d = c.part.names.size();
    const std::string svg = trace_plot_svg(c.part, std::vector<std::string>(d, "p"), std::vector<double>(d, 1.0),
                                           std::vector<double>(d, 0.0), trace_plot_defaults());
    EXPECT_EQ(xml_problem(svg), "") << c.name;
    EXPECT_FALSE(has_non_finite_text(svg)) << c.name << "\n" << svg;
  }
  for (std::size_t k : {2u, 3u, 4u}) {
    const TraceCase& c = traces[k];
    EXPECT_NE(trace_plot_svg(c.part, std::vector<std::string>(c.part.names.size(), "p"), std::vector<double>(c.part.names.size(), 1.0),
                             std::vector<double>(c.part.names.size(), 0.0), trace_plot_defaults())
                  .find(">no draws<"),
              std::string::npos)
        << c.name;
  }
  const std::string nf = trace_plot_svg(traces[5].part, {"p0", "p1"}, {1.0, 1.0}, {0.0, 0.0}, trace_plot_defaults());
  // Parameter 0: 2 ensembles × 4 walkers at step 3, and walker 1 at step 7 of each ensemble (8 + 2);
  // parameter 1: walker 1 at step 7 (2). Of 2 × 30 × 4 = 240 draws each.
  EXPECT_NE(nf.find("p0: 10 of 240 draws not finite, left out of the averages."), std::string::npos);
  EXPECT_NE(nf.find("p1: 2 of 240 draws not finite, left out of the averages."), std::string::npos);
  // The step without an average is left out of the line: 29 of 30 points.
  EXPECT_EQ(points_of(nf, nf.find("class=\"ensemble-mean\"")).size(), 29u);
}

TEST(PosteriorPlots, SameInputSameText) {
  std::vector<PosteriorAxis> axes;
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<double> v;
    for (std::size_t j = 0; j < 4000; ++j) v.push_back(std::sin(0.1 * static_cast<double>(j) * static_cast<double>(i + 1)) + 0.001 * j);
    axes.push_back(axis("q" + std::to_string(i), v));
  }
  axes[1].reference = 0.5;
  const std::string a = corner_plot_svg(axes, corner_plot_defaults()), b = corner_plot_svg(axes, corner_plot_defaults());
  EXPECT_EQ(a, b);
  EXPECT_EQ(count(a, "<circle"), 3 * 1000);
  const uncertainty::PosteriorPart p = gaussian_run();
  EXPECT_EQ(trace_plot_svg(p, {"a", "b"}, {1.0, 1.0}, {0.0, 0.0}, trace_plot_defaults()),
            trace_plot_svg(p, {"a", "b"}, {1.0, 1.0}, {0.0, 0.0}, trace_plot_defaults()));
}

}  // namespace report_posterior_plots_test
}  // namespace crashfit::report

#pragma once
// The pictures of a posterior (issue 15): the corner plot of its draws (every pair as a scatter,
// every marginal as a histogram with its quantiles) and the trace plot of its ensembles, as SVG
// text. Plain data in, SVG out: the values are already in display units (the caller converts from
// SI, units/), so this file knows no units.
//
// The draws come from the ensemble sampler (uncertainty/ensemble_sampler.h) as a PosteriorPart. A
// corner plot's axis is one column of draws, e.g. uncertainty::parameter_draws(part, i) or
// derived_draws(part, f), converted to display units, in chain layout order (ensemble-major, then
// stored step, then walker). The trace plot reads the part itself, because its lines are the
// chains that R̂ compares: the walker average of each ensemble at each stored step
// (docs/posterior-design.md, "Chains for R̂ and ESS").
//
// Nothing here writes NaN or infinity into the SVG: non-finite values are left out and counted in
// a caption, a constant column gets a small range around its value, and no draws at all give a
// small SVG that says so.
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "uncertainty/posterior_part.h"

namespace crashfit::report {

// One column of draws: a parameter or a derived quantity.
struct PosteriorAxis {
  std::string label;           // with its unit, e.g. "buick.speed (mph)"; XML-escaped on output
  std::vector<double> values;  // one per draw, display units, chain layout order; every axis of a plot as long
  std::optional<double> reference;  // a marker line (a measured value, the fit's best), display units
  // The prior's central 95 % interval, display units: drawn on the marginal as a shaded band with
  // ticks at its ends when both are finite (a flat prior over a box: the middle 95 % of the box).
  double prior_lo = std::numeric_limits<double>::quiet_NaN();
  double prior_hi = std::numeric_limits<double>::quiet_NaN();
};

struct CornerPlotDef {
  std::size_t max_points = 1000;  // scatter points per pair panel, at most
  double panel_px = 180.0;        // side of one square panel, px
  int bins = 30;                  // histogram bins of a marginal, between its smallest and largest draw
};
// max_points = 1000: at a 180 px panel more points only overplot, and a 3-parameter plot stays
// near 150 kB (three pair panels of ~50 bytes a point). The points are a deterministic, even
// stride through the draws in chain layout order (draw ⌊j·N/max_points⌋ for j < max_points when
// a pair has N > max_points draws with both values finite), so every ensemble shows and the same
// input gives the same picture.
// panel_px = 180 px: three parameters (the usual fit) make a picture about 660 px wide, within a
// page; the tick labels of 4 intervals fit under a panel at font-size 11.
// bins = 30: at the ~10^4-10^5 draws of a posterior run (4 ensembles × 6 walkers × 4000 steps,
// docs/posterior-design.md) several hundred draws a bin, so the shape is smooth, and a bin is
// still ~6 px wide. Dimensionless counts and pixels; CornerPlotDef{} == corner_plot_defaults().
// A panel_px below 40 px is drawn at 40 px, bins below 1 as 1 (the picture stays legible).
CornerPlotDef corner_plot_defaults();

// The corner plot of d axes as one SVG document: a d × d lower triangle of square panels.
// - Diagonal panel i: the histogram of axis i's finite values, with its 2.5 %, 50 % and 97.5 %
//   quantiles (type 7, uncertainty::quantile_sorted) as blue lines (dashed at the ends), the
//   median and the 95 % interval written above it, the reference as a red line and the prior's
//   95 % interval as a grey band.
// - Panel (row r, column c < r): the scatter of axis c (x) against axis r (y) over the draws with
//   both values finite, thinned as CornerPlotDef says, with the references as red lines.
// Each axis's range covers its finite draws and its reference, plus 5 % each side. The x axes
// are labelled and ticked under the bottom row, the y axes left of the first column (rows 1..d−1;
// the marginals' heights are counts and carry no scale). One axis gives its marginal alone.
// Every panel is a <g class="panel ..." data-panel="r c">; a pair's points are its <circle>s; a
// quantile line is a <line class="quantile" data-p="0.025|0.5|0.975">. Empty `axes`, or axes of
// no values, give a small SVG saying "no draws". Every axis must have the same number of values
// (asserted); a pair uses the draws both have.
std::string corner_plot_svg(const std::vector<PosteriorAxis>& axes, const CornerPlotDef& def);

struct TracePlotDef {
  double width_px = 800.0;            // the picture's width, px
  double row_px = 150.0;              // height of one parameter's row, px
  std::size_t max_walkers_drawn = 8;  // individual walkers drawn faintly per parameter, at most
};
// width_px = 800 px, as the fit's convergence trace (report/fit_report.h), a page width;
// row_px = 150 px: three parameters make a picture about the height of a screen;
// max_walkers_drawn = 8: two walkers of each of the default 4 ensembles, enough to show how single
// walkers wander about the ensemble average without hiding it. TracePlotDef{} == trace_plot_defaults().
// A width_px below 300 px is drawn at 300 px, a row_px below 60 px at 60 px.
TracePlotDef trace_plot_defaults();

// The trace plot of a part as one SVG document: one row per parameter i (display value
// = θ_i·scale[i] + offset[i], titled labels[i]), x the stored step. In each row, one line per
// ensemble (<polyline class="ensemble-mean" data-ensemble="k">, k the ensemble's index) of the
// walker average at each stored step, in the ensemble's colour (Okabe & Ito's palette, repeated
// after 8 ensembles); and under them up to max_walkers_drawn single walkers
// (<polyline class="walker">), faint, taken in turn from the ensembles (walker 0 of each
// ensemble, then walker 1, ...). A row's y range covers every value drawn in it, plus 5 % each
// side. When an ensemble has more stored steps than twice the plot's width in px, every s-th
// stored step is drawn (s the smallest that keeps to that; the caption says s), so the file stays
// small. Non-finite draws are left out of the averages and counted in the caption. A part with no
// ensembles, no stored steps or no parameters gives a small SVG saying "no draws". labels, scale
// and offset have one entry per parameter (asserted; missing entries: the part's name, 1, 0).
std::string trace_plot_svg(const uncertainty::PosteriorPart& part, const std::vector<std::string>& labels,
                           const std::vector<double>& scale, const std::vector<double>& offset, const TracePlotDef& def);

}  // namespace crashfit::report

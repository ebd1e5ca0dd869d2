#pragma once
// The pictures of `crashfit mc --out` and the case report: an SVG histogram per EDR, quantity and
// corridor.
#include <string>
#include <utility>
#include <vector>

#include "uncertainty/monte_carlo.h"
#include "units/units.h"

namespace crashfit::report {

struct HistogramSvgDef {
  double width_px = 760.0;
  double height_px = 440.0;
  int bins = 50;  // display bins between the minimum and the maximum
};
// 760 x 440 px (a page width on screen); 50 bins (about 2000 trials per bin at 1e5 trials, so the
// shape is smooth, and still the bin width is a few % of the spread). Returns HistogramSvgDef{}.
HistogramSvgDef histogram_svg_defaults();

// One histogram: the distribution of one quantity over the trials of one EDR under one corridor,
// in display units, with the best estimate and the 2.5 % and 97.5 % percentiles marked.
std::string histogram_svg(const uncertainty::McResult& r, const uncertainty::RunResult& run, int quantity,
                          units::DisplaySystem display, const HistogramSvgDef& def);

// Every histogram of a result, as (file name, SVG text): "mc_<vehicle>_<edr>_<quantity>_corridor-<model>.svg".
std::vector<std::pair<std::string, std::string>> mc_histograms(const uncertainty::McResult& r,
                                                               units::DisplaySystem display,
                                                               const HistogramSvgDef& def);

}  // namespace crashfit::report

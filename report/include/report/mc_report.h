#pragma once
// The table of `crashfit mc` and `crashfit merge`: in the layout of the paper's Tables 5 and 7
// (best estimate with +max/−min extents), the percentiles and the failed trials. The JSON is
// report/mc_json.h, the histograms report/mc_histogram.h, a shard's partial result
// uncertainty/mc_shard.h.
#include <string>

#include "uncertainty/monte_carlo.h"
#include "units/units.h"

namespace crashfit::report {

// The human-readable report.
std::string mc_table(const uncertainty::McResult& r, units::DisplaySystem display, const std::string& version);

}  // namespace crashfit::report

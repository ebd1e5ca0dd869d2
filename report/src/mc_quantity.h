#pragma once
// The Monte Carlo's quantities as its table, JSON and histograms show them (report/mc_report.h,
// mc_json.h, mc_histogram.h): each quantity's dimension and decimals, and whether a run has values
// and a best estimate of it (the closing speed only where its direction is known).
#include "uncertainty/monte_carlo.h"
#include "units/units.h"

namespace crashfit::report::mc {

// The names the table, the JSON and the histograms use (each brings them in with `using namespace mc`).
using uncertainty::McResult;
using uncertainty::QuantityStats;
using uncertainty::RunResult;
using units::Dimension;
using units::DisplaySystem;

inline Dimension dimension_of(int q) {
  switch (q) {
    case uncertainty::kDomega: return Dimension::AngularRate;
    case uncertainty::kPdof: return Dimension::Angle;
    default: break;
  }
  return Dimension::Speed;
}

inline int decimals_of(int q) { return q == uncertainty::kDomega || q == uncertainty::kPdof ? 1 : 2; }

inline bool has_values(const RunResult& run, int q) {
  return run.stats[static_cast<std::size_t>(q)].count > 0 &&
         (q != uncertainty::kClosingSpeed || run.closing_speed_known);
}
inline bool has_best(const RunResult& run, int q) {
  return run.best.status == uncertainty::TrialStatus::Ok &&
         (q != uncertainty::kClosingSpeed || run.closing_speed_known);
}

}  // namespace crashfit::report::mc

#pragma once
// The whole case as the case report shows it, run stage by stage on the event model that
// validation made of the scenario: the paper's correction of each EDR (eqs. 61-105), the event
// (impact, then each vehicle to rest: sim/event.h), the Monte Carlo of [uncertainty], the EDR
// position maps, the fit of [fit] and its posterior. `crashfit report` calls it; the fit, the
// posterior and the other commands call the same stages one at a time.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "inference/edr_evidence.h"
#include "report/html_report.h"

namespace crashfit::report {

// Options of a run beyond the scenario (case_run_defaults()).
struct CaseRunDef {
  std::string fit_variant;                       // "": [fit] itself, else [fit.variants.NAME]
  std::optional<std::uint64_t> posterior_draws;  // stored draws; nullopt: the posterior's default; 0: no posterior
  std::string crashfit_version;                  // recorded with the posterior's draws
};
// fit_variant = "", posterior_draws = nullopt (inference::posterior_defaults().draws, 40000),
// crashfit_version = "" (set it: the posterior's parts merge only with the same version).
CaseRunDef case_run_defaults();

// Called as each stage starts, with what it runs, e.g. "the Monte Carlo, 100000 trials per EDR and
// corridor"; the fit and the posterior call it again as they advance.
using CaseProgress = std::function<void(const std::string& what)>;

struct CaseRun {
  CaseResults results;                            // results.scenario is the scenario given
  std::vector<inference::EdrSpread> edr_spreads;  // the fit's EDR tolerances, from the Monte Carlo
  std::string maps_skipped;                       // why the position maps are left out, or ""
};

// Throws InputError for a configuration the scenario does not have (an unknown fit variant). A
// failed impact, trajectory or fit is a status in the results, not an exception.
CaseRun run_case(const scenario::Scenario& s, const CaseRunDef& def, const CaseProgress& progress = {});

}  // namespace crashfit::report

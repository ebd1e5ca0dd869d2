#include "report/case_run.h"

#include <algorithm>

#include "edr/position_map.h"
#include "edr/scenario_correction.h"
#include "geom/sha256.h"
#include "inference/event_posterior.h"
#include "optimizer/fit.h"
#include "sim/event.h"
#include "units/input_error.h"
#include "uncertainty/monte_carlo.h"

namespace crashfit::report {

CaseRunDef case_run_defaults() { return CaseRunDef{}; }

CaseRun run_case(const scenario::Scenario& s, const CaseRunDef& def, const CaseProgress& progress) {
  auto stage = [&](const std::string& what) {
    if (progress) progress(what);
  };
  CaseRun run;
  CaseResults& c = run.results;
  c.scenario = &s;
  c.correction_def = edr::correction_defaults();
  const bool has_edrs = std::any_of(s.vehicles.begin(), s.vehicles.end(), [](const auto& v) { return !v.edrs.empty(); });
  // The paper's correction (and its Monte Carlo) is a model of two vehicles: an impact with a fixed
  // object has neither on the page.
  const bool correctable = has_edrs && !(s.impact && s.impact->object);
  if (correctable) c.correction = edr::correct_scenario(s, std::nullopt, c.correction_def);
  stage("the impact and the trajectories to rest");
  c.event = sim::simulate_event(s);
  if (s.uncertainty && correctable) {
    // As `crashfit mc` runs without --corridor: the readings as recorded, and within the
    // scenario's Δv corridor (or the paper's when it names none).
    uncertainty::McConfig cfg;
    cfg.trials = s.uncertainty->trials ? *s.uncertainty->trials : uncertainty::mc_defaults().trials;
    scenario::CorridorSpec with = scenario::paper_corridor();
    if (s.uncertainty->corridor && s.uncertainty->corridor->model != scenario::CorridorModel::None) with = *s.uncertainty->corridor;
    cfg.corridors = {scenario::CorridorSpec{}, with};
    stage("the Monte Carlo, " + std::to_string(cfg.trials) + " trials per EDR and corridor");
    c.monte_carlo = uncertainty::run_monte_carlo(s, cfg);
  }
  // The position maps need a true Δv at the CG: an accelerometer there. Without one the page
  // leaves them out and says why (as `crashfit map` would refuse).
  if (has_edrs && s.impact) {
    try {
      MapCase m;
      stage("the EDR position maps");
      m.truth = edr::map_truth(s, "");
      m.figures = edr::paper_figures(s, m.truth, edr::position_map_defaults());
      c.maps = std::move(m);
    } catch (const InputError& e) {
      run.maps_skipped = e.what();
    }
  }
  if (s.fit) {
    const scenario::FitSpec fit = optimizer::fit_configuration(s, def.fit_variant);
    optimizer::FitProblem problem = optimizer::make_fit_problem(s, fit);
    run.edr_spreads = inference::fill_edr_tolerances(problem);
    optimizer::FitProgress fit_progress;
    if (progress) {
      fit_progress = [&](const char* name, int done, int budget) {
        stage("the fit, " + std::string(name) + " " + std::to_string(done) + " of " + std::to_string(budget));
      };
    }
    optimizer::FitResult result = optimizer::run_fit(problem, optimizer::fit_options(fit), fit_progress);
    c.fit = fit_case(std::move(problem), std::move(result));
    if (def.posterior_draws != std::uint64_t{0}) {
      inference::PosteriorDef pd = inference::posterior_defaults();
      if (def.posterior_draws) pd.draws = *def.posterior_draws;
      uncertainty::SamplerConfig cfg = inference::sampler_config(c.fit->problem, pd);
      cfg.seed = s.seed;
      cfg.crashfit_version = def.crashfit_version;
      cfg.scenario_sha256 = geom::sha256_hex(s.text);
      if (progress) {
        cfg.progress = [&](std::uint64_t done, std::uint64_t total) {
          stage("the posterior, step " + std::to_string(done) + " of " + std::to_string(total));
        };
      }
      c.posterior = inference::run_event_posterior(c.fit->problem, pd, cfg, {});
    }
  } else if (!def.fit_variant.empty()) {
    (void)optimizer::fit_configuration(s, def.fit_variant);  // the InputError for a missing [fit]
  }
  return run;
}

}  // namespace crashfit::report

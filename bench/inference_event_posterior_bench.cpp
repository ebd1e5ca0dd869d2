// One evaluation of the event's log posterior (inference/event_posterior.h) on the IPTM 2018 test
// 3 with the bundled [fit] at its initial values, beside baselines measured in the same run, so
// that results are compared as ratios:
// - the baseline: the same event simulated from its scenario, the parameters applied once before
//   (sim::simulate_event: impulse and both trajectories to rest), the part of an evaluation that
//   is physics;
// - one log-posterior evaluation as the sampler makes it: the parameters set on the thread's
//   workspace (its copy of the event model), the event simulated without paths, every target's
//   residual (what the sampler calls ~10^5 times);
// - the derived quantities of one draw (the impulse stage only), which the summary computes for
//   every stored draw.
// The ratio of the second to the first is the pipeline's overhead over the physics.
#include <benchmark/benchmark.h>

#include <string>

#include "inference/event_posterior.h"
#include "optimizer/fit.h"
#include "tests/support/iptm.h"

namespace {

using namespace crashfit;

void BM_Baseline_SimulateEvent(benchmark::State& state) {
  const scenario::Scenario s0 = test::iptm_scenario();
  const optimizer::FitProblem p = optimizer::make_fit_problem(s0, optimizer::fit_configuration(s0, ""));
  const scenario::Scenario s = optimizer::apply_parameters(p, optimizer::initial_values(p));  // the same event
  for (auto _ : state) {
    sim::EventResult e = sim::simulate_event(s);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Baseline_SimulateEvent)->Unit(benchmark::kMicrosecond);

void BM_LogPosterior(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const optimizer::FitProblem p = optimizer::make_fit_problem(s, optimizer::fit_configuration(s, ""));
  const std::vector<double> x = optimizer::initial_values(p);
  optimizer::Workspace ws = optimizer::make_workspace(p);
  for (auto _ : state) {
    uncertainty::Evaluation ev = inference::log_posterior(p, x.data(), ws);
    benchmark::DoNotOptimize(ev);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_LogPosterior)->Unit(benchmark::kMicrosecond);

void BM_DerivedValues(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const optimizer::FitProblem p = optimizer::make_fit_problem(s, optimizer::fit_configuration(s, ""));
  const std::vector<double> x = optimizer::initial_values(p);
  std::vector<double> out(inference::derived_names(p).size());
  optimizer::Workspace ws = optimizer::make_workspace(p);
  for (auto _ : state) {
    const bool ok = inference::derived_values(p, x.data(), out.data(), ws);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_DerivedValues)->Unit(benchmark::kMicrosecond);

}  // namespace

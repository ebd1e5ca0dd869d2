// The Monte Carlo on the IPTM 2018 test 3 (all of Table 3 sampled), beside a baseline measured in
// the same run (one bare edr::correct), so that results are compared as ratios:
// - one trial (sampling, correction, closing speed), corridor none and the paper's;
// - a whole run of 10^6 trials of one EDR on one thread, statistics included (the issue's
//   requirement: under 1 s), reported as trials per second;
// - the same on all threads.
#include <benchmark/benchmark.h>

#include <string>

#include "uncertainty/monte_carlo.h"
#include "tests/support/iptm.h"

namespace {

using namespace crashfit;

// The bundled scenario, in the source tree's scenarios/.
// EDR A only, so that one run is 10^6 trials of one EDR.
scenario::Scenario iptm_edr_a() {
  scenario::Scenario s = test::iptm_scenario();
  s.vehicles[0].edrs.resize(1);
  std::erase_if(s.uncertainty->inputs, [](const scenario::UncertainInput& u) {
    return u.kind == scenario::UncertainTarget::EdrPosition && u.edr != "A";
  });
  return s;
}

void BM_Baseline_Correct(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const edr::CorrectionInput in = edr::edr_correction_input(s, s.vehicles[0], s.vehicles[0].edrs[0]);
  const edr::CorrectionDef def = edr::correction_defaults();
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    edr::CorrectionResult r = edr::correct(in, def);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Baseline_Correct);

void BM_Trial(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const scenario::CorridorSpec corridor = state.range(0) != 0 ? scenario::paper_corridor() : scenario::CorridorSpec{};
  const uncertainty::Plan plan = uncertainty::make_plan(s, {corridor}, {}, edr::correction_defaults());
  std::uint64_t t = 0;
  for (auto _ : state) {
    uncertainty::TrialResult r = uncertainty::run_trial(plan, plan.runs[0], t++);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Trial)->Arg(0)->Arg(1)->ArgNames({"paper_corridor"});

// A full run: sampling, correction, accumulation into the mergeable statistics. items/s is trials
// per second.
void BM_Run(benchmark::State& state) {
  const scenario::Scenario s = iptm_edr_a();
  uncertainty::McConfig cfg;
  cfg.trials = static_cast<std::uint64_t>(state.range(0));
  cfg.threads = static_cast<unsigned>(state.range(1));
  cfg.corridors = {scenario::CorridorSpec{}};
  for (auto _ : state) {
    uncertainty::McResult r = uncertainty::run_monte_carlo(s, cfg);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_Run)
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->ArgNames({"trials", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

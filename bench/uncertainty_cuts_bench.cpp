// The selection cuts on the IPTM 2018 test 3, beside a baseline measured in the same run (one
// trajectory of the Chevy to rest from the best Δv of EDR A), so that results are compared as
// ratios:
// - one cut sample (sampling, eq. 67, the trajectory to rest, the residual);
// - a whole study of 10^4 samples on all threads (the requirement: under 10 s on two
//   cores), reported as samples per second.
#include <benchmark/benchmark.h>

#include <string>

#include "uncertainty/cuts.h"
#include "tests/support/iptm.h"

namespace {

using namespace crashfit;

void BM_Baseline_Trajectory(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const uncertainty::CutsPlan plan = uncertainty::make_cuts_plan(s);
  // EDR A's best Δv at the CG, (1.62, −6.17) mph, and its Δω, 194.2 deg/s (Table 5; Appendix 2).
  const sim::TrajectoryState y = sim::initial_state(sim::Vec2::Zero(), 0.0, sim::Vec2(0.726, -2.758), 3.389);
  for (auto _ : state) {
    sim::TrajectoryResult r = sim::simulate_trajectory(plan.model[0], y);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Baseline_Trajectory)->Unit(benchmark::kMillisecond);

void BM_CutSample(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const uncertainty::CutsPlan plan = uncertainty::make_cuts_plan(s);
  std::uint64_t i = 0;
  for (auto _ : state) {
    uncertainty::CutSample x = uncertainty::run_cut_sample(plan, i++);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_CutSample)->Unit(benchmark::kMillisecond);

void BM_Cuts10k(benchmark::State& state) {
  const scenario::Scenario s = test::iptm_scenario();
  const uncertainty::CutsPlan plan = uncertainty::make_cuts_plan(s);
  uncertainty::CutsConfig cfg;
  cfg.samples = 10000;
  for (auto _ : state) {
    uncertainty::CutsResult r = uncertainty::run_cuts(plan, cfg);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 10000);
}
BENCHMARK(BM_Cuts10k)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

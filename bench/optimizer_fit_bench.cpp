// The whole IPTM 2018 test 3 fit (optimizer/fit.h, the bundled [fit]): the search alone (DIRECT-L,
// then BOBYQA) and the search with the profiles (on every core; the result does not depend on the
// count). Issue 14's goals: <= 0.25 s and <= 1 s. Beside each, from the same run: `x_evaluations`,
// its time over (its evaluations × the median time of one evaluation at the initial values,
// measured in this run), the share of the fit that is not the event's physics (the NLopt
// bookkeeping, and for the profiles the threads' balance: the profiles of 5 parameters on 2 cores).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

#include "bench/median_us.h"
#include "optimizer/fit.h"
#include "optimizer/fit_problem.h"
#include "tests/support/iptm.h"

namespace {

using namespace crashfit;
using crashfit::bench::median_us;

struct Fixture {
  scenario::Scenario s = test::iptm_scenario();
  scenario::FitSpec spec = optimizer::fit_configuration(s, "");
  optimizer::FitProblem p = optimizer::make_fit_problem(s, spec);
  double evaluation_us = 0.0;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture f;
    optimizer::Workspace ws = optimizer::make_workspace(f.p);
    const std::vector<double> x = optimizer::initial_values(f.p);
    f.evaluation_us = median_us([&] { benchmark::DoNotOptimize(optimizer::evaluate(f.p, x.data(), ws)); }, 101);
    std::printf("calibration: IPTM fit evaluation at the initial values: median %.1f us\n", f.evaluation_us);
    return f;
  }();
  return f;
}

void fit_bench(benchmark::State& state, bool profiles) {
  const Fixture& f = fixture();
  optimizer::FitOptions o = optimizer::fit_options(f.spec);
  if (!profiles) o.profile = scenario::FitProfileMode::None;
  optimizer::FitResult r;
  for (auto _ : state) {
    r = optimizer::run_fit(f.p, o);
    benchmark::DoNotOptimize(r);
  }
  const double wall_s = r.wall_s + (profiles ? r.profile_wall_s : 0.0);
  const int evaluations = r.evaluations + (profiles ? r.profile_evaluations : 0);
  state.counters["evaluations"] = evaluations;
  state.counters["wall_s"] = wall_s;
  state.counters["x_evaluations"] = wall_s / (1e-6 * f.evaluation_us * evaluations);
}

void BM_Fit_Iptm_Search(benchmark::State& state) { fit_bench(state, false); }
BENCHMARK(BM_Fit_Iptm_Search)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Fit_Iptm_WithProfiles(benchmark::State& state) { fit_bench(state, true); }
BENCHMARK(BM_Fit_Iptm_WithProfiles)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

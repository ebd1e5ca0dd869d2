// One evaluation of the IPTM 2018 test 3 fit (optimizer/fit_problem.h) at the bundled [fit]'s
// initial values, as the search and the profiles make it ~6000 times a fit: the parameters set on
// a workspace's copy of the event model, the event simulated in place without paths or secondary
// contacts, the targets' residuals. Issue 14's goal: <= 150 us. Beside it, from the same run:
//   - `x_event`: its median over that of the event model alone as the evaluation runs it
//     (sim::simulate_event on the same model, parameters already set: the impact and the Chevy's
//     trajectory, the one its targets read), the overhead of setting the parameters and the
//     residuals;
//   - the same evaluation from the fitted scenario (apply_parameters: a copy of the scenario and
//     the whole validation for every evaluation, as the fit did before the event model),
//     BM_FitEvaluation_FromScenario, for what building the model once saves.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include <cstdio>
#include <vector>

#include "optimizer/fit.h"
#include "optimizer/fit_problem.h"
#include "bench/median_us.h"
#include "tests/support/iptm.h"

namespace {

using namespace crashfit;

using crashfit::bench::median_us;

struct Fixture {
  scenario::Scenario s = test::iptm_scenario();
  optimizer::FitProblem p = optimizer::make_fit_problem(s, optimizer::fit_configuration(s, ""));
  std::vector<double> x = optimizer::initial_values(p);
  double evaluation_us = 0.0, event_us = 0.0, scenario_us = 0.0;
  double err_m = 0.0, err_deg = 0.0;  // the Chevy's rest against rtol = atol = 1e-10
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture f;
    optimizer::Workspace ws = optimizer::make_workspace(f.p);
    f.evaluation_us = median_us([&] { benchmark::DoNotOptimize(optimizer::evaluate(f.p, f.x.data(), ws)); }, 201);
    optimizer::set_parameters(f.p, f.x.data(), ws.model);
    sim::EventDef def = sim::event_defaults();
    def.check_secondary_contacts = false;
    def.trajectories = {true, false};  // the targets read the Chevy's rest (and the impact point)
    f.event_us = median_us([&] { sim::simulate_event(ws.model, def, ws.event); benchmark::DoNotOptimize(ws.event); }, 201);
    sim::EventModel tight = ws.model;
    for (auto& t : tight.trajectory) t.def.rtol = t.def.atol = 1e-10;
    const sim::EventResult ref = sim::simulate_event(tight, def);
    const sim::TrajectoryResult &a = ws.event.vehicles[0].trajectory, &b = ref.vehicles[0].trajectory;
    f.err_m = (a.rest_position_W_m - b.rest_position_W_m).norm();
    f.err_deg = std::abs(a.rest_heading_rad - b.rest_heading_rad) * 180.0 / std::numbers::pi;
    scenario::Scenario fitted;
    sim::EventResult e;
    f.scenario_us = median_us([&] { benchmark::DoNotOptimize(optimizer::evaluate(f.p, f.x, &fitted, &e)); }, 101);
    std::printf("calibration: IPTM fit evaluation: median %.1f us (issue 14: <= 150 us) = %.3f x the event model alone "
                "(%.1f us); from the fitted scenario instead (copy, validation, paths, contacts): %.1f us (%.2f x); the "
                "Chevy's rest against rtol = atol = 1e-10: %.2e m, %.2e deg\n",
                f.evaluation_us, f.evaluation_us / f.event_us, f.event_us, f.scenario_us, f.scenario_us / f.evaluation_us,
                f.err_m, f.err_deg);
    return f;
  }();
  return f;
}

void BM_FitEvaluation_Iptm(benchmark::State& state) {
  const Fixture& f = fixture();
  optimizer::Workspace ws = optimizer::make_workspace(f.p);
  for (auto _ : state) benchmark::DoNotOptimize(optimizer::evaluate(f.p, f.x.data(), ws));
  state.counters["x_event"] = f.evaluation_us / f.event_us;
  state.counters["x_from_scenario"] = f.scenario_us / f.evaluation_us;
  state.counters["err_m"] = f.err_m;
  state.counters["err_deg"] = f.err_deg;
}
BENCHMARK(BM_FitEvaluation_Iptm)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_FitEvaluation_FromScenario(benchmark::State& state) {
  const Fixture& f = fixture();
  scenario::Scenario fitted;
  sim::EventResult e;
  for (auto _ : state) benchmark::DoNotOptimize(optimizer::evaluate(f.p, f.x, &fitted, &e));
}
BENCHMARK(BM_FitEvaluation_FromScenario)->Unit(benchmark::kMicrosecond);

}  // namespace

// A spin-out to rest (about 3 s of motion, all four wheels locked) integrated by CVODE with the
// default settings, beside a classical fixed-step RK4 on the same right-hand side whose step is
// chosen, in the same run, so that its rest position is as accurate as asked:
//   - RK4 at 1 mm: the largest step (from a geometric ladder) whose rest position is within 1 mm of
//     a tight CVODE reference (rtol 1e-12), and the next smaller step too;
//   - RK4 at CVODE's accuracy: the same, with the target the error of the default CVODE run.
// and CVODE at the loosest tolerance that still lands within 1 mm, the like-for-like partner of
// RK4 at 1 mm. The counter `x_cvode` on each RK4 benchmark is its median time over that of its
// CVODE partner (RK4 at 1 mm over CVODE at 1 mm; RK4 at the defaults' accuracy over CVODE with the
// defaults), both timed in the calibration of this run; `rhs` is the RHS evaluations per
// trajectory; `err_m` the rest-position error against the reference. The RK4 runs record no path
// samples; BM_Cvode_SpinOutToRest_NoSamples shows what the 0.01 s samples cost CVODE.
//
// The IPTM 2018 test 3 event (scenarios/iptm-2018-test3.toml, issue 14), from the impulse model's
// post-impact states of the bundled scenario:
//   - BM_Cvode_IptmChevyLockedToRest: the Chevy with all four wheels locked (issue 14's goal
//     <= 30 us);
//   - BM_Cvode_IptmChevyBundledToRest: the Chevy with the bundled wheels (free, right rear locked);
//   - BM_Cvode_IptmBothToRest: the Chevy and the Buick with the bundled wheels, the trajectories
//     of one event evaluation;
//   - BM_SimulateEvent_Iptm: one whole event from the scenario as `crashfit simulate` runs it
//     (sim::simulate_event: validation into the event model, the impulse stage, both trajectories
//     with their paths, the secondary-contact check);
//   - BM_SimulateEventModel_Iptm: the event as an evaluation of the fit runs it: the event model
//     validated once, simulated in place without paths or secondary contacts, issue 14's goal
//     <= 150 us. Its `x_trajectories` is its median over the two trajectories without their paths.
// Each prints, from the calibration of this run: `rhs` and `steps` per run; `x_rhs`, its median
// time over (RHS evaluations x the median time of one RHS evaluation of the same model), the limit
// issue 14 measures CVODE against; `err_m` and `err_deg`, the rest pose's distance from the same
// case run at rtol = atol = 1e-10 (issue 14: within 0.01 ft = 3.05 mm and 0.1 deg).
// BM_SimulateEvent_Iptm's `x_trajectories` is its median over that of BM_Cvode_IptmBothToRest.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sim/event.h"
#include "sim/impact_stage.h"
#include "sim/scenario_trajectory.h"
#include "sim/trajectory.h"
#include "bench/median_us.h"
#include "tests/support/iptm.h"

namespace {

using crashfit::sim::TrajectoryModel;
using crashfit::sim::TrajectoryResult;
using crashfit::sim::TrajectoryState;
using crashfit::sim::Vec2;
namespace sim = crashfit::sim;

constexpr double kDeg = std::numbers::pi / 180.0;

// 1500 kg, 2500 kg·m², WB 2.7 m (CG 1.2 m behind the front axle), tracks 1.55 m, μ = 0.75, all
// wheels locked; 22 m/s forward, 4 m/s to the right, 120 deg/s: rest after 3.06 s, 35.9 m, 208°.
TrajectoryModel spin_model() {
  TrajectoryModel m;
  m.mass_kg = 1500.0;
  m.yaw_inertia_kgm2 = 2500.0;
  m.wheels = crashfit::vehicle::wheel_layout(1500.0, 2.7, 1.2, 1.55, 1.55, 0.55);
  for (auto& w : m.wheel_params) w.mode = crashfit::tire::WheelMode::Locked;
  m.road.mu = 0.75;
  return m;
}
TrajectoryState spin_state() { return sim::initial_state(Vec2(3.0, -2.0), 20 * kDeg, Vec2(22.0, 4.0), 120 * kDeg); }

struct Rk4Rest {
  Vec2 r_W = Vec2::Zero();
  double t = 0.0;
  long rhs = 0;
};

// Classical RK4 with a fixed step h until the rest function falls through 0 (located by linear
// interpolation between the two steps around it).
Rk4Rest rk4_to_rest(const TrajectoryModel& m, const TrajectoryState& y0, double h) {
  const sim::WheelMu mu = sim::wheel_mu(m, y0);
  TrajectoryState y = y0;
  double t = 0.0, g = sim::rest_function(m.def, y);
  long rhs = 0;
  while (t < m.def.t_max_s) {
    const TrajectoryState k1 = sim::trajectory_rhs(m, mu, y);
    const TrajectoryState k2 = sim::trajectory_rhs(m, mu, y + 0.5 * h * k1);
    const TrajectoryState k3 = sim::trajectory_rhs(m, mu, y + 0.5 * h * k2);
    const TrajectoryState k4 = sim::trajectory_rhs(m, mu, y + h * k3);
    rhs += 4;
    const TrajectoryState y1 = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const double g1 = sim::rest_function(m.def, y1);
    if (g1 <= 0.0) {
      const double f = g / (g - g1);
      const TrajectoryState yr = y + f * (y1 - y);
      return {Vec2(yr[sim::kStateX], yr[sim::kStateY]), t + f * h, rhs};
    }
    y = y1;
    g = g1;
    t += h;
  }
  return {Vec2(y[sim::kStateX], y[sim::kStateY]), t, rhs};
}

using crashfit::bench::median_us;

// The median time of one RHS evaluation of a model at a state, ns (batches of 1000).
double rhs_ns(const TrajectoryModel& m, const TrajectoryState& y0) {
  const sim::WheelMu mu = sim::wheel_mu(m, y0);
  TrajectoryState y = y0;
  return 1e3 * median_us(
                   [&] {
                     for (int i = 0; i < 1000; ++i) {
                       benchmark::DoNotOptimize(y);
                       TrajectoryState d = sim::trajectory_rhs(m, mu, y);
                       benchmark::DoNotOptimize(d);
                     }
                   },
                   101) /
         1000.0;
}

struct Calibration {
  Vec2 reference_W = Vec2::Zero();
  double cvode_err_m = 0.0;
  long cvode_rhs = 0, cvode_steps = 0;
  double rtol_1mm = 0.0, cvode_1mm_err = 0.0;  // the loosest CVODE tolerance for 1 mm
  long cvode_1mm_rhs = 0;
  double h_1mm = 0.0, err_1mm = 0.0;
  double h_match = 0.0, err_match = 0.0;
  double cvode_us = 0.0, cvode_1mm_us = 0.0, rk4_1mm_us = 0.0, rk4_match_us = 0.0;
  double rhs_limit_us = 0.0;  // RHS evaluations of the default run × the median time of one
};

TrajectoryModel with_tolerance(double rtol) {
  TrajectoryModel m = spin_model();
  m.def.rtol = rtol;
  m.def.atol = rtol;
  return m;
}

// The loosest rtol (= atol) of 1e-3, 1e-4, ... for which it and the next tighter one land within
// `target` of the reference.
double cvode_rtol_for(const Vec2& ref, double target) {
  std::vector<double> ladder, errors;
  for (double rtol = 1e-3; rtol > 1e-11; rtol *= 0.1) {
    ladder.push_back(rtol);
    errors.push_back((sim::simulate_trajectory(with_tolerance(rtol), spin_state()).rest_position_W_m - ref).norm());
  }
  for (std::size_t i = 0; i + 1 < ladder.size(); ++i) {
    if (errors[i] <= target && errors[i + 1] <= target) return ladder[i];
  }
  return ladder.back();
}

// The largest step of the ladder 0.05·0.85^k s for which it and the next smaller step both land
// within `target` of the reference.
double rk4_step_for(const TrajectoryModel& m, const Vec2& ref, double target, double* err) {
  std::vector<double> ladder;
  for (double h = 0.05; h > 5e-6; h *= 0.85) ladder.push_back(h);
  std::vector<double> errors;
  for (double h : ladder) errors.push_back((rk4_to_rest(m, spin_state(), h).r_W - ref).norm());
  for (std::size_t i = 0; i + 1 < ladder.size(); ++i) {
    if (errors[i] <= target && errors[i + 1] <= target) {
      *err = errors[i];
      return ladder[i];
    }
  }
  *err = errors.back();
  return ladder.back();
}

const Calibration& calibration() {
  static const Calibration c = [] {
    Calibration c;
    const TrajectoryModel m = spin_model();
    TrajectoryModel tight = m;
    tight.def.rtol = 1e-12;
    tight.def.atol = 1e-14;
    c.reference_W = sim::simulate_trajectory(tight, spin_state()).rest_position_W_m;
    const TrajectoryResult r = sim::simulate_trajectory(m, spin_state());
    c.cvode_err_m = (r.rest_position_W_m - c.reference_W).norm();
    c.cvode_rhs = r.rhs_evaluations;
    c.cvode_steps = r.steps;
    c.rtol_1mm = cvode_rtol_for(c.reference_W, 1e-3);
    const TrajectoryModel loose = with_tolerance(c.rtol_1mm);
    const TrajectoryResult rl = sim::simulate_trajectory(loose, spin_state());
    c.cvode_1mm_err = (rl.rest_position_W_m - c.reference_W).norm();
    c.cvode_1mm_rhs = rl.rhs_evaluations;
    c.h_1mm = rk4_step_for(m, c.reference_W, 1e-3, &c.err_1mm);
    c.h_match = rk4_step_for(m, c.reference_W, std::max(c.cvode_err_m, 1e-12), &c.err_match);
    c.cvode_us = median_us([&] { benchmark::DoNotOptimize(sim::simulate_trajectory(m, spin_state())); }, 101);
    c.rhs_limit_us = 1e-3 * rhs_ns(m, spin_state()) * static_cast<double>(c.cvode_rhs);
    c.cvode_1mm_us = median_us([&] { benchmark::DoNotOptimize(sim::simulate_trajectory(loose, spin_state())); }, 101);
    c.rk4_1mm_us = median_us([&] { benchmark::DoNotOptimize(rk4_to_rest(m, spin_state(), c.h_1mm)); }, 101);
    c.rk4_match_us = median_us([&] { benchmark::DoNotOptimize(rk4_to_rest(m, spin_state(), c.h_match)); }, 21);
    std::printf("calibration: CVODE (defaults) rest-position error %.2e m (%ld steps, %ld RHS); CVODE for 1 mm: "
                "rtol = atol = %.0e (error %.2e m, %ld RHS); RK4 step for 1 mm %.3g ms (error %.2e m), for the "
                "defaults' accuracy %.3g ms (error %.2e m)\n",
                c.cvode_err_m, c.cvode_steps, c.cvode_rhs, c.rtol_1mm, c.cvode_1mm_err, c.cvode_1mm_rhs, 1e3 * c.h_1mm,
                c.err_1mm, 1e3 * c.h_match, c.err_match);
    std::printf("calibration: spin-out, CVODE (defaults): median %.1f us = %.2f x RHS x evaluations (%.1f us; issue "
                "14: <= 40 us and within 3 x)\n",
                c.cvode_us, c.cvode_us / c.rhs_limit_us, c.rhs_limit_us);
    std::printf("calibration medians: CVODE (defaults) %.1f us; CVODE (1 mm) %.1f us; RK4 (1 mm) %.1f us = %.2f x "
                "CVODE (1 mm) = %.2f x CVODE (defaults); RK4 (defaults' accuracy) %.1f us = %.2f x CVODE (defaults)\n",
                c.cvode_us, c.cvode_1mm_us, c.rk4_1mm_us, c.rk4_1mm_us / c.cvode_1mm_us, c.rk4_1mm_us / c.cvode_us,
                c.rk4_match_us, c.rk4_match_us / c.cvode_us);
    return c;
  }();
  return c;
}

// The trajectory from y0 to rest once per iteration of `state`; the RHS evaluations of a run.
long cvode_to_rest(benchmark::State& state, const TrajectoryModel& m, const TrajectoryState& y0) {
  long rhs = 0;
  for (auto _ : state) {
    TrajectoryResult r = sim::simulate_trajectory(m, y0);
    rhs = r.rhs_evaluations;
    benchmark::DoNotOptimize(r);
  }
  return rhs;
}

void BM_Cvode_SpinOutToRest(benchmark::State& state) {
  const Calibration& c = calibration();
  const TrajectoryModel m = spin_model();
  const TrajectoryState y0 = spin_state();
  state.counters["rhs"] = static_cast<double>(cvode_to_rest(state, m, y0));
  state.counters["err_m"] = c.cvode_err_m;
  state.counters["x_rhs"] = c.cvode_us / c.rhs_limit_us;  // issue 14: within 3x
}
BENCHMARK(BM_Cvode_SpinOutToRest)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The same without path samples (TrajectoryDef::record_path = false): the cost of the 0.01 s
// samples.
void BM_Cvode_SpinOutToRest_NoSamples(benchmark::State& state) {
  TrajectoryModel m = spin_model();
  m.def.record_path = false;
  const TrajectoryState y0 = spin_state();
  state.counters["rhs"] = static_cast<double>(cvode_to_rest(state, m, y0));
}
BENCHMARK(BM_Cvode_SpinOutToRest_NoSamples)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// CVODE at the loosest tolerance that still lands within 1 mm (the like-for-like partner of RK4 at
// 1 mm).
void BM_Cvode_SpinOutToRest_1mm(benchmark::State& state) {
  const Calibration& c = calibration();
  const TrajectoryModel m = with_tolerance(c.rtol_1mm);
  const TrajectoryState y0 = spin_state();
  state.counters["rhs"] = static_cast<double>(cvode_to_rest(state, m, y0));
  state.counters["rtol"] = c.rtol_1mm;
  state.counters["err_m"] = c.cvode_1mm_err;
}
BENCHMARK(BM_Cvode_SpinOutToRest_1mm)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void rk4_bench(benchmark::State& state, double h, double err, double ratio) {
  const TrajectoryModel m = spin_model();
  const TrajectoryState y0 = spin_state();
  long rhs = 0;
  for (auto _ : state) {
    Rk4Rest r = rk4_to_rest(m, y0, h);
    rhs = r.rhs;
    benchmark::DoNotOptimize(r);
  }
  state.counters["rhs"] = static_cast<double>(rhs);
  state.counters["h_ms"] = 1e3 * h;
  state.counters["err_m"] = err;
  state.counters["x_cvode"] = ratio;
}

void BM_Rk4_SpinOutToRest_1mm(benchmark::State& state) {
  const Calibration& c = calibration();
  rk4_bench(state, c.h_1mm, c.err_1mm, c.rk4_1mm_us / c.cvode_1mm_us);
}
BENCHMARK(BM_Rk4_SpinOutToRest_1mm)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_Rk4_SpinOutToRest_CvodeAccuracy(benchmark::State& state) {
  const Calibration& c = calibration();
  rk4_bench(state, c.h_match, c.err_match, c.rk4_match_us / c.cvode_us);
}
BENCHMARK(BM_Rk4_SpinOutToRest_CvodeAccuracy)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// One right-hand side evaluation (the unit the RHS counts are in).
void BM_TrajectoryRhs(benchmark::State& state) {
  const TrajectoryModel m = spin_model();
  TrajectoryState y = spin_state();
  const sim::WheelMu mu = sim::wheel_mu(m, y);
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    TrajectoryState d = sim::trajectory_rhs(m, mu, y);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_TrajectoryRhs);

// --- The IPTM 2018 test 3 event ---

namespace scenario = crashfit::scenario;

struct IptmRun {
  TrajectoryModel model;
  TrajectoryState y0;
};

// The bundled scenario, and each vehicle's model and post-impact state as sim::simulate_event
// builds them: the pre-impact pose, the impulse model's velocities.
struct Iptm {
  scenario::Scenario s;
  IptmRun chevy, chevy_locked, buick;
};

const Iptm& iptm() {
  static const Iptm c = [] {
    Iptm c;
    c.s = crashfit::test::iptm_scenario();
    const sim::ImpactStage st = sim::run_impact_stage(c.s, sim::impact_stage_defaults());
    auto run_of = [&](const scenario::VehicleSpec& v, const sim::BodyState& pre, const sim::BodyImpact& post) {
      const Vec2 v_B = crashfit::geom::to_B(pre.heading_rad, post.v_W_post_mps);
      return IptmRun{sim::trajectory_model_of(c.s, v),
                     sim::initial_state(pre.r_W_m, pre.heading_rad, v_B, post.yaw_rate_post_radps)};
    };
    c.chevy = run_of(*st.vehicle_1, st.input.state_1, st.result.body_1);
    c.buick = run_of(*st.vehicle_2, st.input.state_2, st.result.body_2);
    c.chevy_locked = c.chevy;
    for (auto& w : c.chevy_locked.model.wheel_params) w = {.mode = crashfit::tire::WheelMode::Locked};
    return c;
  }();
  return c;
}

TrajectoryModel at_tolerance(TrajectoryModel m, double tol) {
  m.def.rtol = tol;
  m.def.atol = tol;
  return m;
}

double rhs_ns(const IptmRun& r) { return rhs_ns(r.model, r.y0); }

struct IptmFigures {
  long rhs = 0, steps = 0;
  double us = 0.0, no_path_us = 0.0, rhs_ns = 0.0, x_rhs = 0.0, err_m = 0.0, err_deg = 0.0;
};

TrajectoryModel without_path(TrajectoryModel m) {
  m.def.record_path = false;
  return m;
}

// One or two runs to rest: their work, their median time, the limit and the rest-pose errors
// against rtol = atol = 1e-10.
IptmFigures figures(const char* name, std::initializer_list<const IptmRun*> runs) {
  IptmFigures f;
  double limit_us = 0.0;
  for (const IptmRun* r : runs) {
    const TrajectoryResult a = sim::simulate_trajectory(r->model, r->y0);
    const TrajectoryResult ref = sim::simulate_trajectory(at_tolerance(r->model, 1e-10), r->y0);
    f.rhs += a.rhs_evaluations;
    f.steps += a.steps;
    f.err_m = std::max(f.err_m, (a.rest_position_W_m - ref.rest_position_W_m).norm());
    f.err_deg = std::max(f.err_deg, std::abs(a.rest_heading_rad - ref.rest_heading_rad) / kDeg);
    const double ns = rhs_ns(*r);
    f.rhs_ns = std::max(f.rhs_ns, ns);
    limit_us += 1e-3 * ns * static_cast<double>(a.rhs_evaluations);
  }
  f.us = median_us(
      [&] {
        for (const IptmRun* r : runs) benchmark::DoNotOptimize(sim::simulate_trajectory(r->model, r->y0));
      },
      201);
  std::vector<TrajectoryModel> bare;
  for (const IptmRun* r : runs) bare.push_back(without_path(r->model));
  f.no_path_us = median_us(
      [&] {
        std::size_t i = 0;
        for (const IptmRun* r : runs) benchmark::DoNotOptimize(sim::simulate_trajectory(bare[i++], r->y0));
      },
      201);
  f.x_rhs = f.us / limit_us;
  std::printf("calibration: %s: median %.1f us (%.1f us without the path), %ld steps, %ld RHS; RHS %.1f ns, RHS x "
              "evaluations %.1f us (%.2f x; %.2f x without the path); rest pose against rtol = atol = 1e-10: "
              "%.2e m, %.2e deg\n",
              name, f.us, f.no_path_us, f.steps, f.rhs, f.rhs_ns, limit_us, f.x_rhs, f.no_path_us / limit_us, f.err_m,
              f.err_deg);
  return f;
}

struct IptmCalibration {
  IptmFigures locked, bundled, both;
  double event_us = 0.0, event_err_m = 0.0, event_err_deg = 0.0;
  double model_us = 0.0;  // the event model, as an evaluation runs it
};

// The bundled event as the fit evaluates it: its model without paths, no secondary contacts.
struct IptmEventModel {
  sim::EventModel model;
  sim::EventDef def;
};
const IptmEventModel& iptm_event_model() {
  static const IptmEventModel m = [] {
    IptmEventModel m{sim::make_event_model(iptm().s), sim::event_defaults()};
    for (auto& t : m.model.trajectory) t.def.record_path = false;
    m.def.check_secondary_contacts = false;
    return m;
  }();
  return m;
}

const IptmCalibration& iptm_calibration() {
  static const IptmCalibration c = [] {
    const Iptm& e = iptm();
    IptmCalibration c;
    c.locked = figures("IPTM Chevy, all locked", {&e.chevy_locked});
    c.bundled = figures("IPTM Chevy, bundled wheels", {&e.chevy});
    c.both = figures("IPTM Chevy and Buick, bundled wheels", {&e.chevy, &e.buick});
    const sim::EventResult ev = sim::simulate_event(e.s);
    scenario::Scenario tight = e.s;
    tight.trajectory.rtol = 1e-10;
    tight.trajectory.atol = 1e-10;
    const sim::EventResult ref = sim::simulate_event(tight);
    for (std::size_t k = 0; k < ev.vehicles.size(); ++k) {
      const TrajectoryResult &a = ev.vehicles[k].trajectory, &b = ref.vehicles[k].trajectory;
      c.event_err_m = std::max(c.event_err_m, (a.rest_position_W_m - b.rest_position_W_m).norm());
      c.event_err_deg = std::max(c.event_err_deg, std::abs(a.rest_heading_rad - b.rest_heading_rad) / kDeg);
    }
    c.event_us = median_us([&] { benchmark::DoNotOptimize(sim::simulate_event(e.s)); }, 201);
    std::printf("calibration: IPTM event (simulate_event): median %.1f us = %.2f x its two trajectories; rest "
                "poses against rtol = atol = 1e-10: %.2e m, %.2e deg\n",
                c.event_us, c.event_us / c.both.us, c.event_err_m, c.event_err_deg);
    const IptmEventModel& m = iptm_event_model();
    sim::EventResult out;
    c.model_us = median_us([&] { sim::simulate_event(m.model, m.def, out); benchmark::DoNotOptimize(out); }, 201);
    std::printf("calibration: IPTM event model, as an evaluation runs it: median %.1f us = %.2f x its two trajectories "
                "without paths (issue 14: <= 150 us)\n",
                c.model_us, c.model_us / c.both.no_path_us);
    return c;
  }();
  return c;
}

void put(benchmark::State& state, const IptmFigures& f) {
  state.counters["rhs"] = static_cast<double>(f.rhs);
  state.counters["steps"] = static_cast<double>(f.steps);
  state.counters["x_rhs"] = f.x_rhs;
  state.counters["err_m"] = f.err_m;
  state.counters["err_deg"] = f.err_deg;
}

void BM_Cvode_IptmChevyLockedToRest(benchmark::State& state) {
  const IptmCalibration& c = iptm_calibration();
  const IptmRun& r = iptm().chevy_locked;
  cvode_to_rest(state, r.model, r.y0);
  put(state, c.locked);
}
BENCHMARK(BM_Cvode_IptmChevyLockedToRest)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_Cvode_IptmChevyBundledToRest(benchmark::State& state) {
  const IptmCalibration& c = iptm_calibration();
  const IptmRun& r = iptm().chevy;
  cvode_to_rest(state, r.model, r.y0);
  put(state, c.bundled);
}
BENCHMARK(BM_Cvode_IptmChevyBundledToRest)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_Cvode_IptmBothToRest(benchmark::State& state) {
  const IptmCalibration& c = iptm_calibration();
  const Iptm& e = iptm();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::simulate_trajectory(e.chevy.model, e.chevy.y0));
    benchmark::DoNotOptimize(sim::simulate_trajectory(e.buick.model, e.buick.y0));
  }
  put(state, c.both);
}
BENCHMARK(BM_Cvode_IptmBothToRest)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_SimulateEvent_Iptm(benchmark::State& state) {
  const IptmCalibration& c = iptm_calibration();
  const Iptm& e = iptm();
  for (auto _ : state) benchmark::DoNotOptimize(sim::simulate_event(e.s));
  state.counters["x_trajectories"] = c.event_us / c.both.us;
  state.counters["err_m"] = c.event_err_m;
  state.counters["err_deg"] = c.event_err_deg;
}
BENCHMARK(BM_SimulateEvent_Iptm)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_SimulateEventModel_Iptm(benchmark::State& state) {
  const IptmCalibration& c = iptm_calibration();
  const IptmEventModel& m = iptm_event_model();
  sim::EventResult out;
  for (auto _ : state) {
    sim::simulate_event(m.model, m.def, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["x_trajectories"] = c.model_us / c.both.no_path_us;
  state.counters["err_m"] = c.event_err_m;
  state.counters["err_deg"] = c.event_err_deg;
}
BENCHMARK(BM_SimulateEventModel_Iptm)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

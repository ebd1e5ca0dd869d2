// The trajectory to rest, against closed forms and invariants: locked slides, a pure spin,
// rolling coast-down, friction zones, energy, mirror symmetry, convergence, an independent RK4,
// the IPTM 2018 test 3 Chevy, the no-allocation property of the right-hand side and the solver
// failure path. Each tolerance has the measured value beside it.
#include "sim/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

#include "geom/polygon.h"
#include "units/input_error.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/defaults.h"
#include "tests/support/trajectory_cars.h"

namespace crashfit::sim {
namespace sim_trajectory_test {

using namespace test::trajectory_cars;

// A spin-out: heading 20°, 22 m/s forward and 4 m/s to the right, yawing at 120 deg/s.
TrajectoryState spin_out() { return initial_state(Vec2(3.0, -2.0), 20 * kDeg, Vec2(22.0, 4.0), 120 * kDeg); }

// Front wheels locked, rear wheels rolling (the rear right one steered 5° by the impact).
std::array<WheelParams, 4> mixed_wheels() {
  std::array<WheelParams, 4> w = {mode(WheelMode::Locked), mode(WheelMode::Locked), mode(WheelMode::FreeRolling),
                                 mode(WheelMode::FreeRolling)};
  w[RR].steer_rad = 5 * kDeg;
  w[RL].extra_drag = 0.05;
  return w;
}

// A locked slide straight ahead stops after v0²/(2μg) in v0/(μg): all four forces are −μ·Fz·x̂,
// summing to −μ·m·g whatever the load distribution, so the load transfer does not change it.
void locked_slide(vehicle::LoadTransfer lt, const char* label) {
  const double mu = 0.75, v0 = 25.0, heading = 30 * kDeg;
  TrajectoryModel m = car(mu, WheelMode::Locked);
  m.def.load_transfer = lt;
  const TrajectoryResult r = simulate_trajectory(m, initial_state(Vec2(1.0, 2.0), heading, Vec2(v0, 0.0), 0.0));
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
  const double d = v0 * v0 / (2 * mu * kG), t = v0 / (mu * kG);
  std::printf("[ measured ] locked slide (%s): %.6f m (closed form %.6f, %+.2e rel), %.6f s (closed form %.6f, "
              "%+.2e rel), rotation %.2e rad, %ld steps, %ld RHS\n",
              label, r.cg_displacement_m, d, r.cg_displacement_m / d - 1, r.time_to_rest_s, t,
              r.time_to_rest_s / t - 1, r.total_rotation_rad, r.steps, r.rhs_evaluations);
  EXPECT_NEAR(r.cg_displacement_m / d, 1.0, 1e-3);  // measured +5.2e-7 (both)
  EXPECT_NEAR(r.time_to_rest_s / t, 1.0, 1e-3);     // measured −7.0e-4: the run stops at the rest
                                                    // speed 0.02 m/s, (0.02/7.35) s before v = 0
  // The missing time is the rest threshold's: (v0 − v_rest)/(μg) is met much more closely (the
  // rest, +1.0e-4, is the tire regularisation: ε²/(2μg)·(1/v_rest − 1/v0) = 0.34 ms).
  EXPECT_NEAR(r.time_to_rest_s / ((v0 - m.def.rest_speed_mps) / (mu * kG)), 1.0, 2e-4);  // measured +1.0e-4
  EXPECT_NEAR(r.path_length_m, r.cg_displacement_m, 1e-6 * d);
  EXPECT_NEAR(std::atan2(r.rest_position_W_m.y() - 2.0, r.rest_position_W_m.x() - 1.0), heading, 1e-9);
  EXPECT_NEAR(r.total_rotation_rad, 0.0, 1e-9);
}

// Every default of TrajectoryDef is its in-class value and what trajectory_defaults() returns.
TEST(TrajectoryDefaults, InClassValuesAreTheDocumentedDefaults) {
  using test::expect_default;
  const TrajectoryDef in_class{}, fn = trajectory_defaults();
  expect_default(in_class.rtol, fn.rtol, 1e-8, "rtol");
  expect_default(in_class.atol, fn.atol, 1e-8, "atol");
  expect_default(in_class.t_max_s, fn.t_max_s, 30.0, "t_max_s");
  expect_default(in_class.output_interval_s, fn.output_interval_s, 0.01, "output_interval_s");
  expect_default(in_class.max_step_s, fn.max_step_s, 0.02, "max_step_s");
  expect_default(in_class.rest_speed_mps, fn.rest_speed_mps, 0.02, "rest_speed_mps");
  EXPECT_NEAR(in_class.rest_yaw_rate_radps, 0.2 * std::numbers::pi / 180.0, 1e-18);  // 0.2 deg/s
  expect_default(in_class.rest_yaw_rate_radps, fn.rest_yaw_rate_radps, in_class.rest_yaw_rate_radps, "rest_yaw_rate");
  expect_default(in_class.max_steps, fn.max_steps, 20000L, "max_steps");
  expect_default(in_class.method, fn.method, TrajectoryMethod::Adams, "method");
  expect_default(in_class.max_order, fn.max_order, 0, "max_order");
  expect_default(in_class.record_steps, fn.record_steps, false, "record_steps");
  expect_default(in_class.record_path, fn.record_path, true, "record_path");
  expect_default(in_class.load_transfer, fn.load_transfer, vehicle::LoadTransfer::Static, "load_transfer");
  expect_default(in_class.load_transfer_tolerance, fn.load_transfer_tolerance, 1e-9, "load_transfer_tolerance");
  expect_default(in_class.load_transfer_max_iterations, fn.load_transfer_max_iterations, 30,
                 "load_transfer_max_iterations");
}

TEST(Trajectory, LockedStraightSlideStopsAtTheClosedForm) { locked_slide(vehicle::LoadTransfer::Static, "static loads"); }
TEST(Trajectory, LockedStraightSlideWithLoadTransfer) {
  locked_slide(vehicle::LoadTransfer::QuasiStatic, "load transfer");
}

// Pure spin of a locked vehicle with the CG midway between the axles and equal tracks: the four
// patches are at the same distance ρ = |r_i| and move at ω·ρ perpendicular to r_i, so each force
// is μ·Fz_i against that motion. The forces cancel (the CG stays put) and the moment is
// M = Σ μ·Fz_i·ρ = μ·m·g·ρ, constant; so ω falls linearly and the total rotation is I·ω0²/(2M).
TEST(Trajectory, LockedPureSpinStopsAtTheClosedFormAngle) {
  const double mu = 0.7, omega0 = 6.0;
  TrajectoryModel m = car(mu, WheelMode::Locked, 1.35);  // a = WB/2
  m.def.load_transfer = vehicle::LoadTransfer::QuasiStatic;  // a_CG = 0: no transfer either way
  const TrajectoryResult r = simulate_trajectory(m, initial_state(Vec2::Zero(), 0.3, Vec2::Zero(), omega0));
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
  const double rho = std::hypot(1.35, 0.775);
  const double M = mu * m.mass_kg * kG * rho;
  const double angle = m.yaw_inertia_kgm2 * omega0 * omega0 / (2 * M);
  std::printf("[ measured ] pure spin: %.6f rad (closed form %.6f, %+.2e rel), CG moved %.2e m, %.4f s "
              "(closed form %.4f)\n",
              r.total_rotation_rad, angle, r.total_rotation_rad / angle - 1, r.cg_displacement_m, r.time_to_rest_s,
              m.yaw_inertia_kgm2 * omega0 / M);
  // measured +8.0e-6: the regularisation's ε²/(2ρ²)·ln(ω0/ω_rest)·I/M, as predicted
  EXPECT_NEAR(r.total_rotation_rad / angle, 1.0, 1e-4);
  EXPECT_LT(r.cg_displacement_m, 1e-9);                  // measured 0
}

// Free rolling in a straight line: only the rolling resistance f_r·Fz acts, so the vehicle coasts
// v0²/(2·f_r·g).
TEST(Trajectory, FreeRollingCoastDownStopsAtTheRollingResistanceDistance) {
  const double v0 = 5.0;
  TrajectoryModel m = car(0.75, WheelMode::FreeRolling);
  m.def.t_max_s = 200.0;
  const double fr = m.tire.rolling_resistance;  // 0.01
  const TrajectoryResult r = simulate_trajectory(m, initial_state(Vec2::Zero(), -1.0, Vec2(v0, 0.0), 0.0));
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
  const double d = v0 * v0 / (2 * fr * kG);
  std::printf("[ measured ] coast-down: %.5f m (closed form %.5f, %+.2e rel) in %.3f s, %ld steps\n",
              r.cg_displacement_m, d, r.cg_displacement_m / d - 1, r.time_to_rest_s, r.steps);
  EXPECT_NEAR(r.cg_displacement_m / d, 1.0, 1e-3);  // measured +6.0e-6
  // Time to the rest speed: (v0 − v_rest)/(f_r·g).
  EXPECT_NEAR(r.time_to_rest_s / ((v0 - m.def.rest_speed_mps) / (fr * kG)), 1.0, 1e-3);  // measured +6.4e-5
  EXPECT_NEAR(r.total_rotation_rad, 0.0, 1e-9);
}

// Tire forces never point along the patch velocity, so the kinetic energy (translation and yaw)
// can only fall.
TEST(Trajectory, KineticEnergyNeverIncreases) {
  for (const auto lt : {vehicle::LoadTransfer::Static, vehicle::LoadTransfer::QuasiStatic}) {
    TrajectoryModel m = car(0.75, WheelMode::Locked);
    m.wheel_params = mixed_wheels();
    m.def.load_transfer = lt;
    const TrajectoryResult r = simulate_trajectory(m, spin_out());
    ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
    ASSERT_GT(r.path.size(), 100u);
    const double e0 = kinetic_energy(m, r.path.front());
    double worst = -1e300;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const double rise = kinetic_energy(m, r.path[i]) - kinetic_energy(m, r.path[i - 1]);
      worst = std::max(worst, rise);
      EXPECT_LE(rise, 1e-9 * e0) << "at t = " << r.path[i].t_s;  // measured: every step falls (max −0.98 J)
    }
    std::printf("[ measured ] energy (%s): %zu samples, largest step change %.3e J of %.3e J; rest after %.3f s, "
                "%.2f m, %.1f deg\n",
                lt == vehicle::LoadTransfer::Static ? "static" : "load transfer", r.path.size(), worst, e0,
                r.time_to_rest_s, r.path_length_m, r.total_rotation_rad / kDeg);
  }
}

// The mirror image of the initial state (Y, ψ, v_Y, ω negated), with left and right wheels
// swapped and steer angles negated, runs the mirror-image path.
TEST(Trajectory, MirroredInitialStateGivesTheMirroredPath) {
  TrajectoryModel m = car(0.75, WheelMode::Locked, 1.2, 1.55);
  m.wheel_params = mixed_wheels();
  m.def.load_transfer = vehicle::LoadTransfer::QuasiStatic;
  TrajectoryModel mm = m;
  mm.wheel_params = {m.wheel_params[FR], m.wheel_params[FL], m.wheel_params[RR], m.wheel_params[RL]};
  for (auto& w : mm.wheel_params) w.steer_rad = -w.steer_rad;
  const TrajectoryState y0 = spin_out();
  TrajectoryState y0m = y0;
  y0m[kStateY] = -y0[kStateY];
  y0m[kStateHeading] = -y0[kStateHeading];
  y0m[kStateVY] = -y0[kStateVY];
  y0m[kStateYawRate] = -y0[kStateYawRate];
  const TrajectoryResult r = simulate_trajectory(m, y0), rm = simulate_trajectory(mm, y0m);
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest);
  ASSERT_EQ(rm.status, TrajectoryStatus::AtRest);
  ASSERT_EQ(r.path.size(), rm.path.size());
  double worst = 0;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    worst = std::max(worst, std::abs(r.path[i].r_W_m.x() - rm.path[i].r_W_m.x()));
    worst = std::max(worst, std::abs(r.path[i].r_W_m.y() + rm.path[i].r_W_m.y()));
    worst = std::max(worst, std::abs(r.path[i].heading_rad + rm.path[i].heading_rad));
  }
  std::printf("[ measured ] mirror: largest difference %.2e (m or rad) over %zu samples; rest (%.4f, %.4f) m, "
              "%.3f deg\n",
              worst, r.path.size(), r.rest_position_W_m.x(), r.rest_position_W_m.y(), r.rest_heading_rad / kDeg);
  EXPECT_LT(worst, 1e-6);  // measured 1.5e-9
  EXPECT_NEAR(r.time_to_rest_s, rm.time_to_rest_s, 1e-9);
  EXPECT_NEAR(r.total_rotation_rad, -rm.total_rotation_rad, 1e-6);
}

// Rest poses converge as the tolerances tighten: the distance to a tight reference shrinks.
// The tire forces fade to zero below the slip-speed scale ε (tire.h); the rest thresholds sit at
// 2ε. As ε shrinks the rest pose converges: the spin-out's differences from a run at ε = 0.625 mm/s
// shrink with ε.
TEST(Trajectory, RestPoseConvergesAsTheTireRegularisationShrinks) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  m.def.rtol = 1e-10;
  m.def.atol = 1e-12;
  const auto run = [&](double eps) {
    TrajectoryModel me = m;
    me.tire.slip_speed_scale_mps = eps;
    me.def.rest_speed_mps = 2.0 * eps;
    me.def.rest_yaw_rate_radps = 2.0 * eps / 1.5;  // the same patch speed 1.5 m from the CG
    me.def.max_steps = 200000;
    const TrajectoryResult r = simulate_trajectory(me, spin_out());
    EXPECT_EQ(r.status, TrajectoryStatus::AtRest) << eps;
    return r;
  };
  const TrajectoryResult ref = run(0.000625);
  double previous = 1e300;
  for (double eps : {0.04, 0.02, 0.01, 0.005}) {
    const TrajectoryResult r = run(eps);
    const double err = (r.rest_position_W_m - ref.rest_position_W_m).norm() + 1.5 * std::abs(r.rest_heading_rad - ref.rest_heading_rad);
    std::printf("[ measured ] slip-speed scale %.4f m/s: rest-pose difference %.3e m\n", eps, err);
    EXPECT_LT(err, previous);
    previous = err;
  }
  EXPECT_LT(previous, 2e-5);  // measured 8.7e-6 m at 5 mm/s (2.7e-5 m at the default 10 mm/s)
}

TEST(Trajectory, RestPoseConvergesAsTolerancesTighten) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  const auto run = [&](double rtol) {
    TrajectoryModel mt = m;
    mt.def.rtol = rtol;
    mt.def.atol = 1e-2 * rtol;
    const TrajectoryResult r = simulate_trajectory(mt, spin_out());
    EXPECT_EQ(r.status, TrajectoryStatus::AtRest);
    return r;
  };
  const TrajectoryResult ref = run(1e-11);
  double previous = 1e300;
  for (double rtol : {1e-3, 1e-5, 1e-7, 1e-9}) {
    const TrajectoryResult r = run(rtol);
    const double err = (r.rest_position_W_m - ref.rest_position_W_m).norm() +
                       std::abs(r.rest_heading_rad - ref.rest_heading_rad);  // m + rad over ~2 m lever
    std::printf("[ measured ] rtol %.0e: rest-pose error %.3e (m + rad), %ld steps, %ld RHS\n", rtol, err, r.steps,
                r.rhs_evaluations);
    EXPECT_LT(err, previous);
    previous = err;
  }
  // The defaults (rtol 1e-6, atol 1e-8) against the reference.
  const TrajectoryResult d = simulate_trajectory(m, spin_out());
  const double pos = (d.rest_position_W_m - ref.rest_position_W_m).norm();
  const double head = std::abs(d.rest_heading_rad - ref.rest_heading_rad);
  std::printf("[ measured ] defaults: rest position %.3e m, heading %.3e deg from the reference\n", pos, head / kDeg);
  EXPECT_LT(pos, 1e-4);          // measured 2.9e-6 m
  EXPECT_LT(head, 0.01 * kDeg);  // measured 1.1e-5 deg
}

// A classical fixed-step RK4 on the same right-hand side (its own rest detection by linear
// interpolation of the rest function) agrees with CVODE.
struct Rk4Result {
  TrajectoryState y;
  double t = 0;
  long rhs = 0;
};
Rk4Result rk4_to_rest(const TrajectoryModel& m, const TrajectoryState& y0, double h) {
  const WheelMu mu = wheel_mu(m, y0);  // no zones here
  TrajectoryState y = y0;
  double t = 0, g = rest_function(m.def, y);
  long rhs = 0;
  while (t < m.def.t_max_s) {
    const TrajectoryState k1 = trajectory_rhs(m, mu, y);
    const TrajectoryState k2 = trajectory_rhs(m, mu, y + 0.5 * h * k1);
    const TrajectoryState k3 = trajectory_rhs(m, mu, y + 0.5 * h * k2);
    const TrajectoryState k4 = trajectory_rhs(m, mu, y + h * k3);
    rhs += 4;
    const TrajectoryState y1 = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double g1 = rest_function(m.def, y1);
    if (g1 <= 0) {
      const double f = g / (g - g1);
      return {y + f * (y1 - y), t + f * h, rhs};
    }
    y = y1;
    g = g1;
    t += h;
  }
  return {y, t, rhs};
}

TEST(Trajectory, IndependentRk4AgreesWithCvodeOnASpinOut) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  m.def.load_transfer = vehicle::LoadTransfer::QuasiStatic;
  const TrajectoryResult r = simulate_trajectory(m, spin_out());
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest);
  const Rk4Result k = rk4_to_rest(m, spin_out(), 2e-4);
  const double pos = (Vec2(k.y[kStateX], k.y[kStateY]) - r.rest_position_W_m).norm();
  const double head = std::abs(k.y[kStateHeading] - r.rest_heading_rad);
  std::printf("[ measured ] RK4 h = 0.2 ms vs CVODE: rest position %.3e m, heading %.3e deg, time %.3e s, path "
              "%.3e m; RK4 %ld RHS, CVODE %ld RHS\n",
              pos, head / kDeg, std::abs(k.t - r.time_to_rest_s), std::abs(k.y[kStatePath] - r.path_length_m), k.rhs,
              r.rhs_evaluations);
  EXPECT_LT(pos, 1e-4);          // measured 5.1e-6 m
  EXPECT_LT(head, 0.01 * kDeg);  // measured 1.5e-4 deg
  EXPECT_NEAR(k.t, r.time_to_rest_s, 1e-3);  // measured 2.2e-7 s
}

// The run ends at the rest root (not at t_max), the vehicle is held at rest there, and a run cut
// short by t_max says so.
TEST(Trajectory, RestIsReachedByTheRestRoot) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  const TrajectoryResult r = simulate_trajectory(m, spin_out());
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest);
  EXPECT_LT(r.time_to_rest_s, 0.5 * m.def.t_max_s);
  EXPECT_EQ(r.end.v_W_mps, Vec2::Zero());
  EXPECT_EQ(r.end.yaw_rate_radps, 0.0);
  EXPECT_EQ(r.path.back().t_s, r.time_to_rest_s);
  // The sample before the end is still moving faster than the rest thresholds allow.
  const PathSample& before = r.path[r.path.size() - 2];
  EXPECT_TRUE(before.v_W_mps.norm() > m.def.rest_speed_mps ||
              std::abs(before.yaw_rate_radps) > m.def.rest_yaw_rate_radps);
  // Output samples are at multiples of the output interval.
  EXPECT_NEAR(r.path[7].t_s, 0.07, 1e-12);
  // Every internal step on request: one sample per step, the last at the rest root; the output
  // interval does not change the steps.
  TrajectoryModel ms = m;
  ms.def.record_steps = true;
  ms.def.output_interval_s = 0.1;
  const TrajectoryResult rs = simulate_trajectory(ms, spin_out());
  EXPECT_TRUE(r.step_samples.empty());
  ASSERT_EQ(static_cast<long>(rs.step_samples.size()), rs.steps);  // measured 295 = 295
  EXPECT_EQ(rs.steps, r.steps);
  EXPECT_EQ(rs.step_samples.back().t_s, rs.time_to_rest_s);
  EXPECT_EQ(rs.rest_position_W_m, r.rest_position_W_m);
  for (std::size_t i = 1; i < rs.step_samples.size(); ++i) EXPECT_GT(rs.step_samples[i].t_s, rs.step_samples[i - 1].t_s);
  m.def.t_max_s = 0.5;
  const TrajectoryResult cut = simulate_trajectory(m, spin_out());
  EXPECT_EQ(cut.status, TrajectoryStatus::TimeLimit);
  EXPECT_DOUBLE_EQ(cut.end.t_s, 0.5);
  EXPECT_GT(cut.end.v_W_mps.norm(), 1.0);
  // A vehicle that starts at rest stays there.
  const TrajectoryResult still = simulate_trajectory(m, initial_state(Vec2(1, 1), 0.2, Vec2::Zero(), 0.0));
  EXPECT_EQ(still.status, TrajectoryStatus::AtRest);
  EXPECT_EQ(still.time_to_rest_s, 0.0);
}

// Sliding straight from asphalt (μ1) onto grass (μ2) whose edge is at X = d1: v1² = v0² − 2μ1·g·d1,
// then d2 = v1²/(2μ2·g). (The axles cross the edge one after the other: over the wheelbase the
// deceleration is g·(μ1·a + μ2·b)/WB, and v² falls by 2g·(μ1·a + μ2·b) over it, the same as for a
// point at the CG: the closed form holds exactly for the wheeled vehicle too.)
TEST(Trajectory, FrictionZoneSwitchesMuAtTheBoundary) {
  const double mu1 = 0.75, mu2 = 0.4, v0 = 20.0, d1 = 15.0;
  TrajectoryModel m = car(mu1, WheelMode::Locked);
  m.road.zones.push_back({"grass", {Vec2(d1, -50), Vec2(500, -50), Vec2(500, 50), Vec2(d1, 50)}, mu2});
  const TrajectoryResult r = simulate_trajectory(m, initial_state(Vec2::Zero(), 0.0, Vec2(v0, 0.0), 0.0));
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
  const double v1sq = v0 * v0 - 2 * mu1 * kG * d1;
  const double d = d1 + v1sq / (2 * mu2 * kG);
  std::printf("[ measured ] friction zone: %.5f m (closed form %.5f, %+.2e rel), %d crossings, %d restarts\n",
              r.rest_position_W_m.x(), d, r.rest_position_W_m.x() / d - 1, r.zone_crossings, r.solver_restarts);
  EXPECT_NEAR(r.rest_position_W_m.x() / d, 1.0, 5e-3);  // measured +9.6e-7
  EXPECT_EQ(r.zone_crossings, 4);
  EXPECT_GE(r.solver_restarts, 2);  // front axle, rear axle (each pair at one instant or two)
  // The same run on asphalt only stops much earlier.
  m.road.zones.clear();
  EXPECT_LT(simulate_trajectory(m, initial_state(Vec2::Zero(), 0.0, Vec2(v0, 0.0), 0.0)).rest_position_W_m.x(), d - 5);
}

// Across a 3 m strip of gravel (μ = 0.5) and out again onto asphalt: v² loses 2g·(μ_s − μ)·w more
// than on asphalt alone, so the stop is at D = v0²/(2μg) + (μ − μ_s)·w/μ.
TEST(Trajectory, FrictionZoneEntryAndExit) {
  const double mu = 0.75, mus = 0.5, v0 = 20.0, x0 = 8.0, w = 3.0;
  TrajectoryModel m = car(mu, WheelMode::Locked);
  m.road.zones.push_back({"gravel", {Vec2(x0, -50), Vec2(x0 + w, -50), Vec2(x0 + w, 50), Vec2(x0, 50)}, mus});
  const TrajectoryResult r = simulate_trajectory(m, initial_state(Vec2::Zero(), 0.0, Vec2(v0, 0.0), 0.0));
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest);
  const double d = v0 * v0 / (2 * mu * kG) + (mu - mus) * w / mu;
  std::printf("[ measured ] strip: %.5f m (closed form %.5f, %+.2e rel), %d crossings\n", r.rest_position_W_m.x(), d,
              r.rest_position_W_m.x() / d - 1, r.zone_crossings);
  EXPECT_NEAR(r.rest_position_W_m.x() / d, 1.0, 5e-3);  // measured +6.8e-7
  EXPECT_EQ(r.zone_crossings, 8);
}

// Where zones overlap, the one listed last wins; a wheel outside all zones has the road's μ.
TEST(Trajectory, LastListedZoneWins) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.road.zones.push_back({"big", {Vec2(-10, -10), Vec2(10, -10), Vec2(10, 10), Vec2(-10, 10)}, 0.3});
  m.road.zones.push_back({"front", {Vec2(0, -10), Vec2(10, -10), Vec2(10, 10), Vec2(0, 10)}, 0.5});
  const WheelMu mu = wheel_mu(m, initial_state(Vec2::Zero(), 0.0, Vec2::Zero(), 0.0));
  EXPECT_EQ(mu[FL], 0.5);
  EXPECT_EQ(mu[FR], 0.5);
  EXPECT_EQ(mu[RL], 0.3);
  EXPECT_EQ(mu[RR], 0.3);
  const WheelMu out = wheel_mu(m, initial_state(Vec2(100, 0), 0.0, Vec2::Zero(), 0.0));
  EXPECT_EQ(out[FL], 0.75);
}

// IPTM 2018 test 3, the Chevy after the impact (models.md): body velocity (1.62, −6.45) mph, yaw
// rate 203.5 deg/s, μ = 0.75. With all four wheels locked two fixed-step implementations gave
// about 5.1–5.2 ft of CG travel and 85–86° in about 0.9 s. The staged test went 15.3 ft and 135°:
// its wheels were not all locked.
TEST(Trajectory, IptmChevyFourWheelsLocked) {
  const TrajectoryModel m = chevy(all(WheelMode::Locked));
  const TrajectoryResult r = simulate_trajectory(m, chevy_post_impact());
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
  std::printf("[ measured ] IPTM Chevy, 4 locked: CG travel %.3f ft (displacement %.3f ft), rotation %.2f deg, "
              "%.3f s, rest (%.3f, %.3f) ft, %ld steps, %ld RHS\n",
              r.path_length_m / kFt, r.cg_displacement_m / kFt, r.total_rotation_rad / kDeg, r.time_to_rest_s,
              r.rest_position_W_m.x() / kFt, r.rest_position_W_m.y() / kFt, r.steps, r.rhs_evaluations);
  // The range of the two fixed-step implementations, 5.1-5.2 ft and 85-86°, widened by 0.05 ft and
  // 0.5° for their reading off.
  EXPECT_GT(r.cg_displacement_m / kFt, 5.05);  // measured 5.149 ft (path length 5.239 ft)
  EXPECT_LT(r.cg_displacement_m / kFt, 5.25);
  EXPECT_GT(r.total_rotation_rad / kDeg, 84.5);  // measured 85.55 deg
  EXPECT_LT(r.total_rotation_rad / kDeg, 86.5);
  EXPECT_NEAR(r.time_to_rest_s, 0.9, 0.1);  // measured 0.925 s
}

TEST(Trajectory, IptmChevyRearWheelsRolling) {
  const TrajectoryModel m = chevy({mode(WheelMode::Locked), mode(WheelMode::Locked), mode(WheelMode::FreeRolling),
                                   mode(WheelMode::FreeRolling)});
  const TrajectoryResult r = simulate_trajectory(m, chevy_post_impact());
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest) << r.message;
  std::printf("[ measured ] IPTM Chevy, rears rolling: CG travel %.3f ft (displacement %.3f ft), rotation %.2f deg, "
              "%.3f s (staged test: 15.3 ft, 135 deg)\n",
              r.path_length_m / kFt, r.cg_displacement_m / kFt, r.total_rotation_rad / kDeg, r.time_to_rest_s);
  const TrajectoryResult locked = simulate_trajectory(chevy(all(WheelMode::Locked)), chevy_post_impact());
  // measured 5.314 ft (path 5.397 ft), 87.90 deg, 0.954 s: further than locked, but far short of the
  // staged test, so the Chevy's wheels did more than roll freely at the rear (steer, drag, load).
  EXPECT_GT(r.cg_displacement_m, locked.cg_displacement_m);
  EXPECT_GT(r.total_rotation_rad, locked.total_rotation_rad);
}

// The right-hand side allocates nothing (fixed-size Eigen and std::array only).
TEST(Trajectory, RightHandSideDoesNotAllocate) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  m.wheel_params[RL].mode = WheelMode::Braked;
  m.wheel_params[RL].brake_fraction = 0.4;
  m.road.zones.push_back({"grass", {Vec2(0, 0), Vec2(5, 0), Vec2(5, 5)}, 0.4});
  TrajectoryState y = spin_out();
  WheelMu mu = wheel_mu(m, y);
  for (const auto lt : {vehicle::LoadTransfer::Static, vehicle::LoadTransfer::QuasiStatic}) {
    for (const auto model : {tire::TireModel::LinearSaturating, tire::TireModel::Brush}) {
      m.def.load_transfer = lt;
      m.tire.model = model;
      const long before = test::allocations();
      double sink = 0;
      for (int i = 0; i < 1000; ++i) {
        y[kStateYawRate] = 0.001 * i;
        const TrajectoryState d = trajectory_rhs(m, mu, y);
        sink += d[kStateVX] + rest_function(m.def, y) + geom::signed_distance(m.road.zones[0].polygon_W_m, y.head<2>());
        mu = wheel_mu(m, y);
      }
      const long after = test::allocations();
      EXPECT_EQ(after - before, 0) << "allocations in 1000 RHS calls";  // measured 0
      EXPECT_TRUE(std::isfinite(sink));
    }
  }
  // The counter works: a vector allocates.
  const long before = test::allocations();
  std::vector<double> v(10);
  EXPECT_GT(test::allocations() - before, 0);
}

// A failure of CVODE is a status with its flag and name, not an exception: one step allowed.
TEST(Trajectory, ForcedSolverFailureIsAStatus) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.def.max_steps = 1;
  TrajectoryResult r;
  EXPECT_NO_THROW(r = simulate_trajectory(m, spin_out()));
  EXPECT_EQ(r.status, TrajectoryStatus::SolverFailure);
  EXPECT_EQ(r.cvode_flag, -1);  // CV_TOO_MUCH_WORK
  EXPECT_EQ(r.cvode_flag_name, "CV_TOO_MUCH_WORK");
  EXPECT_FALSE(r.message.empty());
  std::printf("[ measured ] forced failure: %s (%d): %s; end t = %.3e s\n", r.cvode_flag_name.c_str(), r.cvode_flag,
              r.message.c_str(), r.end.t_s);
  EXPECT_TRUE(std::isfinite(r.end.r_W_m.x()) && std::isfinite(r.end.heading_rad));
  EXPECT_STREQ(status_name(r.status), "solver failure");
}

TEST(Trajectory, InvalidInputIsAStatus) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.yaw_inertia_kgm2 = kUnset;
  EXPECT_EQ(simulate_trajectory(m, spin_out()).status, TrajectoryStatus::InvalidInput);
  m = car(0.75, WheelMode::Locked);
  m.road.mu = kUnset;
  EXPECT_EQ(simulate_trajectory(m, spin_out()).status, TrajectoryStatus::InvalidInput);
  m = car(0.75, WheelMode::Locked);
  TrajectoryState y = spin_out();
  y[kStateVX] = std::numeric_limits<double>::infinity();
  const TrajectoryResult r = simulate_trajectory(m, y);
  EXPECT_EQ(r.status, TrajectoryStatus::InvalidInput);
  EXPECT_FALSE(r.message.empty());
  m = car(0.75, WheelMode::Locked);
  m.wheels.cg_height_m = std::numeric_limits<double>::quiet_NaN();
  m.def.load_transfer = vehicle::LoadTransfer::QuasiStatic;
  EXPECT_EQ(simulate_trajectory(m, spin_out()).status, TrajectoryStatus::InvalidInput);
}

// The BDF option reaches the same rest pose.
TEST(Trajectory, BdfAgreesWithAdams) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  const TrajectoryResult a = simulate_trajectory(m, spin_out());
  m.def.method = TrajectoryMethod::Bdf;
  const TrajectoryResult b = simulate_trajectory(m, spin_out());
  ASSERT_EQ(b.status, TrajectoryStatus::AtRest) << b.message;
  const double pos = (a.rest_position_W_m - b.rest_position_W_m).norm();
  std::printf("[ measured ] BDF vs Adams: %.3e m, %.3e deg; Adams %ld steps %ld RHS, BDF %ld steps %ld RHS\n", pos,
              std::abs(a.rest_heading_rad - b.rest_heading_rad) / kDeg, a.steps, a.rhs_evaluations, b.steps,
              b.rhs_evaluations);
  EXPECT_LT(pos, 1e-4);                                                // measured 2.2e-5 m
  EXPECT_NEAR(a.rest_heading_rad, b.rest_heading_rad, 0.01 * kDeg);  // measured 6.2e-5 deg
}

// Each thread keeps its CVODE objects from run to run (CVodeReInit instead of new objects). A run
// after any other run on the same thread (another method, order, tolerance, zone count, a failure,
// a run without samples) gives bit for bit the result of the same run on a thread of its own.
TEST(Trajectory, ReusedSessionGivesTheSameResult) {
  std::vector<std::pair<TrajectoryModel, TrajectoryState>> cases;
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  cases.emplace_back(m, spin_out());
  TrajectoryModel bdf = m;
  bdf.def.method = TrajectoryMethod::Bdf;
  cases.emplace_back(bdf, spin_out());
  TrajectoryModel zones = car(0.75, WheelMode::Locked);
  zones.road.zones.push_back({"gravel", {Vec2(8, -50), Vec2(11, -50), Vec2(11, 50), Vec2(8, 50)}, 0.5});
  cases.emplace_back(zones, initial_state(Vec2::Zero(), 0.0, Vec2(20.0, 0.0), 0.0));
  TrajectoryModel failing = m;
  failing.def.max_steps = 1;
  cases.emplace_back(failing, spin_out());
  TrajectoryModel order = m;
  order.def.max_order = 3;
  order.def.rtol = order.def.atol = 1e-6;
  cases.emplace_back(order, spin_out());
  TrajectoryModel no_path = m;
  no_path.def.record_path = false;
  cases.emplace_back(no_path, spin_out());
  cases.emplace_back(chevy(all(WheelMode::Locked)), chevy_post_impact());

  // Each case alone on a new thread (new objects).
  std::vector<TrajectoryResult> alone(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::thread([&, i] { alone[i] = simulate_trajectory(cases[i].first, cases[i].second); }).join();
  }
  // All cases one after the other on this thread, twice, so that each follows every other kind.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const TrajectoryResult r = simulate_trajectory(cases[i].first, cases[i].second);
      const TrajectoryResult& a = alone[i];
      SCOPED_TRACE("case " + std::to_string(i) + ", pass " + std::to_string(pass));
      EXPECT_EQ(r.status, a.status);
      EXPECT_EQ(r.cvode_flag, a.cvode_flag);
      EXPECT_EQ(r.message, a.message);
      EXPECT_EQ(r.steps, a.steps);
      EXPECT_EQ(r.rhs_evaluations, a.rhs_evaluations);
      EXPECT_EQ(r.solver_restarts, a.solver_restarts);
      EXPECT_EQ(r.rest_position_W_m, a.rest_position_W_m);
      EXPECT_EQ(r.rest_heading_rad, a.rest_heading_rad);
      EXPECT_EQ(r.time_to_rest_s, a.time_to_rest_s);
      EXPECT_EQ(r.path_length_m, a.path_length_m);
      ASSERT_EQ(r.path.size(), a.path.size());
      for (std::size_t k = 0; k < r.path.size(); ++k) {
        EXPECT_EQ(r.path[k].r_W_m, a.path[k].r_W_m);
        EXPECT_EQ(r.path[k].heading_rad, a.path[k].heading_rad);
      }
    }
  }
  EXPECT_EQ(alone[3].status, TrajectoryStatus::SolverFailure);  // the failing case fails
}

// Without the path (record_path = false) a run takes no samples, ends where the run with samples
// ends (bit for bit: the samples do not steer the steps), and after the first run on a thread
// allocates nothing: no C++ allocation (the counter sees operator new; SUNDIALS's own malloc'd
// objects are made on the thread's first run and kept).
TEST(Trajectory, RunWithoutPathAllocatesNothing) {
  TrajectoryModel m = car(0.75, WheelMode::Locked);
  m.wheel_params = mixed_wheels();
  const TrajectoryResult with_path = simulate_trajectory(m, spin_out());
  m.def.record_path = false;
  const TrajectoryResult first = simulate_trajectory(m, spin_out());
  const long before = test::allocations();
  const TrajectoryResult r = simulate_trajectory(m, spin_out());
  const long after = test::allocations();
  EXPECT_EQ(after - before, 0) << "allocations in one run without the path";  // measured 0
  ASSERT_EQ(r.status, TrajectoryStatus::AtRest);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.rest_position_W_m, with_path.rest_position_W_m);
  EXPECT_EQ(r.rest_heading_rad, with_path.rest_heading_rad);
  EXPECT_EQ(r.steps, with_path.steps);
  EXPECT_EQ(r.end.t_s, with_path.end.t_s);
  EXPECT_EQ(first.rest_position_W_m, r.rest_position_W_m);
  // The same with friction zones (their buffers are kept too).
  m.road.zones.push_back({"gravel", {Vec2(8, -50), Vec2(11, -50), Vec2(11, 50), Vec2(8, 50)}, 0.5});
  simulate_trajectory(m, spin_out());
  const long before_zones = test::allocations();
  const TrajectoryResult rz = simulate_trajectory(m, spin_out());
  EXPECT_EQ(test::allocations() - before_zones, 0) << "allocations in one run with a zone";  // measured 0
  EXPECT_EQ(rz.status, TrajectoryStatus::AtRest);
}

// A run without the path or step records goes to rest in one CVODE call (CV_NORMAL, its per-call
// limit the steps left in the budget), one with them a step a call (CV_ONE_STEP): the same steps
// and the same end, bit for bit, through zone crossings (a root that restarts the history) and
// when the step budget runs out (CV_TOO_MUCH_WORK after the same number of steps).
TEST(Trajectory, OneCallToRestTakesTheStepsOfOneStepACall) {
  TrajectoryModel zoned = car(0.75, WheelMode::Locked);
  zoned.wheel_params = mixed_wheels();
  zoned.road.zones.push_back({"gravel", {Vec2(8, -50), Vec2(11, -50), Vec2(11, 50), Vec2(8, 50)}, 0.5});
  TrajectoryModel budget = car(0.75, WheelMode::Locked);
  budget.def.max_steps = 40;  // the spin-out takes 91
  TrajectoryModel budget_zoned = zoned;
  budget_zoned.def.max_steps = 60;
  for (const TrajectoryModel& base : {zoned, budget, budget_zoned}) {
    TrajectoryModel sampled = base, bare = base;
    sampled.def.record_path = true;
    bare.def.record_path = false;
    const TrajectoryResult a = simulate_trajectory(sampled, spin_out());
    const TrajectoryResult b = simulate_trajectory(bare, spin_out());
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.cvode_flag, b.cvode_flag);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
    EXPECT_EQ(a.zone_crossings, b.zone_crossings);
    EXPECT_EQ(a.end.t_s, b.end.t_s);
    EXPECT_EQ(a.end.r_W_m, b.end.r_W_m);
    EXPECT_EQ(a.end.heading_rad, b.end.heading_rad);
    EXPECT_EQ(a.end.v_W_mps, b.end.v_W_mps);
  }
  // The cases are what they claim: crossings, and failures at the budget.
  TrajectoryModel z = zoned;
  z.def.record_path = false;
  EXPECT_GT(simulate_trajectory(z, spin_out()).zone_crossings, 0);
  TrajectoryModel f = budget;
  f.def.record_path = false;
  const TrajectoryResult failed = simulate_trajectory(f, spin_out());
  EXPECT_EQ(failed.cvode_flag_name, "CV_TOO_MUCH_WORK");
  EXPECT_EQ(failed.steps, 41);  // the budget and the one step of the last call
}

}  // namespace sim_trajectory_test
}  // namespace crashfit::sim

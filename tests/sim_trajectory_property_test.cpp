// Property tests (rapidcheck) of the trajectory to rest (sim/trajectory.h) over random vehicles
// (mass, yaw inertia, wheelbase, CG position, tracks, CG height), wheel states (free, braked,
// locked, gone, steered, extra drag), tire models, load transfer, road friction with and without a
// friction zone, and post-impact states:
//   - the kinetic energy ½·m·|v|² + ½·I·ω² never increases along the path: every tire force opposes
//     its contact patch's slip, so the power Σ F_i·v_patch,i = F·v + M·ω is never positive;
//   - mirror symmetry: the left-right mirror image of the vehicle, the road and the initial state
//     (y, ψ, v_y, ω negated; left and right wheels swapped, steer angles negated) runs the
//     mirror-image path. Exactly in exact arithmetic; in floating point the two runs differ by
//     rounding in the sum over the wheels, CVODE's step-size control turns that into different
//     step sequences, and the paths then agree to the integrator's global error, which grows with
//     the motion: a slow 30 s coast on one free-rolling wheel (69 m, 14.5 rad) differed by 36 µm.
//     The tolerance is therefore relative to the size of the motion, s + 1 m·|Δψ|, and only runs
//     that come to rest are compared (a run cut off by the time limit or the step budget stops at
//     a point the integrator's noise chooses).
// The seed is fixed (reproducible runs); RC_PARAMS="seed=N" overrides it. Every tolerance has the
// worst value measured beside it.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "sim/trajectory.h"
#include "tests/support/property.h"
#include "tests/support/trajectory_cars.h"

namespace crashfit::sim {
namespace sim_trajectory_property_test {

using namespace test::trajectory_cars;
using test_support::check_property;
using test_support::draw;
using test_support::expect_share;
using test_support::Share;
using test_support::Worst;

const char* mode_name(WheelMode m) {
  switch (m) {
    case WheelMode::FreeRolling: return "free";
    case WheelMode::Braked: return "braked";
    case WheelMode::Locked: return "locked";
    case WheelMode::Gone: return "gone";
  }
  return "?";
}

struct Case {
  TrajectoryModel model;
  TrajectoryState initial;
};

// Cars to light trucks: 800-4000 kg, radius of gyration 1.0-1.8 m, wheelbase 2.2-3.6 m with the CG
// 30-70 % of it behind the front axle, tracks 1.3-1.9 m, CG height 0.4-0.8 m; each wheel free,
// braked (0-100 %), locked or (one time in ten) gone, steered within ±10° in one case in four,
// with an extra drag up to 0.2 in one in four; either tire model, static or quasi-static loads;
// road μ 0.1-1.0, and in one case in three a 6 m wide band of μ 0.1-1.0 across the path; speed up
// to 30 m/s in any direction of the vehicle frame, yaw rate up to ±4 rad/s.
Case draw_case() {
  Case c;
  TrajectoryModel& m = c.model;
  m.mass_kg = draw(800.0, 4000.0);
  const double k = draw(1.0, 1.8);
  m.yaw_inertia_kgm2 = m.mass_kg * k * k;
  const double wb = draw(2.2, 3.6);
  m.wheels = vehicle::wheel_layout(m.mass_kg, wb, draw(0.3, 0.7) * wb, draw(1.3, 1.9), draw(1.3, 1.9), draw(0.4, 0.8));
  for (auto& w : m.wheel_params) {
    const int pick = *rc::gen::inRange(0, 10);
    w.mode = pick == 0 ? WheelMode::Gone : pick <= 3 ? WheelMode::FreeRolling : pick <= 6 ? WheelMode::Braked : WheelMode::Locked;
    if (w.mode == WheelMode::Braked) w.brake_fraction = draw(0.0, 1.0);
    if (*rc::gen::inRange(0, 4) == 0) w.steer_rad = draw(-10 * kDeg, 10 * kDeg);
    if (*rc::gen::inRange(0, 4) == 0) w.extra_drag = draw(0.0, 0.2);
  }
  m.tire.model = *rc::gen::element(tire::TireModel::LinearSaturating, tire::TireModel::Brush);
  m.def.load_transfer = *rc::gen::element(vehicle::LoadTransfer::Static, vehicle::LoadTransfer::QuasiStatic);
  m.road.mu = draw(0.1, 1.0);
  if (*rc::gen::inRange(0, 3) == 0) {
    const double x0 = draw(2.0, 15.0), y0 = draw(-20.0, 20.0);
    m.road.zones.push_back(FrictionZone{"band", {Vec2(x0, -40.0), Vec2(x0 + 6.0, -40.0), Vec2(x0 + 6.0, 40.0), Vec2(x0, 40.0)}, draw(0.1, 1.0)});
    m.road.zones.back().polygon_W_m[0].y() += y0;  // not symmetric about Y = 0, so mirroring moves it
  }
  const double speed = draw(0.0, 30.0), direction = draw(-kPi, kPi);
  c.initial = initial_state(Vec2(draw(-5, 5), draw(-5, 5)), draw(-kPi, kPi),
                            speed * Vec2(std::cos(direction), std::sin(direction)), draw(-4.0, 4.0));
  RC_TAG(m.tire.model == tire::TireModel::Brush ? "brush" : "linear",
         m.def.load_transfer == vehicle::LoadTransfer::QuasiStatic ? "load transfer" : "static loads",
         m.road.zones.empty() ? "no zone" : "zone", std::string("rear ") + mode_name(m.wheel_params[RL].mode));
  return c;
}

// Simulates a drawn case's vehicle from a state and tags the case with its status.
TrajectoryResult simulate_tagged(const TrajectoryModel& m, const TrajectoryState& initial) {
  const TrajectoryResult r = simulate_trajectory(m, initial);
  RC_TAG(status_name(r.status));
  return r;
}

// Runs a property over `cases` drawn cases: check(case, result) on each, simulated from its initial
// state (simulate_tagged).
template <class Check>
void check_simulated(int cases, Check check) {
  check_property(
      [&] {
    const Case c = draw_case();
    const TrajectoryResult r = simulate_tagged(c.model, c.initial);
    check(c, r);
      },
      cases);
}

TEST(TrajectoryProperty, EnergyNeverIncreases) {
  Worst rise{"largest rise between samples, relative to KE(0)", 1e-7};
  Share moving{"energy: cases that start moving (design: all)", 0.5};
  check_simulated(200, [&](const Case& c, const TrajectoryResult& r) {
    // A solver failure is a status with CVODE's own flag and message (the contract of
    // simulate_trajectory); the path integrated up to it must still lose energy. Seen: with both
    // rear wheels gone the vehicle creeps on its front wheels until the step budget
    // (TrajectoryDef::max_steps) runs out (CV_TOO_MUCH_WORK).
    RC_ASSERT(r.status != TrajectoryStatus::InvalidInput);
    if (r.status == TrajectoryStatus::SolverFailure) RC_ASSERT(!r.cvode_flag_name.empty() && !r.message.empty());
    const double e0 = kinetic_energy(c.model, r.path.front());
    moving.see(e0 > 0.0);
    if (e0 == 0.0) return;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const double up = kinetic_energy(c.model, r.path[i]) - kinetic_energy(c.model, r.path[i - 1]);
      rise.see(up / e0);
      RC_ASSERT(up <= 1e-7 * e0);  // measured 0
    }
    RC_ASSERT(kinetic_energy(c.model, r.end) <= e0 * (1.0 + 1e-7));
  });
  expect_share(moving);  // measured 1.000
}

TEST(TrajectoryProperty, MirrorImageRunsTheMirrorImagePath) {
  Worst pose{"pose difference / (s + 1 m |rotation|)", 1e-5};
  Share compared{"mirror: pairs that both come to rest (design: all)", 0.5};
  check_simulated(100, [&](const Case& c, const TrajectoryResult& r) {
    TrajectoryModel mm = c.model;
    const auto& w = c.model.wheel_params;
    mm.wheel_params = {w[FR], w[FL], w[RR], w[RL]};
    for (auto& s : mm.wheel_params) s.steer_rad = -s.steer_rad;
    for (auto& z : mm.road.zones) {
      for (auto& p : z.polygon_W_m) p.y() = -p.y();
    }
    TrajectoryState y0m = c.initial;
    for (int i : {kStateY, kStateHeading, kStateVY, kStateYawRate}) y0m[i] = -y0m[i];
    const TrajectoryResult rm = simulate_trajectory(mm, y0m);
    // A run cut off by the time limit or the step budget ends at an arbitrary point of a slow
    // motion, where the integrator's noise decides which of the two limits comes first; only
    // motions to rest are compared (the case counts show how many were not).
    compared.see(r.status == TrajectoryStatus::AtRest && rm.status == TrajectoryStatus::AtRest);
    if (r.status != TrajectoryStatus::AtRest || rm.status != TrajectoryStatus::AtRest) {
      RC_TAG("not compared: did not come to rest");
      return;
    }
    // The rest time may fall on either side of an output time, so the paths may differ by one
    // sample at the end.
    const std::size_t n = std::min(r.path.size(), rm.path.size());
    RC_ASSERT(std::max(r.path.size(), rm.path.size()) - n <= 1);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      worst = std::max({worst, std::abs(r.path[i].r_W_m.x() - rm.path[i].r_W_m.x()),
                        std::abs(r.path[i].r_W_m.y() + rm.path[i].r_W_m.y()),
                        std::abs(r.path[i].heading_rad + rm.path[i].heading_rad)});
    }
    const double scale = 1.0 + r.path_length_m + 1.0 * std::abs(r.total_rotation_rad);
    pose.see(worst / scale);
    RC_ASSERT(worst <= 1e-5 * scale);  // measured 1.9e-6
    RC_ASSERT(r.zone_crossings == rm.zone_crossings);
  });
  expect_share(compared);  // measured 0.840
}

}  // namespace sim_trajectory_property_test
}  // namespace crashfit::sim

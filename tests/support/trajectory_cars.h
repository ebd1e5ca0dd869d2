#pragma once
// Test support: the vehicles the trajectory tests drive (a mid-size car and the IPTM Chevrolet),
// their wheels, the Chevy's post-impact state, the kinetic energy of a path sample, the names of
// the wheels and wheel modes, and the unit factors the tests write values in.
#include <array>
#include <limits>
#include <numbers>

#include "sim/trajectory.h"
#include "tests/support/conversions.h"

namespace crashfit::test::trajectory_cars {

using tire::WheelMode;
using tire::WheelParams;
using vehicle::FL;
using vehicle::FR;
using vehicle::RL;
using vehicle::RR;

using crashfit::test::kG, crashfit::test::kPi, crashfit::test::kDeg, crashfit::test::kFt, crashfit::test::kIn, crashfit::test::kMph, crashfit::test::kLbf, crashfit::test::kSlugFt2;

inline tire::WheelParams mode(tire::WheelMode m) {
  tire::WheelParams w;
  w.mode = m;
  return w;
}
inline std::array<tire::WheelParams, 4> all(tire::WheelMode m) { return {mode(m), mode(m), mode(m), mode(m)}; }

// A car: 1500 kg, I = 2500 kg·m², WB 2.7 m with the CG 1.2 m behind the front axle, tracks 1.55 m,
// CG 0.55 m high (used only with the quasi-static load transfer).
inline sim::TrajectoryModel car(double mu, tire::WheelMode m, double a = 1.2, double track_rear = 1.55) {
  sim::TrajectoryModel model;
  model.mass_kg = 1500.0;
  model.yaw_inertia_kgm2 = 2500.0;
  model.wheels = vehicle::wheel_layout(1500.0, 2.7, a, 1.55, track_rear, 0.55);
  model.wheel_params = all(m);
  model.road.mu = mu;
  return model;
}

// The Chevrolet of IPTM 2018 test 3 (the paper's Table 3; models.md): 2832 lbf, 1836.7 slug·ft²,
// WB 107 in, CG 38.76 in behind the front axle, tracks 59.9 in front, 59.4 in rear.
inline sim::TrajectoryModel chevy(const std::array<tire::WheelParams, 4>& wheels) {
  sim::TrajectoryModel model;
  model.mass_kg = 2832.0 * kLbf / kG;
  model.yaw_inertia_kgm2 = 1836.7 * kSlugFt2;
  model.wheels = vehicle::wheel_layout(model.mass_kg, 107.0 * kIn, 38.76 * kIn, 59.9 * kIn, 59.4 * kIn,
                                       std::numeric_limits<double>::quiet_NaN());
  model.wheel_params = wheels;
  model.road.mu = 0.75;
  return model;
}
inline sim::TrajectoryState chevy_post_impact() {
  return sim::initial_state(geom::Vec2::Zero(), 0.0, geom::Vec2(1.62 * kMph, -6.45 * kMph), 203.5 * kDeg);
}

// ½·m·|v|² + ½·I·ω² at a sample of the path.
inline double kinetic_energy(const sim::TrajectoryModel& m, const sim::PathSample& p) {
  return 0.5 * m.mass_kg * p.v_W_mps.squaredNorm() + 0.5 * m.yaw_inertia_kgm2 * p.yaw_rate_radps * p.yaw_rate_radps;
}

}  // namespace crashfit::test::trajectory_cars

// The trajectory model of a scenario vehicle (sim/scenario_trajectory.h).
#include "sim/scenario_trajectory.h"

#include <gtest/gtest.h>

#include "tests/support/trajectory_cars.h"
#include "units/input_error.h"

namespace crashfit::sim {
namespace sim_scenario_trajectory_test {

using namespace test::trajectory_cars;
using tire::WheelMode;

// A model from a scenario vehicle: the layout from its data, the InputError from the wheels
// module when the tracks are missing.
TEST(ScenarioTrajectory, ModelFromAScenarioVehicle) {
  scenario::VehicleSpec v;
  v.id = "chevy";
  v.mass_kg = 2832.0 * kLbf / kG;
  v.wheelbase_m = 107.0 * kIn;
  v.cg_to_front_axle_m = 38.76 * kIn;
  v.track_front_m = 59.9 * kIn;
  v.track_rear_m = 59.4 * kIn;
  Road road;
  road.mu = 0.75;
  const TrajectoryModel m = trajectory_model(v, 1836.7 * kSlugFt2, all(WheelMode::Locked), road);
  const TrajectoryResult r = simulate_trajectory(m, chevy_post_impact());
  const TrajectoryResult direct = simulate_trajectory(chevy(all(WheelMode::Locked)), chevy_post_impact());
  EXPECT_EQ(r.status, TrajectoryStatus::AtRest);
  EXPECT_NEAR(r.total_rotation_rad, direct.total_rotation_rad, 1e-12);
  v.track_rear_m.reset();
  EXPECT_THROW(trajectory_model(v, 1836.7 * kSlugFt2, all(WheelMode::Locked), road), InputError);
  v.track_rear_m = 59.4 * kIn;
  TrajectoryDef def = trajectory_defaults();
  def.load_transfer = vehicle::LoadTransfer::QuasiStatic;  // needs cg_height, which v lacks
  EXPECT_THROW(trajectory_model(v, 1836.7 * kSlugFt2, all(WheelMode::Locked), road, def), InputError);
}

}  // namespace sim_scenario_trajectory_test
}  // namespace crashfit::sim

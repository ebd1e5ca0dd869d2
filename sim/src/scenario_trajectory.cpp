#include "sim/scenario_trajectory.h"

#include <cmath>

#include "units/input_error.h"
#include "vehicle/inertia.h"
#include "vehicle/scenario_wheels.h"

namespace crashfit::sim {
namespace {

tire::WheelParams wheel_params(const scenario::WheelSpec& w) {
  tire::WheelParams out;
  out.mode = w.mode;
  out.brake_fraction = w.brake_fraction;
  out.steer_rad = w.steer_rad;
  out.extra_drag = w.extra_drag;
  return out;
}

}  // namespace

TrajectoryModel trajectory_model(const scenario::VehicleSpec& vehicle, double yaw_inertia_kgm2,
                                 const std::array<tire::WheelParams, vehicle::kWheelCount>& wheel_params,
                                 const Road& road, const TrajectoryDef& def, const tire::TireDef& tire) {
  if (!(yaw_inertia_kgm2 > 0.0) || !std::isfinite(yaw_inertia_kgm2)) {
    throw InputError(vehicle.where, "vehicle \"" + vehicle.id + "\": the trajectory needs a yaw inertia > 0");
  }
  return {.mass_kg = vehicle.mass_kg,
          .yaw_inertia_kgm2 = yaw_inertia_kgm2,
          .wheels = vehicle::wheel_layout(vehicle, def.load_transfer),
          .wheel_params = wheel_params,
          .tire = tire,
          .road = road,
          .def = def};
}

TrajectoryModel trajectory_model_of(const scenario::Scenario& s, const scenario::VehicleSpec& v) {
  if (!s.road) {
    throw InputError({s.file, 0, "road"}, "the trajectory to rest needs a [road] section with the tire-road "
                                          "friction, e.g. friction = 0.75");
  }
  if (!v.wheels) {
    throw InputError({s.file, v.where.line, v.where.key + ".wheels"},
                     "vehicle \"" + v.id + "\" has no [vehicles.wheels]: the trajectory to rest needs each wheel's "
                     "post-impact state (\"free\", \"locked\", \"gone\" or { mode = \"braked\", brake = 0.3 })");
  }
  Road road;
  road.mu = s.road->friction;
  for (const auto& z : s.road->zones) road.zones.push_back({z.name, z.polygon_W_m, z.friction});

  TrajectoryDef def = trajectory_defaults();
  tire::TireDef tire = tire::tire_defaults();
  const scenario::TrajectorySettings& ts = s.trajectory;
  if (ts.tire_model) tire.model = *ts.tire_model;
  if (ts.load_transfer) def.load_transfer = *ts.load_transfer ? vehicle::LoadTransfer::QuasiStatic : vehicle::LoadTransfer::Static;
  if (ts.alpha_max_rad) tire.alpha_max_rad = *ts.alpha_max_rad;
  if (ts.cornering_stiffness_per_load) tire.cornering_stiffness_per_load = *ts.cornering_stiffness_per_load;
  if (ts.rolling_resistance) tire.rolling_resistance = *ts.rolling_resistance;
  if (ts.slip_speed_scale_mps) tire.slip_speed_scale_mps = *ts.slip_speed_scale_mps;
  if (ts.rtol) def.rtol = *ts.rtol;
  if (ts.atol) def.atol = *ts.atol;
  if (ts.max_time_s) def.t_max_s = *ts.max_time_s;
  if (ts.output_interval_s) def.output_interval_s = *ts.output_interval_s;

  std::array<tire::WheelParams, vehicle::kWheelCount> wheels;
  for (int i = 0; i < vehicle::kWheelCount; ++i) wheels[static_cast<std::size_t>(i)] = wheel_params((*v.wheels)[static_cast<std::size_t>(i)]);
  return trajectory_model(v, vehicle::yaw_inertia(v).value_kgm2, wheels, road, def, tire);
}

}  // namespace crashfit::sim

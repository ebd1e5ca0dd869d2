#pragma once
// The trajectory model (sim/trajectory.h) of a scenario vehicle: the schema's adapter, kept apart
// from the model, whose right-hand side uses no part of the schema.
#include <array>

#include "scenario/scenario.h"
#include "sim/trajectory.h"

namespace crashfit::sim {

// A model of a scenario vehicle. Throws InputError (naming the vehicle and key) when it lacks the
// tracks, or the CG height for def.load_transfer = QuasiStatic.
TrajectoryModel trajectory_model(const scenario::VehicleSpec& vehicle, double yaw_inertia_kgm2,
                                 const std::array<tire::WheelParams, vehicle::kWheelCount>& wheel_params,
                                 const Road& road, const TrajectoryDef& def = trajectory_defaults(),
                                 const tire::TireDef& tire = tire::tire_defaults());

// The trajectory model of a scenario vehicle: its wheels ([vehicles.wheels]), the road ([road]) and
// the [trajectory] choices over the module defaults. Throws InputError naming what is missing.
TrajectoryModel trajectory_model_of(const scenario::Scenario& s, const scenario::VehicleSpec& v);

}  // namespace crashfit::sim

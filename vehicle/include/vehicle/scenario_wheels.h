#pragma once
// The wheel layout (vehicle/wheels.h) of a scenario vehicle: the schema's adapter, kept apart from
// the layout and the loads, which the trajectory's right-hand side uses without the schema.
#include "scenario/scenario.h"
#include "vehicle/wheels.h"

namespace crashfit::vehicle {

// The layout of a scenario vehicle. Throws InputError at the vehicle's table, naming the vehicle
// and the key, when `track_front` or `track_rear` is missing, when `transfer` is QuasiStatic and
// `cg_height` is missing, or when the CG does not lie between the axles (a outside (0, WB)).
WheelLayout wheel_layout(const scenario::VehicleSpec& v, LoadTransfer transfer);

}  // namespace crashfit::vehicle

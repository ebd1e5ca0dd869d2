#pragma once
// [trajectory] of a scenario file (docs/scenario-format.md).
#include <optional>

#include "scenario/choices.h"
#include "units/input_error.h"

namespace crashfit::scenario {

// the documented default of the trajectory and tire modules (sim/trajectory.h, tire/tire.h).
struct TrajectorySettings {
  std::optional<TireModel> tire_model;
  std::optional<bool> load_transfer;
  std::optional<double> alpha_max_rad;
  std::optional<double> cornering_stiffness_per_load;  // 1/rad
  std::optional<double> rolling_resistance;
  std::optional<double> slip_speed_scale_mps;
  std::optional<double> rtol;
  std::optional<double> atol;
  std::optional<double> max_time_s;
  std::optional<double> output_interval_s;
  InputLocation where;
};

}  // namespace crashfit::scenario

#pragma once
// [[vehicles]] of a scenario file (docs/scenario-format.md): each vehicle's measured data, its EDRs
// ([[vehicles.edrs]]) and its wheels after the impact ([vehicles.wheels]), in SI, vehicle frame B.
// Nothing physical defaults; optional data stays std::nullopt.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/frames.h"
#include "scenario/choices.h"
#include "units/input_error.h"

namespace crashfit::scenario {

using geom::Vec2;

struct EdrSpec {
  std::string id;
  std::string remark;          // free text, may be empty
  Vec2 r_BA_m = Vec2::Zero();  // EDR (accelerometer) position A, vehicle frame, from the CG
  EdrAxes axes = EdrAxes::Vehicle;  // how the Δv reading is expressed
  // The module's x axis measured from B's x towards B's y. Required for Module axes (the reading is
  // rotated by it); optional for Vehicle axes, where it only records how the module was mounted
  // (for error models along the module's axes). 0 and mounting_known = false when not given.
  double mounting_yaw_rad = 0.0;
  bool mounting_known = false;
  Vec2 dv_reading_mps = Vec2::Zero();  // the reading as recorded, in `axes`
  Vec2 dv_A_B_mps = Vec2::Zero();      // the same reading rotated into vehicle axes B
  InputLocation where;                 // the [[vehicles.edrs]] table
};

// What one wheel does after the impact (the trajectory to rest reads it).
struct WheelSpec {
  WheelMode mode = WheelMode::FreeRolling;
  double brake_fraction = 0.0;  // Braked: 0 < b <= 1 of the available friction
  double steer_rad = 0.0;       // a fixed steer angle (damaged wheel), from x towards y
  double extra_drag = 0.0;      // a damaged wheel's extra drag, as a fraction of its load (>= 0)
  InputLocation where;
};
// Wheel order everywhere: front left, front right, rear left, rear right.
inline constexpr std::array<std::string_view, 4> kWheelNames = {"front_left", "front_right", "rear_left",
                                                                "rear_right"};

// Where a vehicle's values came from when its [[vehicles]] table names a spec table entry
// (`spec = "<id>"`; scenario/src/vehicle_spec.h, docs/scenario-format.md "Vehicle specifications").
struct SpecProvenance {
  std::string id;      // the entry's id: the vehicle number, e.g. "V162"
  std::string entry;   // e.g. "1988 Ford Taurus, 4S, no occupants"
  std::string source;  // the table's source, e.g. "NHTSA Light Vehicle Inertial Parameter Database (...)"
  std::string table;   // the table file, e.g. "data/nhtsa-inertia.csv (bundled)"
  std::vector<std::string> from_entry;  // the keys whose values are the entry's, e.g. "mass"
  std::vector<std::string> from_file;   // the entry's keys that the file gives itself (overrides)
  InputLocation where;                  // the `spec` key
};

struct VehicleSpec {
  std::string id;            // unique within the scenario; used to refer to the vehicle elsewhere
  std::string name;          // e.g. "1998 Chevrolet Malibu LS"
  double mass_kg = 0.0;      // from `mass`, or from `weight` through standard gravity
  double length_m = 0.0;     // overall length OL
  double wheelbase_m = 0.0;  // WB
  // CG position: distance from the front axle back to the CG, from the axle weights
  // (a = WB·W_rear/W) or given as `cg_to_front_axle`.
  double cg_to_front_axle_m = 0.0;
  std::optional<double> front_axle_weight_N;
  std::optional<double> rear_axle_weight_N;
  // Longitudinal placement of the body: distance from the front bumper to the CG. Given as
  // `front_bumper_to_cg`, or from `front_overhang` + cg_to_front_axle.
  std::optional<double> front_bumper_to_cg_m;
  std::optional<double> width_m;
  std::optional<double> track_front_m;
  std::optional<double> track_rear_m;
  std::optional<double> cg_height_m;
  // Yaw inertia about the CG. nullopt when the file says `yaw_inertia = "estimate"`; the vehicle
  // module then estimates it (MacInnis et al., SAE 970951) and says that it did.
  std::optional<double> yaw_inertia_kgm2;
  std::vector<EdrSpec> edrs;
  // The four wheels after the impact ([vehicles.wheels]); nullopt when the file does not say,
  // which the trajectory stage refuses rather than guess.
  std::optional<std::array<WheelSpec, 4>> wheels;
  // The body's outline as a convex polygon, vehicle frame B (from the CG), from `outline`; nullopt:
  // the rectangle of length and width with the front bumper at front_bumper_to_cg
  // (vehicle::vehicle_outline checks the polygon and that it holds the CG).
  std::optional<std::vector<Vec2>> outline_B_m;
  InputLocation outline_where;  // the `outline` key
  InputLocation where;          // the [[vehicles]] table
  std::optional<SpecProvenance> spec;  // `spec`: which values are a spec table entry's
};

}  // namespace crashfit::scenario

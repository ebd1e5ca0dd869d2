#include "vehicle/scenario_wheels.h"

#include <string>

#include "units/input_error.h"

namespace crashfit::vehicle {
namespace {

// The location of a key of the vehicle's table: the table's file and line (the key is missing, so
// it has no line of its own) and the dotted key under the table.
InputLocation key_of(const scenario::VehicleSpec& v, const std::string& key) {
  return InputLocation{v.where.file, v.where.line, v.where.key.empty() ? key : v.where.key + "." + key};
}

InputError missing(const scenario::VehicleSpec& v, const std::string& key, const std::string& why) {
  return InputError(key_of(v, key), "vehicle \"" + v.id + "\": no `" + key + "` given: " + why);
}

}  // namespace

WheelLayout wheel_layout(const scenario::VehicleSpec& v, LoadTransfer transfer) {
  if (!v.track_front_m) {
    throw missing(v, "track_front", "the wheel positions need the front track width");
  }
  if (!v.track_rear_m) {
    throw missing(v, "track_rear", "the wheel positions need the rear track width");
  }
  if (transfer == LoadTransfer::QuasiStatic && !v.cg_height_m) {
    throw missing(v, "cg_height", "the load transfer needs the height of the centre of gravity");
  }
  if (!(v.mass_kg > 0.0) || !(v.wheelbase_m > 0.0)) {
    throw InputError(v.where, "vehicle \"" + v.id + "\": the wheel loads need a positive mass and wheelbase");
  }
  if (!(v.cg_to_front_axle_m > 0.0 && v.cg_to_front_axle_m < v.wheelbase_m)) {
    throw InputError(key_of(v, "cg_to_front_axle"),
                     "vehicle \"" + v.id + "\": the centre of gravity (" + std::to_string(v.cg_to_front_axle_m) +
                         " m behind the front axle) must lie between the axles (wheelbase " +
                         std::to_string(v.wheelbase_m) + " m): otherwise an axle load is negative");
  }
  if (!(*v.track_front_m > 0.0)) throw InputError(key_of(v, "track_front"), "vehicle \"" + v.id + "\": must be > 0");
  if (!(*v.track_rear_m > 0.0)) throw InputError(key_of(v, "track_rear"), "vehicle \"" + v.id + "\": must be > 0");
  const double h = v.cg_height_m ? *v.cg_height_m : geom::kUnset;
  if (v.cg_height_m && !(h > 0.0)) throw InputError(key_of(v, "cg_height"), "vehicle \"" + v.id + "\": must be > 0");
  return wheel_layout(v.mass_kg, v.wheelbase_m, v.cg_to_front_axle_m, *v.track_front_m, *v.track_rear_m, h);
}

}  // namespace crashfit::vehicle

// The wheel layout of a scenario vehicle: from its data, and an InputError naming the vehicle and
// the key for what is missing or impossible.
#include "vehicle/scenario_wheels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "units/input_error.h"

namespace crashfit::vehicle {
namespace vehicle_scenario_wheels_test {

// The IPTM Chevrolet (scenarios/iptm-2018-test3.toml) in SI.
scenario::VehicleSpec chevy_def() {
  scenario::VehicleSpec v;
  v.id = "chevy";
  v.mass_kg = 1284.6;
  v.wheelbase_m = 2.7178;
  v.cg_to_front_axle_m = 0.98450;
  v.track_front_m = 1.52146;
  v.track_rear_m = 1.50876;
  v.where = InputLocation{"case.toml", 12, "vehicles[1]"};
  return v;
}

TEST(ScenarioWheels, FromAScenarioVehicle) {
  scenario::VehicleSpec v = chevy_def();
  const WheelLayout w = wheel_layout(v, LoadTransfer::Static);
  EXPECT_DOUBLE_EQ(w.r_BT_m[RR].x(), -(2.7178 - 0.98450));
  EXPECT_DOUBLE_EQ(w.r_BT_m[RR].y(), 0.5 * 1.50876);
  EXPECT_TRUE(std::isnan(w.cg_height_m));  // not given
  v.cg_height_m = 0.53;
  EXPECT_DOUBLE_EQ(wheel_layout(v, LoadTransfer::QuasiStatic).cg_height_m, 0.53);
}

void expect_input_error(const scenario::VehicleSpec& v, LoadTransfer lt, const std::string& key) {
  try {
    wheel_layout(v, lt);
    ADD_FAILURE() << "no InputError for a missing " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "vehicles[1]." + key);
    EXPECT_EQ(e.where().file, "case.toml");
    EXPECT_NE(std::string(e.what()).find("\"chevy\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("`" + key + "`"), std::string::npos) << e.what();
  }
}

TEST(ScenarioWheels, MissingDataIsAnInputErrorNamingTheVehicleAndKey) {
  scenario::VehicleSpec v = chevy_def();
  v.track_front_m.reset();
  expect_input_error(v, LoadTransfer::Static, "track_front");
  v = chevy_def();
  v.track_rear_m.reset();
  expect_input_error(v, LoadTransfer::Static, "track_rear");
  v = chevy_def();  // no cg_height: fine without load transfer, an error with it
  EXPECT_NO_THROW(wheel_layout(v, LoadTransfer::Static));
  expect_input_error(v, LoadTransfer::QuasiStatic, "cg_height");
}

TEST(ScenarioWheels, CgOutsideTheWheelbaseIsAnInputError) {
  scenario::VehicleSpec v = chevy_def();
  v.cg_to_front_axle_m = 3.0;
  EXPECT_THROW(wheel_layout(v, LoadTransfer::Static), InputError);
}

}  // namespace vehicle_scenario_wheels_test
}  // namespace crashfit::vehicle

// `spec = "<id>"` in [[vehicles]]: the entry's measured values fill the vehicle, any key of the
// file overrides them, and the provenance says which is which.
#include "vehicle_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenario/scenario.h"
#include "tests/support/conversions.h"

namespace crashfit::scenario {
namespace scenario_vehicle_spec_test {

using crashfit::test::kG, crashfit::test::kLbf, crashfit::test::kIn;

std::string with_vehicle(const std::string& keys, const std::string& header_extra = "") {
  return "[scenario]\nname = \"spec\"\nunits = \"si\"\nseed = 1\n" + header_extra + "\n[[vehicles]]\nid = \"taurus\"\n" + keys;
}

std::string error_of(const std::string& text, const std::string& file = "s.toml", const std::string& table = {}) {
  try {
    parse_scenario(text, file, table);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

// The 1988 Ford Taurus V162 (data/nhtsa-inertia.csv line 408): every value of the vehicle is the
// table's, to the last digit.
TEST(VehicleSpec, EntryFillsTheVehicle) {
  const Scenario s = parse_scenario(with_vehicle("spec = \"V162\"\n"), "s.toml");
  const VehicleSpec& v = s.vehicles.at(0);
  EXPECT_EQ(v.name, "1988 Ford Taurus");
  EXPECT_DOUBLE_EQ(v.mass_kg, 1419.8);  // the table's mass_kg (weight_n 13923 N / g = 1419.75)
  EXPECT_DOUBLE_EQ(v.length_m, 4.8);
  EXPECT_DOUBLE_EQ(v.wheelbase_m, 2.685);
  EXPECT_DOUBLE_EQ(v.cg_to_front_axle_m, 0.952);
  EXPECT_DOUBLE_EQ(*v.cg_height_m, 0.563);
  EXPECT_DOUBLE_EQ(*v.track_front_m, 1.562);
  EXPECT_DOUBLE_EQ(*v.track_rear_m, 1.53);
  EXPECT_DOUBLE_EQ(*v.yaw_inertia_kgm2, 2687.0);  // measured, not the estimate 0.1478·m·OL·WB = 2704.6
  ASSERT_TRUE(v.spec);
  EXPECT_EQ(v.spec->id, "V162");
  EXPECT_EQ(v.spec->entry, "1988 Ford Taurus, 4S, no occupants");
  EXPECT_EQ(v.spec->table, "data/nhtsa-inertia.csv (bundled)");
  EXPECT_EQ(v.spec->source, "NHTSA Light Vehicle Inertial Parameter Database (Heydinger et al., SAE 1999-01-1336)");
  EXPECT_EQ(v.spec->from_entry, (std::vector<std::string>{"name", "mass", "length", "wheelbase", "cg_to_front_axle",
                                                          "cg_height", "track_front", "track_rear", "yaw_inertia"}));
  EXPECT_TRUE(v.spec->from_file.empty());
  EXPECT_EQ(v.spec->where.line, 8);  // the `spec` key
  // Without `spec` nothing is recorded.
  EXPECT_FALSE(parse_scenario(with_vehicle("name = \"x\"\nmass = \"1000 kg\"\nlength = \"4 m\"\nwheelbase = \"2.5 m\"\n"
                                           "cg_to_front_axle = \"1 m\"\nyaw_inertia = \"estimate\"\n"),
                              "s.toml")
                   .vehicles[0]
                   .spec);
}

// Any key the file gives takes the entry's place: a weighed mass, the axle weights (mass and CG),
// the estimate instead of the measured inertia.
TEST(VehicleSpec, FileKeysOverrideTheEntry) {
  const Scenario s = parse_scenario(with_vehicle("spec = \"V162\"\nname = \"our Taurus\"\nweight = \"3200 lbf\"\n"
                                                 "yaw_inertia = \"estimate\"\n"),
                                    "s.toml");
  const VehicleSpec& v = s.vehicles[0];
  EXPECT_EQ(v.name, "our Taurus");
  EXPECT_DOUBLE_EQ(v.mass_kg, 3200 * kLbf / kG);
  EXPECT_FALSE(v.yaw_inertia_kgm2);  // "estimate"
  EXPECT_DOUBLE_EQ(v.cg_to_front_axle_m, 0.952);  // still the entry's
  EXPECT_EQ(v.spec->from_file, (std::vector<std::string>{"name", "mass", "yaw_inertia"}));
  EXPECT_EQ(v.spec->from_entry,
            (std::vector<std::string>{"length", "wheelbase", "cg_to_front_axle", "cg_height", "track_front", "track_rear"}));

  // Axle weights give the mass and the CG: a = WB·W_rear/W with the entry's wheelbase.
  const Scenario a = parse_scenario(
      with_vehicle("spec = \"V162\"\nfront_axle_weight = \"2000 lbf\"\nrear_axle_weight = \"1100 lbf\"\n"), "s.toml");
  EXPECT_DOUBLE_EQ(a.vehicles[0].mass_kg, 3100 * kLbf / kG);
  EXPECT_NEAR(a.vehicles[0].cg_to_front_axle_m, 2.685 * 1100 / 3100, 1e-12);
  EXPECT_EQ(a.vehicles[0].spec->from_file, (std::vector<std::string>{"mass", "cg_to_front_axle"}));

  // The overridden length is the file's, in its own unit.
  const Scenario l = parse_scenario(with_vehicle("spec = \"V162\"\nlength = \"190 in\"\n"), "s.toml");
  EXPECT_DOUBLE_EQ(l.vehicles[0].length_m, 190 * kIn);
}

// The entry's values pass the same checks as the file's: a file length shorter than the entry's
// wheelbase is refused at the vehicle's table (the entry's value has no line of its own).
TEST(VehicleSpec, EntryValuesAreCheckedLikeTheFiles) {
  EXPECT_EQ(error_of(with_vehicle("spec = \"V162\"\nlength = \"2 m\"\n")),
            "s.toml:6: vehicles[0].wheelbase: wheelbase \"2.685 m\" must be shorter than the length \"2 m\"");
  EXPECT_EQ(error_of(with_vehicle("spec = \"V162\"\n\nwidth = \"1 m\"\n")),
            "s.toml:6: vehicles[0].track_front: track_front \"1.562 m\" must not exceed the width \"1 m\"");
  // The file's own values keep their lines.
  EXPECT_EQ(error_of(with_vehicle("spec = \"V162\"\n\nwidth = \"-1 m\"\n")),
            "s.toml:10: vehicles[0].width: width must be positive, got \"-1 m\"");
}

TEST(VehicleSpec, UnknownIdAndMissingMeasurements) {
  EXPECT_NE(error_of(with_vehicle("spec = \"V9999\"\n"))
                .find("s.toml:8: vehicles[0].spec: no entry \"V9999\" in the spec table data/nhtsa-inertia.csv (bundled)"),
            std::string::npos);
  EXPECT_NE(error_of(with_vehicle("spec = \"V 1\"\n")).find("invalid id \"V 1\""), std::string::npos);
  // row-2, the 1980 BMW 320i on the tilt table: no length, no yaw inertia.
  EXPECT_EQ(error_of(with_vehicle("spec = \"row-2\"\n")),
            "s.toml:8: vehicles[0].spec: entry \"row-2\" (1980 BMW 320i, 2S, 1 occupant) of NHTSA Light Vehicle "
            "Inertial Parameter Database (Heydinger et al., SAE 1999-01-1336) has no measured length and yaw inertia: "
            "give it in the vehicle's [[vehicles]] table: length (such as \"190 in\"); yaw_inertia (such as \"1836.7 "
            "slug*ft^2\", or \"estimate\" for I = 0.1478*m*OL*WB)");
  // Given by the file, they are no longer missing.
  const Scenario s =
      parse_scenario(with_vehicle("spec = \"row-2\"\nlength = \"4.4 m\"\nyaw_inertia = \"estimate\"\n"), "s.toml");
  EXPECT_DOUBLE_EQ(s.vehicles[0].mass_kg, 1199.8);
  EXPECT_FALSE(s.vehicles[0].cg_height_m);
}

// A user's own table, from [scenario] vehicles (relative to the scenario file) or from the command
// line (which wins).
TEST(VehicleSpec, UserTable) {
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_vehicle_spec_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "fleet.csv") << "# source: fleet measurements\n"
                                      "model_year,vehicle,vehicle_no,body_type,mass_kg,length_m,wheelbase_m,"
                                      "cg_from_front_axle_m,yaw_kg_m2\n"
                                      "2021,Acme Sedan,F-1,4S,1500,4.7,2.7,1.1,2600\n";
  std::ofstream(dir / "other.csv") << "model_year,vehicle,vehicle_no,body_type,mass_kg,length_m,wheelbase_m,"
                                      "cg_from_front_axle_m,yaw_kg_m2\n"
                                      "2022,Acme Van,F-1,VN,2000,5,3,1.4,4000\n";
  const std::string file = (dir / "s.toml").string();
  const std::string text = with_vehicle("spec = \"F-1\"\n", "vehicles = \"fleet.csv\"\n");
  const Scenario s = parse_scenario(text, file);
  EXPECT_DOUBLE_EQ(s.vehicles[0].mass_kg, 1500.0);
  EXPECT_EQ(s.vehicles[0].spec->source, "fleet measurements");
  EXPECT_EQ(s.vehicles[0].spec->table, (dir / "fleet.csv").string());
  const Scenario c = parse_scenario(text, file, (dir / "other.csv").string());
  EXPECT_DOUBLE_EQ(c.vehicles[0].mass_kg, 2000.0);
  EXPECT_EQ(c.vehicles[0].spec->source, (dir / "other.csv").string());
  // The NHTSA ids are not in a user's table.
  EXPECT_NE(error_of(with_vehicle("spec = \"V162\"\n", "vehicles = \"fleet.csv\"\n"), file).find("no entry \"V162\""),
            std::string::npos);
  EXPECT_NE(error_of(with_vehicle("spec = \"F-1\"\n", "vehicles = \"missing.csv\"\n"), file)
                .find("s.toml:5: scenario.vehicles: cannot read the spec table \"missing.csv\""),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace scenario_vehicle_spec_test
}  // namespace crashfit::scenario

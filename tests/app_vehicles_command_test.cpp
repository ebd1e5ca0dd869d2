// crashfit vehicles: the listing of the measured entries, the error table of the estimate, and a
// scenario whose vehicle comes from the NHTSA table (`spec`) through every subcommand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli.h"
#include "tests/support/cli.h"
#include "tests/support/conversions.h"

namespace crashfit::app {
namespace app_vehicles_command_test {

using crashfit::test::kG, crashfit::test::kLbf;
using namespace test_support;

// One directory per test: ctest runs the tests of this file in parallel processes.
std::filesystem::path temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("crashfit_vehicles_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  return dir;
}

// The bundled scenario with texts replaced (each must be present), written to a temporary file.
std::string variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read(kIptm);
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "the bundled scenario no longer contains: " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const auto path = (temp_dir() / (name + ".toml")).string();
  std::ofstream(path) << text;
  return path;
}

// The Chevy replaced by the measured 1988 Ford Taurus V162 of the NHTSA table: its mass, length,
// wheelbase, CG (behind the front axle, height), tracks and yaw inertia come from the entry; the
// width, front overhang, EDRs and wheels stay the file's. (A test of the mechanism, not a
// reconstruction of IPTM test 3: the Taurus is not the Malibu that was crashed.)
const std::vector<std::pair<std::string, std::string>> kTaurus = {
    {"name = \"1998 Chevrolet Malibu LS\"\n", "spec = \"V162\"\n"},
    {"weight = \"2832 lbf\"\nfront_axle_weight = \"1806 lbf\"\nrear_axle_weight = \"1026 lbf\"\nlength = \"190 in\"     # Appendix 2: OL1 = 190 in\nwheelbase = \"107 in\"  # Appendix 2: WB1 = 107 in\n",
     ""},
    {"track_front = \"59.9 in\"\ntrack_rear = \"59.4 in\"\n", ""},
    {"cg_height = \"21 in\"\n", ""},
    {"yaw_inertia = \"1836.7 slug*ft^2\"\n", ""},
    {"trials = 100000\n", "trials = 2000\n"},
    {"max_evaluations = 2000\n", "max_evaluations = 2000\nprofile = \"none\"\n"},  // the fit without its profiles
};

TEST(Vehicles, TaurusListsTheMeasuredEntriesWithTheirLoads) {
  const CliRun r = run({"vehicles", "Taurus"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("NHTSA Light Vehicle Inertial Parameter Database (Heydinger et al., SAE 1999-01-1336)"),
            std::string::npos);
  EXPECT_NE(r.out.find("3 of 495 entries"), std::string::npos) << r.out;
  // V162 (1988, no occupants), V336 (1988, driver), T509 (1992, no occupants): year, load, weight
  // 13923 N = 3130 lbf, yaw inertia 2687 kg·m² = 1981.8 slug·ft².
  for (const char* printed : {"V162", "V336", "T509", "1988", "1992", "Ford Taurus", "no occupants", "1 occupant", "3130",
                              "1981.8"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << printed << "\n" << r.out;
  const std::size_t v162 = r.out.find("V162"), v336 = r.out.find("V336"), t509 = r.out.find("T509");
  EXPECT_LT(v162, v336);  // the table's order
  EXPECT_LT(v336, t509);
}

TEST(Vehicles, JsonIsSiWithUnitSuffixes) {
  const CliRun r = run({"vehicles", "1998", "Astro", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["table_entries"], 495);
  ASSERT_EQ(j["entries"].size(), 3u);  // 492 (driver), 493 (GVWR), 491 (outriggers): three loads, three entries
  const auto& gvwr = j["entries"][1];
  EXPECT_EQ(gvwr["id"], "493");
  EXPECT_EQ(gvwr["occupants"], 7);
  EXPECT_EQ(gvwr["ballast"], "1300");
  EXPECT_NEAR(gvwr["ballast_kg"].get<double>(), 1300 / kG, 1e-9);
  EXPECT_EQ(gvwr["load"], "7 occupants, ballast 1300 N");
  EXPECT_DOUBLE_EQ(gvwr["mass_kg"].get<double>(), 2613.0);
  EXPECT_DOUBLE_EQ(gvwr["yaw_inertia_kgm2"].get<double>(), 4876.0);
  EXPECT_TRUE(gvwr["length_m"].is_null());  // not measured
  EXPECT_EQ(j["entries"][2]["comment"], "VRTC Outriggers");
}

TEST(Vehicles, BodyTypeAndUnits) {
  const auto j = nlohmann::json::parse(run({"vehicles", "--body-type", "pu", "--json"}).out);
  EXPECT_EQ(j["entries"].size(), 126u);  // 126 pickups
  const CliRun si = run({"vehicles", "V162", "--units", "si"});
  EXPECT_NE(si.out.find("yaw inertia (kg*m^2)"), std::string::npos);
  EXPECT_NE(si.out.find("2687.0"), std::string::npos);
  const CliRun none = run({"vehicles", "Lamborghini"});
  EXPECT_EQ(none.code, 0);
  EXPECT_NE(none.out.find("0 of 495 entries"), std::string::npos);
}

TEST(Vehicles, InertiaAccuracyTable) {
  const CliRun t = run({"vehicles", "--inertia-accuracy"});
  ASSERT_EQ(t.code, 0) << t.err;
  for (const char* printed : {"-0.24 %", "7.86 %", "+20.28 %", "V327B", "body_class", "6.36 %", "seed 1336"})
    EXPECT_NE(t.out.find(printed), std::string::npos) << printed << "\n" << t.out;
  const auto j = nlohmann::json::parse(run({"vehicles", "--inertia-accuracy", "--json"}).out);
  EXPECT_EQ(j["overall"]["entries"], 246);
  EXPECT_NEAR(j["overall"]["sd"].get<double>(), 0.07858, 0.00001);
  EXPECT_EQ(run({"vehicles", "Taurus", "--inertia-accuracy"}).code, 2);  // a listing or the table
}

TEST(Vehicles, UserTableAndItsErrors) {
  const auto dir = temp_dir();
  std::ofstream(dir / "fleet.csv") << "# source: fleet\nmodel_year,vehicle,vehicle_no,body_type,mass_kg\n2021,Acme Sedan,F-1,4S,1500\n";
  const CliRun r = run({"vehicles", "--vehicles", (dir / "fleet.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("crashfit vehicles: fleet; "), std::string::npos);
  EXPECT_NE(r.out.find("Acme Sedan"), std::string::npos);
  std::ofstream(dir / "bad.csv") << "model_year,vehicle,vehicle_no,body_type,mass_kg\n2021,Acme,F-1,4S,1500 kg\n";
  const CliRun bad = run({"vehicles", "--vehicles", (dir / "bad.csv").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.csv:2: mass_kg (column 5): \"1500 kg\" is not a number: expected a mass in kg"),
            std::string::npos)
      << bad.err;
  std::filesystem::remove_all(dir);
}

// A scenario with `spec` runs every subcommand, and the resolved values are the table's.
TEST(Vehicles, SpecScenarioRunsEverySubcommand) {
  const std::string path = variant("taurus", kTaurus);
  const auto out_dir = temp_dir() / "out";
  const CliRun correct = run({"correct", path, "--json"});
  ASSERT_EQ(correct.code, 0) << correct.err;
  const auto j = nlohmann::json::parse(correct.out);
  const auto& chevy = j["vehicles"][0];
  EXPECT_EQ(chevy["name"], "1988 Ford Taurus");
  EXPECT_DOUBLE_EQ(chevy["mass_kg"].get<double>(), 1419.8);           // the table's mass_kg
  EXPECT_DOUBLE_EQ(chevy["yaw_inertia_kgm2"].get<double>(), 2687.0);  // measured, "given"
  EXPECT_EQ(chevy["yaw_inertia_source"], "given");
  EXPECT_EQ(chevy["spec"]["id"], "V162");
  EXPECT_EQ(chevy["spec"]["from_entry"].size(), 9u);
  EXPECT_TRUE(j["vehicles"][1]["spec"].is_null());  // the Buick is the file's

  const CliRun text = run({"correct", path});
  EXPECT_NE(text.out.find("chevy: spec V162 (1988 Ford Taurus, 4S, no occupants) of NHTSA Light Vehicle Inertial "
                          "Parameter Database (Heydinger et al., SAE 1999-01-1336), data/nhtsa-inertia.csv (bundled): name, "
                          "mass, length, wheelbase, cg_to_front_axle, cg_height, track_front, track_rear, yaw_inertia from "
                          "the entry"),
            std::string::npos)
      << text.out;

  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"impact", path, "--json"}, {"simulate", path, "--json"}, {"mc", path, "--json"},
        {"map", path, "--json"}, {"pulse", "--scenario", path, "--edr", "A", "--sweep", "--json"},
        {"cuts", path, "--samples", "200", "--json"}, {"fit", path, "--json"},
        {"report", path, "--out", out_dir.string(), "--posterior-draws", "1600"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 0) << args[0] << ": " << r.err;
  }
  const std::string html = read((out_dir / "report.html").string());
  EXPECT_NE(html.find("spec V162 (1988 Ford Taurus, 4S, no occupants)"), std::string::npos);
  std::filesystem::remove_all(temp_dir());
}

// The override rule: a key in the file wins over the entry's value, and the report says so.
TEST(Vehicles, FileKeysOverrideTheEntry) {
  std::vector<std::pair<std::string, std::string>> edits = kTaurus;
  edits[1].second = "weight = \"2832 lbf\"\n";  // the weighed mass, in place of the entry's
  const std::string path = variant("taurus_weighed", edits);
  const auto j = nlohmann::json::parse(run({"correct", path, "--json"}).out);
  EXPECT_DOUBLE_EQ(j["vehicles"][0]["mass_kg"].get<double>(), 2832 * kLbf / kG);
  EXPECT_EQ(j["vehicles"][0]["spec"]["from_file"], nlohmann::json::array({"mass"}));
  const CliRun text = run({"correct", path});
  EXPECT_NE(text.out.find("; mass from the file in place of the entry's"), std::string::npos) << text.out;
  // --vehicles: a table without V162 refuses the scenario, naming the spec key's line.
  std::ofstream(temp_dir() / "fleet.csv") << "model_year,vehicle,vehicle_no,body_type\n2021,Acme,F-1,4S\n";
  const CliRun r = run({"correct", path, "--vehicles", (temp_dir() / "fleet.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(".toml:34: vehicles[0].spec: no entry \"V162\" in the spec table"), std::string::npos) << r.err;
  std::filesystem::remove_all(temp_dir());
}

}  // namespace app_vehicles_command_test
}  // namespace crashfit::app

// The command line end to end, in-process: what a user types, what they see, and the exit code.
// Here the dispatch of app/src/cli.cpp (bad flags, missing files, bad input with its line) and the
// single-stage subcommands correct, impact and simulate; the other subcommands have their own
// tests (app_<command>_command_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli.h"
#include "tests/support/cli.h"
#include "tests/support/conversions.h"

namespace crashfit::app {
namespace app_cli_test {

using namespace test_support;
using crashfit::test::kMph, crashfit::test::kFt;

// The acceptance run: the EDR A-D table matching Appendix 2 and Tables 5 and 7.
TEST(Cli, CorrectPrintsTheEdrTable) {
  const CliRun r = run({"correct", kIptm});
  ASSERT_EQ(r.code, 0) << r.err;
  // Appendix 2 (EDR A): a, b, c, d, |R|, Δv at the CG, |Δv|, h1, γ, v_c along the PDOF, closing speed.
  for (const char* printed : {"0.895", "-0.589", "0.546", "4.065", "3.960", "1.624", "-6.169", "6.379", "7.558",
                              "0.268", "0.988", "24.967", "25.818", "-4.652", "-1.225", "-0.537"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << "missing " << printed << "\n" << r.out;
  // Tables 5 and 7 (B, C, D), three decimals: B (1.833, −5.852) 24.561; C (0.640, −5.066) 21.440;
  // D (1.761, −6.454) 27.019.
  for (const char* printed : {"1.833", "-5.852", "24.561", "0.640", "-5.066", "21.440", "1.761", "-6.454", "27.019"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << "missing " << printed << "\n" << r.out;
  // Beside the accelerometer (Table 6) and the documented 27 mph (Table 8: A −1.18).
  EXPECT_NE(r.out.find("cg-global"), std::string::npos);
  EXPECT_NE(r.out.find("-1.18"), std::string::npos);
  EXPECT_NE(r.out.find("behind the front axle"), std::string::npos);
}

TEST(Cli, CorrectJsonCarriesTheSchema) {
  const CliRun r = run({"correct", kIptm, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["edrs"].size(), 4u);
  const auto& a = j["edrs"][0];
  EXPECT_EQ(a["id"], "A");
  EXPECT_EQ(a["vehicle"], "chevy");
  for (const char* key : {"R", "det_R", "dv_cg_mps", "domega_radps", "pdof_deg", "lever_arm_m", "gamma", "other_dv_mps",
                          "other_domega_radps", "closing_speed_pdof_mps", "closing_speed_mps"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_NEAR(a["R"][0].get<double>(), 0.895, 0.0005);
  EXPECT_NEAR(a["R"][1].get<double>(), -0.589, 0.0005);
  EXPECT_NEAR(a["R"][2].get<double>(), 0.546, 0.0005);
  EXPECT_NEAR(a["R"][3].get<double>(), 4.065, 0.0005);
  EXPECT_NEAR(a["det_R"].get<double>(), 3.960, 0.0005);
  EXPECT_NEAR(a["dv_cg_mps"][0].get<double>() / kMph, 1.624, 0.0005);
  EXPECT_NEAR(a["dv_cg_mps"][1].get<double>() / kMph, -6.169, 0.0005);
  EXPECT_NEAR(a["domega_radps"].get<double>(), 3.389, 0.0005);
  EXPECT_NEAR(a["lever_arm_m"].get<double>() / kFt, 7.558, 0.0005);
  EXPECT_NEAR(a["gamma"][0].get<double>(), 0.268, 0.0005);
  EXPECT_NEAR(a["gamma"][1].get<double>(), 0.988, 0.0005);
  EXPECT_NEAR(a["other_dv_mps"][0].get<double>() / kMph, -4.652, 0.0005);
  EXPECT_NEAR(a["other_dv_mps"][1].get<double>() / kMph, -1.225, 0.0005);
  EXPECT_NEAR(a["other_domega_radps"].get<double>(), -0.165, 0.0005);
  EXPECT_NEAR(a["closing_speed_pdof_mps"].get<double>() / kMph, 24.967, 0.0005);
  EXPECT_NEAR(a["closing_speed_mps"].get<double>() / kMph, 25.818, 0.0005);
  EXPECT_NEAR(a["pdof_deg"].get<double>(), -75.25, 0.005);  // atan2(−6.1686, 1.6243)
  const double closing[] = {25.82, 24.56, 21.44, 27.02};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(j["edrs"][i]["closing_speed_mps"].get<double>() / kMph, closing[i], 0.005) << i;
  ASSERT_TRUE(j["r0_line"].is_object());
  EXPECT_EQ(j["r0_line"]["point_m"].size(), 2u);
  EXPECT_EQ(j["r0_line"]["direction"].size(), 2u);
  ASSERT_EQ(j["r0_point_m"].size(), 2u);
  // The R0 line is perpendicular to r_P = (−8.2, 1.46) ft at k²/|r_P| from the CG.
  const double px = j["r0_line"]["point_m"][0], py = j["r0_line"]["point_m"][1];
  const double dx = j["r0_line"]["direction"][0], dy = j["r0_line"]["direction"][1];
  EXPECT_NEAR(dx * -8.2 + dy * 1.46, 0.0, 1e-12);
  EXPECT_NEAR(px * 1.46 - py * -8.2, 0.0, 1e-12);  // the point lies along r_P
}

TEST(Cli, OneEdrAndSiUnits) {
  const CliRun r = run({"correct", kIptm, "--edr", "B", "--units", "si"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("km/h"), std::string::npos);
  // EDR B's Δv_x at the CG, 1.8326 mph = 2.949 km/h.
  EXPECT_NE(r.out.find("2.949"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\nA "), std::string::npos);
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> message_parts;  // each must appear in stderr
};

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

// Every kind of bad input: exit code 2 and a message naming the file, the key and what was expected.
TEST_P(CliBadInput, ExitsWithTwoAndSaysWhy) {
  const BadCase& c = GetParam();
  const std::string path = variant(c.name, c.from, c.to);
  const CliRun r = run({"correct", path});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  for (const auto& part : c.message_parts) EXPECT_NE(r.err.find(part), std::string::npos) << part << "\n" << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, CliBadInput,
    ::testing::Values(
        BadCase{"unknown_key", "wheelbase = \"107 in\"", "wheelbase = \"107 in\"\nwheel_base = \"107 in\"", {"wheel_base", "wheelbase"}},
        BadCase{"missing_unit", "length = \"190 in\"", "length = \"190\"", {"vehicles[0].length", "length"}},
        BadCase{"unknown_unit", "length = \"190 in\"", "length = \"190 inch\"", {"vehicles[0].length", "inch", "ft"}},
        BadCase{"wrong_dimension", "length = \"190 in\"", "length = \"190 mph\"", {"vehicles[0].length", "mph", "length"}},
        BadCase{"zero_mass", "weight = \"2832 lbf\"", "weight = \"0 lbf\"", {"vehicles[0].weight"}},
        BadCase{"negative_mass", "weight = \"2832 lbf\"", "weight = \"-2832 lbf\"", {"vehicles[0].weight"}},
        BadCase{"nan", "restitution = 0.15", "restitution = nan", {"impact.restitution"}},
        BadCase{"infinity", "length = \"190 in\"", "length = \"inf in\"", {"vehicles[0].length"}},
        BadCase{"missing_reading", "dv = [\"5.09 mph\", \"-24.19 mph\"]", "", {"vehicles[0].edrs[0]", "dv"}},
        // An EDR on the Chevy's R0 line, where it crosses the centre line: r_P·r_A = −k².
        BadCase{"singular_R", "position = [\"-0.67 ft\", \"0.00 ft\"]", "position = [\"2.544693 ft\", \"0 ft\"]", {"EDR \"C\"", "singular", "R0 line"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, LineNumbersPointAtTheBadValue) {
  const std::string path = variant("line", "length = \"190 in\"", "length = \"190 furlong\"");
  const CliRun r = run({"correct", path});
  EXPECT_EQ(r.code, 2);
  // The line of `length` in the Chevy's table.
  const std::string text = read(path);
  const auto at = text.find("length = \"190 furlong\"");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_NE(r.err.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
  std::filesystem::remove(path);
}

TEST(Cli, MissingFileAndUnknownEdrAndBadFlags) {
  EXPECT_EQ(run({"correct", "/nonexistent/scenario.toml"}).code, 2);
  const CliRun unknown = run({"correct", kIptm, "--edr", "Z"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("\"Z\""), std::string::npos) << unknown.err;
  EXPECT_EQ(run({"correct", kIptm, "--units", "metric"}).code, 2);
  EXPECT_EQ(run({"correct"}).code, 2);
  EXPECT_EQ(run({"frobnicate"}).code, 2);
  EXPECT_EQ(run({"--version"}).code, 0);
}

// `crashfit impact` on the bundled test: the post-impact state of both vehicles, set beside the
// accelerometer, the rate gyro and the EDR-corrected values (issue 3's acceptance).
TEST(Cli, ImpactPrintsBothVehicles) {
  const CliRun r = run({"impact", kIptm});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* printed : {"chevy", "buick", "1.618", "-6.452", "203.5", "204.5", "cg-global", "EDR A", "not sliding"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << "missing " << printed << "\n" << r.out;
}

TEST(Cli, ImpactJsonCarriesTheSchema) {
  const CliRun r = run({"impact", kIptm, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"impulse_W_ns", "critical_impulse_ratio", "energy_loss_j", "sliding"})
    EXPECT_TRUE(j.contains(key) && !j[key].is_null()) << key;
  ASSERT_EQ(j["vehicles"].size(), 2u);
  for (const auto& v : j["vehicles"])
    for (const char* key : {"id", "dv_W_mps", "dv_B_mps", "domega_radps", "pdof_deg", "v_post_W_mps", "omega_post_radps", "ees_mps"})
      EXPECT_TRUE(v.contains(key)) << key;
  EXPECT_EQ(j["vehicles"][0]["id"], "chevy");
  EXPECT_NEAR(j["vehicles"][0]["dv_B_mps"][0].get<double>() / kMph, 1.618, 0.001);
  EXPECT_NEAR(j["vehicles"][0]["dv_B_mps"][1].get<double>() / kMph, -6.452, 0.001);
  // Momentum: m1·Δv1 + m2·Δv2 = 0 (weights 2832 and 3755 lbf).
  const double m1 = 2832.0, m2 = 3755.0;
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(m1 * j["vehicles"][0]["dv_W_mps"][i].get<double>() + m2 * j["vehicles"][1]["dv_W_mps"][i].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(j["edr_cross_check"].size(), 4u);
  EXPECT_FALSE(j["sliding"].get<bool>());
}

// The bundled impact with a fixed object (scenarios/small-overlap-barrier.toml) through impact,
// simulate, fit and report: the 40 mph closing speed along the barrier's normal, all of the energy
// loss the car's, one vehicle to rest, the fitted speed within 1 mph of the 40 mph the rest was
// simulated from (the rest is rounded to 0.1 ft and 1 deg in the file: 39.94 mph measured), and
// the paper's EDR correction refused.
TEST(Cli, FixedObjectScenarioRunsImpactSimulateFitAndReport) {
  const std::string so = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/small-overlap-barrier.toml";
  const CliRun imp = run({"impact", so, "--json"});
  ASSERT_EQ(imp.code, 0) << imp.err;
  const auto j = nlohmann::json::parse(imp.out);
  ASSERT_EQ(j["vehicles"].size(), 1u);
  EXPECT_EQ(j["object"]["name"], "rigid barrier");
  EXPECT_NEAR(j["closing_normal_mps"].get<double>() / kMph, -40.0, 1e-9);
  EXPECT_NEAR(j["separation_normal_mps"].get<double>() / kMph, 4.0, 1e-9);  // e = 0.1
  EXPECT_NEAR(j["vehicles"][0]["energy_j"].get<double>(), j["energy_loss_j"].get<double>(), 1e-9);
  EXPECT_LT(j["vehicles"][0]["domega_radps"].get<double>(), 0.0);  // struck on the left front: yaws to the left
  const CliRun sim = run({"simulate", so, "--json"});
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto js = nlohmann::json::parse(sim.out);
  ASSERT_EQ(js["vehicles"].size(), 1u);
  EXPECT_EQ(js["vehicles"][0]["status"], "at rest");
  const CliRun fit = run({"fit", so, "--json"});
  ASSERT_EQ(fit.code, 0) << fit.err;
  const auto jf = nlohmann::json::parse(fit.out);
  EXPECT_NEAR(jf["parameters"]["taurus.speed_mps"].get<double>() / kMph, 40.0, 1.0);
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_cli_small_overlap";
  const CliRun rep = run({"report", so, "--out", dir.string(), "--posterior-draws", "1600"});
  ASSERT_EQ(rep.code, 0) << rep.err;
  EXPECT_NE(read((dir / "report.html").string()).find("rigid barrier"), std::string::npos);
  const CliRun cor = run({"correct", so});
  EXPECT_EQ(cor.code, 2);
  EXPECT_NE(cor.err.find("model of two vehicles"), std::string::npos) << cor.err;

  // With an EDR on the car the report still runs: it leaves the paper's correction out.
  std::string text = read(so);
  const std::string anchor = "front_overhang = \"39 in\"\n";
  ASSERT_NE(text.find(anchor), std::string::npos);
  text.replace(text.find(anchor), anchor.size(),
               anchor + "\n[[vehicles.edrs]]\nid = \"acm\"\nposition = [\"0 ft\", \"0 ft\"]\naxes = \"vehicle\"\ndv = [\"-40 mph\", \"9 mph\"]\n");
  const auto with_edr = (std::filesystem::temp_directory_path() / "crashfit_cli_small_overlap_edr.toml").string();
  std::ofstream(with_edr) << text;
  const CliRun rep2 = run({"report", with_edr, "--out", dir.string(), "--posterior-draws", "0"});
  EXPECT_EQ(rep2.code, 0) << rep2.err;
}

TEST(Cli, ImpactBadInput) {
  struct Case {
    const char* name;
    const char* from;
    const char* to;
    const char* part;
  } cases[] = {
      {"no_point", "centroid_1 = [\"-8.2 ft\", \"1.46 ft\"]", "", "centroid_1"},
      {"no_model", "model = \"full\"", "", "impact.model"},
      {"zero_closing", "speed = \"27 mph\"", "speed = \"0 mph\"", "not closing"},
      {"separating_normal", "normal = \"-90 deg\"", "normal = \"90 deg\"", "not closing"},
      {"tensile", "model = \"full\"\n", "model = \"ratio\"\nimpulse_ratio = 20\n", "tensile"},
      {"far_outside", "centroid_2 = [\"84.56 in\", \"1.3 ft\"]", "centroid_2 = [\"20 ft\", \"1.3 ft\"]", "outside vehicle"},
      {"apart", "heading = \"-90 deg\"  # Table 3", "position = [\"10 ft\", \"20 ft\"]\nheading = \"-90 deg\"  # Table 3", "do not touch"},
      {"no_normal", "normal = \"-90 deg\"\n", "", "impact.normal"},
  };
  for (const Case& c : cases) {
    std::string path = variant(std::string("impact_") + c.name, c.from, c.to);
    // Second edits: no friction cap for the impossible ratio; the far point on both vehicles; no
    // front bumper position, so that no outline can give the normal.
    const std::pair<std::string, std::pair<std::string, std::string>> second[] = {
        {"tensile", {"friction = 0.6", "friction = \"none\""}},
        {"far_outside", {"centroid_1 = [\"-8.2 ft\", \"1.46 ft\"]", "centroid_1 = [\"-8.2 ft\", \"20 ft\"]"}},
        {"no_normal", {"front_overhang = \"38 in\"\n", ""}}};
    for (const auto& [name, edit] : second) {
      if (name != c.name) continue;
      std::string text = read(path);
      text.replace(text.find(edit.first), edit.first.size(), edit.second);
      std::ofstream(path) << text;
    }
    const CliRun r = run({"impact", path});
    EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.part), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << c.name << "\n" << r.err;
    std::filesystem::remove(path);
  }
}

// `crashfit simulate`: both rest poses beside the evidence (the Chevy's 15.3 ft and 135°), the
// JSON keys, and the CSV and SVG files.
TEST(Cli, SimulateWritesRestPosesCsvAndSvg) {
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_cli_simulate";
  std::filesystem::remove_all(dir);
  const CliRun r = run({"simulate", kIptm, "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* printed : {"chevy", "buick", "at rest", "15.30", "135.0", "Rest against the evidence"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << "missing " << printed << "\n" << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "plan.svg"));
  const std::string csv = read((dir / "chevy_path.csv").string());
  EXPECT_EQ(csv.rfind("t_s,x_m,y_m,heading_rad", 0), 0u);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 10);
  EXPECT_TRUE(std::filesystem::exists(dir / "buick_path.csv"));

  const CliRun j = run({"simulate", kIptm, "--json"});
  ASSERT_EQ(j.code, 0) << j.err;
  const auto json = nlohmann::json::parse(j.out);
  ASSERT_EQ(json["vehicles"].size(), 2u);
  for (const auto& v : json["vehicles"])
    for (const char* key : {"id", "rest_W_m", "rest_heading_deg", "displacement_m", "total_rotation_deg", "time_to_rest_s",
                            "path_length_m", "status"})
      EXPECT_TRUE(v.contains(key)) << key;
  EXPECT_EQ(json["vehicles"][0]["status"], "at rest");
  std::filesystem::remove_all(dir);
}

TEST(Cli, SimulateWithoutARoadIsBadInput) {
  const std::string path = variant("no_road", "[road]\n", "[unused_road]\n");
  const CliRun r = run({"simulate", path});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  std::filesystem::remove(path);
}

}  // namespace app_cli_test
}  // namespace crashfit::app

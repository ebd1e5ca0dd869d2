// The command line end to end, in-process: what a user types, what they see, and the exit code.
#include "app/cli.h"
#include "tests/support/cli.h"

#include "edr/pulse.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace crashfit::app {
namespace {

constexpr double kMph = 0.44704, kFt = 0.3048;
const std::string kIptm = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml";

using test_support::CliRun;
using test_support::read;
using test_support::run;

// A copy of the bundled scenario with one text replaced, written to a temporary file.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read(kIptm);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the bundled scenario no longer contains: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto path = (std::filesystem::temp_directory_path() / ("crashfit_cli_" + name + ".toml")).string();
  std::ofstream(path) << text;
  return path;
}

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
  const CliRun rep = run({"report", so, "--out", dir.string(), "--posterior-draws", "400"});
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

// The impulse model's Δv of the Chevy's CG, in its frame at impact (`crashfit impact --json`).
Eigen::Vector2d impact_dv_chevy() {
  const CliRun r = run({"impact", kIptm, "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  return {j["vehicles"][0]["dv_B_mps"][0].get<double>(), j["vehicles"][0]["dv_B_mps"][1].get<double>()};
}

Eigen::Vector2d vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>()}; }

// The acceptance line of issue 7: `crashfit pulse` on the bundled synthetic pulse of EDR A (the
// scenario's impact spread over a 100 ms haversine, sampled at 2 kHz) recovers the simulated Δv_CG.
TEST(Cli, PulseOnTheBundledSyntheticPulseRecoversTheSimulatedDvCg) {
  const std::string csv = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3-pulse-A.csv";
  const Eigen::Vector2d truth = impact_dv_chevy();  // (0.7235, −2.8841) m/s = (1.618, −6.452) mph
  const CliRun raw = run({"pulse", csv, "--scenario", kIptm, "--edr", "A", "--cfc", "0", "--json"});
  ASSERT_EQ(raw.code, 0) << raw.err;
  const auto j = nlohmann::json::parse(raw.out);
  EXPECT_LT((vec(j["dv_cg_continuous_mps"]) - truth).norm() / truth.norm(), 1e-5);  // 4.5e-6 (1.3e-5 m/s)
  // The rotation during the pulse: Δω·T/2 for a yaw rate rising as the impulse is delivered
  // (haversine, constant lever arm); the lever arm turning with the Chevy moves it by 0.46 %
  // (measured 10.285° against 10.333°).
  const double rotation = j["rotation_rad"].get<double>();
  EXPECT_NEAR(rotation / (j["domega_radps"].get<double>() * j["duration_s"].get<double>() / 2), 1.0, 0.01);  // 0.9954
  // eq. (55) on the same file misses by 38 % (the rotation during the pulse).
  EXPECT_GT((vec(j["dv_cg_instantaneous_mps"]) - truth).norm() / truth.norm(), 0.3);  // 0.381
  // With the default CFC 60 filter the recovery holds to 0.06 %.
  const CliRun cfc = run({"pulse", csv, "--scenario", kIptm, "--edr", "A", "--json"});
  ASSERT_EQ(cfc.code, 0) << cfc.err;
  EXPECT_LT((vec(nlohmann::json::parse(cfc.out)["dv_cg_continuous_mps"]) - truth).norm() / truth.norm(), 1e-3);  // 5.6e-4
}

// --synthesize writes the same pulse as the bundled file (so the file is what the code makes), and
// prints the simulated Δv_CG beside the corrections.
TEST(Cli, PulseSynthesizeWritesTheBundledPulse) {
  const auto path = (std::filesystem::temp_directory_path() / "crashfit_cli_synthetic_A.csv").string();
  const CliRun r = run({"pulse", "--scenario", kIptm, "--edr", "A", "--synthesize", path, "--sample-period", "0.5 ms"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* printed : {"simulated (synthetic truth)", "1.62", "-6.45", "haversine pulse of 100.0 ms", "201 samples"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << "missing " << printed << "\n" << r.out;
  std::istringstream fresh(read(path)), bundled(read(std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3-pulse-A.csv"));
  std::string a, b;
  std::getline(fresh, a);
  std::getline(bundled, b);
  EXPECT_EQ(a, b);  // the header
  int rows = 0;
  double worst = 0.0;
  while (std::getline(fresh, a) && std::getline(bundled, b)) {
    ++rows;
    std::istringstream ia(a), ib(b);
    for (std::string x, y; std::getline(ia, x, ',') && std::getline(ib, y, ',');) {
      worst = std::max(worst, std::abs(std::stod(x) - std::stod(y)) / (1.0 + std::abs(std::stod(y))));
    }
  }
  EXPECT_EQ(rows, 201);
  // A regression snapshot (the bundled file is what this code wrote), checked independently below.
  EXPECT_LT(worst, 1e-9);  // 0 on the machine that wrote it
  // The independent checks of the file: it starts at rest (no force, no yaw rate), lasts the
  // 100 ms pulse, and at its end the force is gone, so the sensor feels only the centripetal
  // acceleration −ω²·r_A of the rigid body (eq. 23 with α = 0 and a_CG = 0), in its module axes
  // (mounted at −90°: a_M = Rot(90°)·a_B).
  const edr::Pulse pulse = edr::read_pulse_csv(path);
  ASSERT_EQ(pulse.t_s.size(), 201u);
  EXPECT_EQ(pulse.t_s.front(), 0.0);
  EXPECT_NEAR(pulse.t_s.back(), 0.1, 1e-15);
  EXPECT_EQ(pulse.ax_M_mps2.front(), 0.0);
  EXPECT_EQ(pulse.ay_M_mps2.front(), 0.0);
  EXPECT_EQ(pulse.yaw_rate_radps.front(), 0.0);
  const double w = pulse.yaw_rate_radps.back();  // 3.6067 rad/s
  const Eigen::Vector2d r_A(-7.80 * kFt, -1.50 * kFt), a_B = -w * w * r_A;
  const Eigen::Vector2d a_M(-a_B.y(), a_B.x());  // Rot(−μ)·a_B = Rot(90°)·a_B
  EXPECT_NEAR(pulse.ax_M_mps2.back(), a_M.x(), 1e-9 * a_M.norm());
  EXPECT_NEAR(pulse.ay_M_mps2.back(), a_M.y(), 1e-9 * a_M.norm());
  std::filesystem::remove(path);
}

// --sweep: the instantaneous correction's error grows with the rotation during the pulse, for every
// EDR; at the Chevy's measured 12.3 deg it is 3.0 mph for EDR A; the chart is written.
TEST(Cli, PulseSweepChartsTheApproximationError) {
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_cli_sweep";
  std::filesystem::remove_all(dir);
  const CliRun t = run({"pulse", "--scenario", kIptm, "--edr", "A", "--sweep", "--out", dir.string()});
  ASSERT_EQ(t.code, 0) << t.err;
  for (const char* printed : {"12.30 *", "EDR D (mph)"})
    EXPECT_NE(t.out.find(printed), std::string::npos) << "missing " << printed << "\n" << t.out;
  const std::string svg = read((dir / "approximation-error.svg").string());
  EXPECT_NE(svg.find("measured: 12.3 deg"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  const CliRun r = run({"pulse", "--scenario", kIptm, "--edr", "A", "--sweep", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["edrs"].size(), 4u);
  for (const auto& e : j["edrs"]) {
    const auto& pts = e["points"];
    ASSERT_EQ(pts.size(), 41u);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      EXPECT_GT(pts[k]["error_instantaneous_mps"].get<double>(), pts[k - 1]["error_instantaneous_mps"].get<double>());
      EXPECT_LT(pts[k]["error_continuous_mps"].get<double>(), 1e-5);  // at most 1.1e-6 m/s
    }
  }
  // At the Chevy's measured 12.3°: the duration is Δω·T/2 = 12.3° solved for T (measured 119.37 ms
  // against 119.05 ms with the 100 ms pulse's Δω: the lever arm's turn again), and the error of
  // eq. (55) is the rigid-body closed form below (measured 1.3569 m/s = 3.035 mph).
  const auto& a = j["edrs"][0];
  const double theta = j["measured_rotation_rad"].get<double>();
  const double T = a["at_measured_rotation"]["duration_s"].get<double>();
  const auto& p100 = a["points"][20];
  ASSERT_EQ(p100["duration_s"].get<double>(), 0.1);
  EXPECT_NEAR(T / (2 * theta / p100["domega_radps"].get<double>()), 1.0, 0.01);  // 1.0027
  // The error in closed form, with the lever arm held (Scurlock, Rich & Poe, eqs. 23 and 55): the
  // CG acceleration a(t) = Δv_CG·s(t) (haversine s), the yaw rate ω(t) = Δω·f(t) (f the share of the
  // impulse delivered), ψ = ∫ω; eq. (55) integrates the sensor's acceleration in the turning frame,
  // ∫Rot(−ψ)·a dt + Δω × r_A − ∫ω² dt·r_A, and subtracts Δω × r_A, so its error is
  // ∫(Rot(−ψ) − I)·a dt − ∫ω² dt·r_A. Δω at T by interpolation of the sweep.
  double dw = 0.0;
  const auto& pts = a["points"];
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double t0 = pts[k - 1]["duration_s"].get<double>(), t1 = pts[k]["duration_s"].get<double>();
    if (T < t0 || T > t1) continue;
    dw = pts[k - 1]["domega_radps"].get<double>() + (T - t0) / (t1 - t0) * (pts[k]["domega_radps"].get<double>() - pts[k - 1]["domega_radps"].get<double>());
  }
  ASSERT_GT(dw, 0.0);
  const Eigen::Vector2d dv = vec(p100["dv_cg_true_mps"]), r_A = vec(a["position_m"]);
  Eigen::Vector2d e = Eigen::Vector2d::Zero();
  double w2 = 0.0;
  const int n = 20000;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * T / n, u = t / T;
    const double s = (1 - std::cos(2 * pi * u)) / T, f = u - std::sin(2 * pi * u) / (2 * pi);
    const double psi = dw * T * (u * u / 2 + (std::cos(2 * pi * u) - 1) / (4 * pi * pi));
    const Eigen::Vector2d acc = dv * s;
    const Eigen::Vector2d turned(std::cos(psi) * acc.x() + std::sin(psi) * acc.y(), -std::sin(psi) * acc.x() + std::cos(psi) * acc.y());
    e += (turned - acc) * (T / n);
    w2 += dw * f * dw * f * (T / n);
  }
  e -= w2 * r_A;
  const double error = a["at_measured_rotation"]["error_instantaneous_mps"].get<double>();
  // The lever arm turns by the rotation, which the closed form leaves out: 0.7 % (1.3664 m/s).
  EXPECT_NEAR(error / e.norm(), 1.0, 0.02);
  std::printf("eq. 55 error at the measured rotation: %.4f m/s (closed form %.4f m/s), T %.2f ms\n", error, e.norm(), T * 1000);
  std::filesystem::remove_all(dir);
}

TEST(Cli, SimulateWithoutARoadIsBadInput) {
  const std::string path = variant("no_road", "[road]\n", "[unused_road]\n");
  const CliRun r = run({"simulate", path});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  std::filesystem::remove(path);
}

// The bundled scenario with its [fit] section replaced by `fit` (the [fit] section is the file's last).
std::string fit_variant(const std::string& name, const std::string& fit) {
  std::string text = read(kIptm);
  const auto at = text.find("\n[fit]\n");
  EXPECT_NE(at, std::string::npos) << "the bundled scenario has no [fit] section";
  if (at != std::string::npos) text.erase(at + 1);
  const auto path = (std::filesystem::temp_directory_path() / ("crashfit_cli_" + name + ".toml")).string();
  std::ofstream(path) << text << fit;
  return path;
}

// `crashfit fit` on the bundled test: exit 0, every JSON key of issues 5 and 12 (the status, the
// configuration with its targets and whether the cross-check is independent, a profile with its
// `determined` flag for every parameter, the quality), and the two SVGs. The profiles are the cheap
// "fixed" kind here; optimizer_fit_test checks the re-optimised ones and the numbers.
TEST(Cli, FitWritesTheJsonAndTheReport) {
  const std::string path = variant("fit_fixed_profile", "max_evaluations = 2000\n", "max_evaluations = 2000\nprofile = \"fixed\"\n");
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_cli_fit";
  std::filesystem::remove_all(dir);
  const CliRun r = run({"fit", path, "--json", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"status", "configuration", "parameters", "profiles", "quality", "targets", "objective", "evaluations",
                          "wall_s", "cross_check"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["configuration"]["variant"], "");
  EXPECT_TRUE(j["configuration"]["cross_check_independent"].get<bool>());
  ASSERT_EQ(j["configuration"]["targets"].size(), 2u);
  for (const auto& t : j["configuration"]["targets"]) EXPECT_FALSE(t["source"].get<std::string>().empty()) << t.dump();
  ASSERT_EQ(j["profiles"].size(), j["parameters"].size());
  for (const auto& p : j["profiles"]) {
    ASSERT_TRUE(p["determined"].is_boolean()) << p.dump();
    EXPECT_EQ(p["determined"].get<bool>(), p["not_determined_because"].empty()) << p.dump();
    EXPECT_FALSE(p["points"].empty());
  }
  EXPECT_TRUE(j["quality"]["consistent"].get<bool>());
  ASSERT_FALSE(j["targets"].empty());
  for (const auto& t : j["targets"]) {
    for (const char* key : {"name", "residual"}) EXPECT_TRUE(t.contains(key)) << key;
    // The tolerance carries its SI unit in the key, as every JSON quantity does (tolerance_m, _rad).
    bool has_tolerance = false;
    for (const auto& [key, value] : t.items()) has_tolerance = has_tolerance || key.rfind("tolerance_", 0) == 0;
    EXPECT_TRUE(has_tolerance) << t.dump();
  }
  ASSERT_FALSE(j["cross_check"].empty());
  for (const auto& c : j["cross_check"])
    for (const char* key : {"edr", "dv_fit_mps", "dv_edr_mps", "diff_mps"}) EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_TRUE(std::filesystem::exists(dir / "fit.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "plan.svg"));
  std::filesystem::remove_all(dir);
  // The table leads with the configuration, its targets, and the intervals with the determined column.
  const CliRun t = run({"fit", path});
  ASSERT_EQ(t.code, 0) << t.err;
  const auto at = [&](const char* text) { return t.out.find(text); };
  for (const char* text : {"Configuration: [fit]", "chevy.rest: documented rest", "The Δv cross-check is independent",
                           "What the evidence determines", "determined", "is not determined by the evidence", "Fit quality"})
    EXPECT_NE(at(text), std::string::npos) << text << "\n" << t.out;
  EXPECT_LT(at("What the evidence determines"), at("Targets (residual"));
  std::filesystem::remove(path);
}

// --variant laboratory adds the rate gyro's Δω: the cross-check is then not independent, and the
// table says so; an unknown variant is bad input.
TEST(Cli, FitVariantLaboratory) {
  const std::string path = variant("fit_lab", "max_evaluations = 2000\n", "max_evaluations = 300\nprofile = \"none\"\n");
  const CliRun r = run({"fit", path, "--variant", "laboratory", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["configuration"]["variant"], "laboratory");
  EXPECT_FALSE(j["configuration"]["cross_check_independent"].get<bool>());
  EXPECT_EQ(j["configuration"]["cross_check_dependent_on"], nlohmann::json::array({"chevy.domega"}));
  EXPECT_EQ(j["configuration"]["targets"].size(), 3u);
  const CliRun t = run({"fit", path, "--variant", "laboratory"});
  EXPECT_NE(t.out.find("NOT independent"), std::string::npos) << t.out;
  const CliRun bad = run({"fit", path, "--variant", "gyro"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("unknown fit variant \"gyro\""), std::string::npos) << bad.err;
  std::filesystem::remove(path);
}

// A fit whose best point stays far from its evidence is a failed computation (exit 1), and its
// table and JSON say so (issue 17): the documented rest moved to 600 ft.
TEST(Cli, FitThatMissesItsEvidenceExitsOne) {
  std::string path = variant("fit_far", "cg_displacement = \"15.3 ft\"", "cg_displacement = \"600 ft\"");
  std::string text = read(path);
  text.replace(text.find("max_evaluations = 2000\n"), 23, "max_evaluations = 100\nprofile = \"none\"\n");
  std::ofstream(path) << text;
  const CliRun r = run({"fit", path, "--json"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("the fit does not reproduce the evidence"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "inconsistent");
  EXPECT_FALSE(j["quality"]["consistent"].get<bool>());
  EXPECT_GT(j["quality"]["max_abs_residual"].get<double>(), 3.0);
  const CliRun t = run({"fit", path});
  EXPECT_EQ(t.code, 1);
  EXPECT_NE(t.out.find("THE FIT DOES NOT REPRODUCE THE EVIDENCE"), std::string::npos) << t.out;
  std::filesystem::remove(path);
}

// The case report of a fit that misses its evidence: the page is written and says so, and the
// command exits 1 as `crashfit fit` does; --fit-variant names the configuration on the page.
TEST(Cli, ReportOfAFitThatMissesItsEvidenceExitsOne) {
  std::string path = variant("report_far", "cg_displacement = \"15.3 ft\"", "cg_displacement = \"600 ft\"");
  std::string text = read(path);
  text.replace(text.find("max_evaluations = 2000\n"), 23, "max_evaluations = 100\nprofile = \"none\"\n");
  text.replace(text.find("trials = 100000"), 15, "trials = 2000");
  std::ofstream(path) << text;
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_cli_report_far";
  std::filesystem::remove_all(dir);
  const CliRun r = run({"report", path, "--out", dir.string(), "--fit-variant", "laboratory", "--posterior-draws", "400"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("the fit does not reproduce the evidence"), std::string::npos) << r.err;
  const std::string page = read((dir / "report.html").string());
  EXPECT_NE(page.find("id=\"fit-inconsistent\""), std::string::npos);
  EXPECT_NE(page.find("[fit.variants.laboratory]"), std::string::npos);
  EXPECT_NE(page.find("--fit-variant laboratory"), std::string::npos);  // the command line that reproduces it
  // The posterior section of the same configuration, with its corner and trace plots.
  EXPECT_NE(page.find("<section id=\"posterior\">"), std::string::npos);
  EXPECT_NE(page.find("data-panel=\"4 4\""), std::string::npos);  // the corner plot's fifth marginal
  EXPECT_NE(page.find("class=\"ensemble-mean\""), std::string::npos);
  EXPECT_EQ(run({"report", path, "--out", dir.string(), "--fit-variant", "gyro"}).code, 2);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(path);
}

const std::string kRestTarget = "[[fit.targets]]\ntarget = \"rest\"\nvehicle = \"chevy\"\n"
                                "tolerance_displacement = \"1 ft\"\ntolerance_rotation = \"5 deg\"\n";
const std::string kSpeedParameter = "[[fit.parameters]]\nparameter = \"speed\"\nvehicle = \"buick\"\n";

// The issue's three bad inputs: each is exit 2 with a message naming the file, the line and the key.
TEST(Cli, FitBadInputIsExitTwo) {
  struct Case {
    const char* name;
    std::string fit;
    const char* message;
    const char* key;
  };
  const Case cases[] = {
      {"fit_no_parameters", "[fit]\n" + kRestTarget, "no free parameters", "fit"},
      {"fit_initial_outside",
       "[fit]\n" + kSpeedParameter + "initial = \"60 mph\"\nbounds = [\"10 mph\", \"50 mph\"]\n" + kRestTarget,
       "the initial value of \"speed\" (60 mph) is outside its bounds [10 mph, 50 mph]", "initial"},
      {"fit_no_tolerance",
       "[fit]\n" + kSpeedParameter + "initial = \"20 mph\"\nbounds = [\"10 mph\", \"50 mph\"]\n" +
           "[[fit.targets]]\ntarget = \"rest\"\nvehicle = \"chevy\"\ntolerance_displacement = \"1 ft\"\n",
       "missing tolerance", "tolerance_rotation"},
  };
  for (const Case& c : cases) {
    const std::string path = fit_variant(c.name, c.fit);
    const CliRun r = run({"fit", path});
    EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(path + ":"), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.name << "\n" << r.err;
    std::filesystem::remove(path);
  }
}

// A scenario without [fit] cannot be fitted: exit 2, pointing at the format.
TEST(Cli, FitWithoutAFitSectionIsBadInput) {
  const std::string path = fit_variant("fit_none", "");
  const CliRun r = run({"fit", path});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("[fit]"), std::string::npos) << r.err;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace crashfit::app

namespace crashfit::app {
namespace {

// crashfit cuts: the bounds and the acceptance in SI JSON, the same for 1 and 2 threads, and a
// negative --samples or a missing [[evidence.rest]] is bad input (exit 2).
TEST(Cli, CutsJsonCarriesBoundsAndAcceptance) {
  const CliRun one = run({"cuts", kIptm, "--samples", "400", "--threads", "1", "--json"});
  ASSERT_EQ(one.code, 0) << one.err;
  const CliRun two = run({"cuts", kIptm, "--samples", "400", "--threads", "2", "--json"});
  ASSERT_EQ(two.code, 0) << two.err;
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  EXPECT_EQ(a["bounds"], b["bounds"]);
  EXPECT_EQ(a["accepted"], b["accepted"]);
  EXPECT_EQ(a["samples"], 400);
  EXPECT_EQ(a["failed"]["total"], 0);
  const double f = a["acceptance_fraction"];
  EXPECT_GT(f, 0.0);  // measured: 0.11 (44 of 400)
  EXPECT_LT(f, 1.0);
  const double lo = a["bounds"]["dv1_magnitude_mps"]["lo"], hi = a["bounds"]["dv1_magnitude_mps"]["hi"];
  EXPECT_GE(lo, 2.0 * kMph);
  EXPECT_LE(hi, 12.0 * kMph);
  EXPECT_TRUE(a["bounds"]["domega2_abs_radps"]["hi"].is_null());  // unbounded: no Buick rest

  EXPECT_EQ(run({"cuts", kIptm, "--samples", "-3"}).code, 2);
  const std::string path = variant("cuts_no_tolerance", "tolerance_displacement = \"3 ft\"", "");
  const CliRun bad = run({"cuts", path});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("uncertainty.cuts.tolerance_displacement"), std::string::npos) << bad.err;
}

// crashfit mc --cuts: the cut trials are counted, the acceptance reported, and the closing-speed
// range of every EDR under the corridor narrower than without the cuts (Figure 25 against 22).
TEST(Cli, McCutsNarrowsTheClosingSpeed) {
  const std::string path = variant("mc_cuts", "samples = 10000", "samples = 1000");
  const CliRun open = run({"mc", path, "--trials", "5000", "--corridor", "paper", "--json"});
  ASSERT_EQ(open.code, 0) << open.err;
  const CliRun cut = run({"mc", path, "--trials", "5000", "--corridor", "paper", "--cuts", "--json"});
  ASSERT_EQ(cut.code, 0) << cut.err;
  const auto a = nlohmann::json::parse(open.out), b = nlohmann::json::parse(cut.out);
  ASSERT_TRUE(b.contains("cuts"));
  ASSERT_EQ(b["cut_acceptance"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& x = a["edrs"][i]["closing_speed_mps"];
    const auto& y = b["edrs"][i]["closing_speed_mps"];
    SCOPED_TRACE(b["edrs"][i]["id"].get<std::string>());
    EXPECT_GT(b["edrs"][i]["rejected_by_cut"].get<int>(), 0);
    EXPECT_LT(y["max"].get<double>() - y["min"].get<double>(), x["max"].get<double>() - x["min"].get<double>());
    const double acceptance = b["cut_acceptance"][i]["acceptance_fraction"];
    EXPECT_GT(acceptance, 0.0);
    EXPECT_LT(acceptance, 1.0);
  }
  const CliRun text = run({"mc", path, "--trials", "2000", "--cuts"});
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("Selection cuts from post-impact simulation"), std::string::npos);
  EXPECT_EQ(text.out.find("nan"), std::string::npos);
}

TEST(Cli, McWeightLikelihoodReportsThePosterior) {
  const CliRun r = run({"mc", kIptm, "--trials", "60", "--corridor", "none", "--weight", "likelihood", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["edrs"].size(), 4u);
  for (const auto& e : j["edrs"]) {
    const auto& post = e["closing_speed_mps"]["posterior"];
    const auto& prior = e["closing_speed_mps"]["prior"];
    ASSERT_FALSE(post.is_null());
    ASSERT_FALSE(prior.is_null());
    SCOPED_TRACE(e["id"].get<std::string>());
    // The weights differ between trials: the effective size is below the count (measured 55.0,
    // 45.2, 22.5, 43.5 of 60), and the prior's equal weights give the count itself.
    EXPECT_LT(post["effective_samples"].get<double>(), 0.95 * post["count"].get<double>());
    EXPECT_DOUBLE_EQ(prior["effective_samples"].get<double>(), prior["count"].get<double>());
    // EDR C reads short of the accelerometer (Table 6); the documented rest pulls its closing
    // speed up (measured mean 24.15 against 21.92 mph).
    if (e["id"] == "C") {
      EXPECT_GT(post["mean"].get<double>(), prior["mean"].get<double>());
    }
  }
  EXPECT_EQ(run({"mc", kIptm, "--weight", "bayes"}).code, 2);
}

}  // namespace
}  // namespace crashfit::app

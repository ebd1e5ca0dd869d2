// `crashfit fit` end to end, in-process (app/src/fit_command.cpp): the JSON and the pictures, a
// variant, a fit that misses its evidence (exit 1, also through `crashfit report`) and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli.h"
#include "tests/support/cli.h"

namespace crashfit::app {
namespace app_fit_command_test {

using namespace test_support;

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
  const CliRun r = run({"report", path, "--out", dir.string(), "--fit-variant", "laboratory", "--posterior-draws", "1600"});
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

// The three bad inputs: each is exit 2 with a message naming the file, the line and the key.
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

}  // namespace app_fit_command_test
}  // namespace crashfit::app

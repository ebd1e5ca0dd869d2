// `crashfit posterior` (app/src/posterior_command.cpp): the JSON keys of issue 15, shards that merge
// into exactly the single run, the EDR's corrected Δv as evidence with the Monte Carlo's σ, priors
// from the file, bad input as exit 2 with the key named, and issue 15's IPTM check (the VBox's
// 27 mph inside every configuration's 95 % interval).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"
#include "tests/support/iptm.h"

namespace crashfit {
namespace app_posterior_command_test {

using test_support::CliRun;
using test_support::read;
using test_support::run;

using crashfit::test::kIptm;

// A copy of the bundled scenario with `extra` appended (more [[fit...]] entries) and one text
// replaced, in a temporary file.
std::string variant(const std::string& name, const std::string& extra, const std::string& from = "",
                    const std::string& to = "") {
  std::string text = read(kIptm);
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "the bundled scenario no longer contains: " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  text += extra;
  const auto path = (std::filesystem::temp_directory_path() / ("crashfit_posterior_" + name + ".toml")).string();
  std::ofstream(path) << text;
  return path;
}

// The result without what depends on how it ran (wall time, threads).
nlohmann::json result_of(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("wall_s");
  j.erase("threads");
  return j;
}

TEST(PosteriorCommand, JsonHasTheIssuesKeysAndShardsMergeIntoTheSingleRun) {
  const std::vector<std::string> common = {"--draws", "320", "--walkers", "10", "--warmup", "10", "--json", "--probability", "buick.speed > 30 mph"};
  std::vector<std::string> single = {"posterior", kIptm};
  single.insert(single.end(), common.begin(), common.end());
  const CliRun r = run(single);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"parameters", "derived", "draws", "walkers", "failed", "acceptance", "wall_s", "probabilities", "predictive"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["parameters"].size(), 5u);
  for (const auto& q : j["parameters"]) {
    for (const char* key : {"name", "prior", "mean", "median", "q025", "q975", "q05", "q95", "rhat", "ess_bulk", "ess_tail"})
      EXPECT_TRUE(q.contains(key)) << key << " " << q.dump();
    EXPECT_LE(q["q025"].get<double>(), q["median"].get<double>());
    EXPECT_LE(q["median"].get<double>(), q["q975"].get<double>());
  }
  bool dv = false;
  for (const auto& q : j["derived"]) dv = dv || q["name"] == "chevy.dv_cg_mps";
  EXPECT_TRUE(dv);
  EXPECT_EQ(j["draws"].get<std::uint64_t>(), 320u);
  ASSERT_EQ(j["probabilities"].size(), 1u);

  const auto dir = std::filesystem::temp_directory_path() / "crashfit_posterior_shards";
  std::filesystem::create_directories(dir);
  std::vector<std::string> merge = {"posterior", kIptm, "--merge"};
  for (const char* shard : {"1/2", "0/2"}) {
    std::vector<std::string> args = {"posterior", kIptm, "--draws", "320", "--walkers", "10", "--warmup", "10", "--shard", shard, "--threads", "1"};
    const CliRun s = run(args);
    ASSERT_EQ(s.code, 0) << s.err;
    // The part carries the sampling phase's KDE kernels: the warm-up's last 5 steps of 10 walkers.
    const nlohmann::json pj = nlohmann::json::parse(s.out);
    EXPECT_EQ(pj["warmup_kernels"].get<std::uint64_t>(), 1024u);
    EXPECT_EQ(pj["runs"][0]["kernels"].size(), 5u * 10u * 5u);
    const std::string part = (dir / (std::string("part") + shard[0] + ".json")).string();
    std::ofstream(part) << s.out;
    merge.push_back(part);
  }
  merge.insert(merge.end(), common.begin(), common.end());
  const CliRun m = run(merge);
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(result_of(m.out), result_of(r.out));
  std::filesystem::remove_all(dir);
}

TEST(PosteriorCommand, EdrDvTargetTakesItsSigmaFromTheMonteCarlo) {
  const std::string path = variant("edr", "\n[[fit.targets]]\ntarget = \"edr_dv\"\nvehicle = \"chevy\"\nedr = \"C\"\n"
                                          "[[fit.targets]]\ntarget = \"speed\"\nvehicle = \"buick\"\nspeed = \"27 mph\"\n"
                                          "tolerance = \"2 mph\"\nsigma = \"3 mph\"\n");
  const CliRun r = run({"posterior", path, "--draws", "320", "--walkers", "10", "--warmup", "10", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("EDR C of chevy: sigma of the corrected dv from the Monte Carlo"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  int edr_rows = 0;
  for (const auto& p : j["predictive"]) {
    if (p["target"] == "chevy.edr_C") {
      ++edr_rows;
      EXPECT_GT(p["sigma"].get<double>(), 0.0);
    }
    if (p["target"] == "buick.speed") {
      EXPECT_NEAR(p["sigma"].get<double>(), 3 * 0.44704, 1e-12);  // sigma, not the tolerance
    }
  }
  EXPECT_EQ(edr_rows, 2);  // x and y
  std::filesystem::remove(path);
}

// Issue 15's check 3 (docs/validation.md, "IPTM 2018 test 3: the Buick's speed"): in every
// configuration the 95 % interval of the Buick's speed holds the VBox's 27 mph. (a), the real case,
// runs the default sampler and must also meet the issue's sampling goal, every parameter's bulk
// ESS ≥ 400 and R̂ ≤ 1.01, without a warning: measured [24.6, 39.0] mph, R̂ 1.003-1.004, smallest
// bulk ESS 10508, 16 s on 2 cores. (b), each EDR's corrected Δv and all four, and (c), the rate
// gyro, run half the default draws for CI's time (8.5 s each; R̂ 1.017-1.037, so only the
// intervals are checked; the validation script runs them at the default): measured (mph) EDR A
// [24.18, 30.74], B [23.49, 29.74], C [23.12, 29.31], D [24.42, 35.50], all four [23.61, 28.03],
// the gyro [25.05, 29.73].
TEST(PosteriorCommand, IptmIntervalsHoldTheVBoxSpeed) {
  constexpr double kMph = 0.44704;
  for (const char* v : {"", "edr_A", "edr_B", "edr_C", "edr_D", "edr_all", "laboratory"}) {
    std::vector<std::string> args = {"posterior", kIptm, "--json"};
    if (*v != 0) args.insert(args.end(), {"--variant", v, "--draws", "32000"});
    const CliRun r = run(args);
    ASSERT_EQ(r.code, 0) << v << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const auto& q : j["parameters"]) {
      if (q["name"] == "buick.speed") {
        EXPECT_LE(q["q025"].get<double>(), 27.0 * kMph) << v;
        EXPECT_GE(q["q975"].get<double>(), 27.0 * kMph) << v;
      }
      if (*v == 0) {
        EXPECT_GE(q["ess_bulk"].get<double>(), 400.0) << q["name"];
        EXPECT_LE(q["rhat"].get<double>(), 1.01) << q["name"];
      }
    }
    if (*v == 0) {
      EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
    }
  }
}

TEST(PosteriorCommand, BadInputIsExitTwoAndNamesTheKey) {
  const auto expect_bad = [](const std::vector<std::string>& args, const std::string& says) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  expect_bad({"posterior", kIptm, "--draws", "10"}, "--draws");
  expect_bad({"posterior", kIptm, "--draws", "320", "--probability", "ford.speed > 3 mph"}, "unknown quantity \"ford.speed\"");
  expect_bad({"posterior", kIptm, "--draws", "320", "--walkers", "10", "--shard", "5/2"}, "--shard");
  expect_bad({"posterior", kIptm, "--draws", "320", "--walkers", "10", "--shard", "0/2", "--json"}, "--shard");
  expect_bad({"posterior", kIptm, "--draws", "320", "--walkers", "10", "--mode-jumps", "0.6", "--kde-moves", "0.5"},
             "posterior.kde_fraction");
  expect_bad({"posterior", kIptm, "--draws", "320", "--warmup-kernels", "-1"}, "--warmup-kernels");
  const std::string no_source = variant("no_source", "", "bounds = [0.55, 0.9]", "bounds = [0.55, 0.9]\nprior = \"normal\"\nprior_mean = 0.75\nprior_sd = 0.05");
  expect_bad({"posterior", no_source, "--draws", "320"}, "prior_source");
  const std::string mode = variant("mode", "", "bounds = [0.55, 0.9]",
                                   "bounds = [0.55, 0.9]\nprior = \"triangular\"\nprior_mode = 0.95\nprior_source = \"x\"");
  expect_bad({"posterior", mode, "--draws", "320"}, "prior_mode");
  const std::string unknown_edr = variant("unknown_edr", "\n[[fit.targets]]\ntarget = \"edr_dv\"\nvehicle = \"chevy\"\nedr = \"Z\"\n");
  expect_bad({"posterior", unknown_edr, "--draws", "320"}, "unknown EDR \"Z\"");
  for (const auto& p : {no_source, mode, unknown_edr}) std::filesystem::remove(p);
}

}  // namespace app_posterior_command_test
}  // namespace crashfit

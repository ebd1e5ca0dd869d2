// `crashfit mc` and `crashfit cuts` end to end, in-process (app/src/mc_command.cpp, app/src/cuts_command.cpp):
// the cuts' bounds, the Monte Carlo narrowed by them, and the Monte Carlo weighted by the likelihood
// of each trial's rest.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli.h"
#include "tests/support/cli.h"
#include "tests/support/conversions.h"

namespace crashfit::app {
namespace app_mc_command_test {

using namespace test_support;
using crashfit::test::kMph;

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

}  // namespace app_mc_command_test
}  // namespace crashfit::app

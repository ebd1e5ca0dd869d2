// The JSON of `crashfit mc` (report/mc_json.h): shards merged through their partial results give
// the single run's JSON and tables, and the JSON has the documented schema in SI.
#include "report/mc_json.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/iptm.h"
#include "tests/support/mc_study.h"
#include "report/mc_report.h"
#include "uncertainty/mc_shard.h"
#include "tests/support/conversions.h"

namespace crashfit::report {
namespace report_mc_json_test {

using crashfit::test::kMph;

// The run-environment keys, which differ between a direct run and a merge by nature.
nlohmann::json without_environment(nlohmann::json j) {
  j.erase("threads");
  j.erase("wall_time_s");
  j.erase("merged_shards");
  return j;
}

std::string from(const std::string& text, const std::string& marker) { return text.substr(text.find(marker)); }

TEST(McJson, ShardsThroughJsonGiveTheSingleRun) {
  const scenario::Scenario s = test::iptm_scenario();
  const uncertainty::McResult single = uncertainty::run_monte_carlo(s, test::two_corridor_study(12345));
  std::vector<uncertainty::McResult> parts;
  for (std::uint64_t k = 0; k < 4; ++k) {
    uncertainty::McConfig c = test::two_corridor_study(12345);
    c.shard = {k, 4};
    c.threads = 1;
    const std::string text = uncertainty::mc_partial_json(uncertainty::run_monte_carlo(s, c), "v1").dump();
    parts.push_back(uncertainty::mc_from_partial_json(nlohmann::json::parse(text), "part" + std::to_string(k), "v1"));
  }
  const uncertainty::McResult merged = uncertainty::merge_shards(parts, {"part0", "part1", "part2", "part3"});
  EXPECT_EQ(without_environment(mc_json(merged, "v1")).dump(), without_environment(mc_json(single, "v1")).dump());
  const std::string a = mc_table(single, units::DisplaySystem::US, "v1");
  const std::string b = mc_table(merged, units::DisplaySystem::US, "v1");
  EXPECT_EQ(from(a, "Uncertain inputs"), from(b, "Uncertain inputs"));
  EXPECT_NE(b.find("merged from 4 shards"), std::string::npos);
}

TEST(McJson, JsonSchemaInSi) {
  const uncertainty::McResult r = uncertainty::run_monte_carlo(test::iptm_scenario(), test::two_corridor_study(4000));
  const nlohmann::json j = mc_json(r, "v1");
  EXPECT_EQ(j["crashfit_version"], "v1");
  EXPECT_EQ(j["seed"], 20180521u);
  EXPECT_EQ(j["trials"], 4000u);
  EXPECT_EQ(j["threads"], 2u);
  EXPECT_EQ(j["scenario"]["sha256"].get<std::string>().size(), 64u);
  ASSERT_EQ(j["corridors"].size(), 2u);
  EXPECT_EQ(j["corridors"][1]["model"], "paper");
  EXPECT_NEAR(j["corridors"][1]["threshold_mps"].get<double>(), 4.4 / 3.6, 1e-12);
  ASSERT_EQ(j["edrs"].size(), 8u);
  const nlohmann::json& a = j["edrs"][0];
  EXPECT_EQ(a["id"], "A");
  EXPECT_EQ(a["vehicle"], "chevy");
  EXPECT_EQ(a["corridor"], "none");
  EXPECT_EQ(a["trials"], 4000u);
  EXPECT_EQ(a["failed"]["total"], 0u);
  for (const char* reason : {"singular", "no_impulse", "invalid_input", "no_closing_speed"})
    EXPECT_EQ(a["failed"][reason], 0u);
  for (const char* q :
       {"dv_cg_x_mps", "dv_cg_y_mps", "dv_cg_magnitude_mps", "domega_radps", "pdof_deg", "closing_speed_mps"}) {
    const nlohmann::json& o = a[q];
    for (const char* k : {"best", "min", "max", "p2_5", "p50", "p97_5"}) ASSERT_TRUE(o[k].is_number()) << q << " " << k;
    EXPECT_LE(o["min"].get<double>(), o["p2_5"].get<double>()) << q;
    EXPECT_LE(o["p2_5"].get<double>(), o["p50"].get<double>()) << q;
    EXPECT_LE(o["p50"].get<double>(), o["p97_5"].get<double>()) << q;
    EXPECT_LE(o["p97_5"].get<double>(), o["max"].get<double>()) << q;
  }
  EXPECT_NEAR(a["dv_cg_x_mps"]["best"].get<double>() / kMph, 1.624, 5e-4);         // Table 5
  EXPECT_NEAR(a["closing_speed_mps"]["best"].get<double>() / kMph, 25.818, 5e-4);  // Table 7
  EXPECT_NEAR(a["pdof_deg"]["best"].get<double>(), -75.2, 0.05);                   // atan2(-6.169, 1.624) = -75.25 deg
  EXPECT_EQ(j["edrs"][1]["corridor"], "paper");
}

}  // namespace report_mc_json_test
}  // namespace crashfit::report

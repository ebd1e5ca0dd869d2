// The shard file format (uncertainty/mc_shard.h): a shard's partial result survives JSON exactly,
// and the reader refuses what is not a partial result of this version, naming the file and key.
#include "uncertainty/mc_shard.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/iptm.h"
#include "tests/support/mc_study.h"
#include "units/input_error.h"

namespace crashfit::uncertainty {
namespace uncertainty_mc_shard_test {

TEST(McShard, PartialJsonRoundTripsExactly) {
  const McResult r = run_monte_carlo(test::iptm_scenario(), test::two_corridor_study(5000));
  const std::string text = mc_partial_json(r, "v1").dump();
  const McResult back = mc_from_partial_json(nlohmann::json::parse(text), "p.json", "v1");
  EXPECT_TRUE(same_result(r, back));
  EXPECT_EQ(back.threads, r.threads);
  EXPECT_EQ(back.wall_time_s, r.wall_time_s);
}

TEST(McShard, PartialReaderRefusesBadFiles) {
  const McResult r = run_monte_carlo(test::iptm_scenario(), test::two_corridor_study(1000));
  const nlohmann::json good = mc_partial_json(r, "v1");
  auto refused = [](const nlohmann::json& j, const std::string& version, const std::string& part) {
    try {
      (void)mc_from_partial_json(j, "p.json", version);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "p.json");
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  refused(nlohmann::json{{"kind", "something else"}}, "v1", "not a partial Monte Carlo result");
  refused(good, "v2", "written by crashfit v1");
  nlohmann::json bad = good;
  bad["runs"][0]["stats"][0]["count"] = 999;
  refused(bad, "v1", "do not add up");
  bad = good;
  bad["runs"][0].erase("trials");
  refused(bad, "v1", "runs[0].trials");
}

}  // namespace uncertainty_mc_shard_test
}  // namespace crashfit::uncertainty

// The table of `crashfit mc` (report/mc_report.h): it says what it shows, in the paper's layouts.
#include "report/mc_report.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/iptm.h"
#include "tests/support/mc_study.h"

namespace crashfit::report {
namespace report_mc_report_test {

TEST(McReport, Tables) {
  const uncertainty::McResult r = uncertainty::run_monte_carlo(test::iptm_scenario(), test::two_corridor_study(4000));
  const std::string t = mc_table(r, units::DisplaySystem::US, "v1");
  for (const char* part :
       {"Table 5 layout", "Table 7 layout", "Δv_x (mph)", "closing speed (mph)", "1.624 +", "25.818 +", "-6.169 +",
        "Trials by outcome", "corridor: none", "Δv corridor: paper", "vehicles.chevy.edrs.A.position",
        "(±4.00 in, ±2.00 in) along the vehicle's axes", "([-12.00, 0.00] in, ±0.00 in)", "±4.80 %"}) {
    EXPECT_NE(t.find(part), std::string::npos) << part;
  }
  const std::string si = mc_table(r, units::DisplaySystem::SI, "v1");
  EXPECT_NE(si.find("closing speed (km/h)"), std::string::npos);
}

}  // namespace report_mc_report_test
}  // namespace crashfit::report

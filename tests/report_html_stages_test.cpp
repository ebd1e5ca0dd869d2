// The stages' tables of the case report (report/src/html_stages.cpp): the EDR correction, the impact and
// the rest poses, with the stages' numbers in display units.
#include "html_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "markup.h"
#include "report/table.h"
#include "tests/support/fixed_object.h"
#include "tests/support/html_case.h"
#include "vehicle/outline.h"

namespace crashfit::report {
namespace report_html_stages_test {

using namespace crashfit::test;  // the page readers and the IPTM case (tests/support/html_case.h)

TEST_F(IptmReport, TablesShowTheStagesNumbersInDisplayUnits) {
  const std::string& p = *page_;
  // The Chevy's simulated CG displacement and total rotation, as the rest table writes them (ft, deg).
  const auto& chevy = k_->c.event.vehicles[0].trajectory;
  EXPECT_NE(p.find("<td class=\"num\">" + fixed(units::from_si(chevy.cg_displacement_m, "ft"), 2) + "</td>"), std::string::npos);
  EXPECT_NE(p.find("<td class=\"num\">" + fixed(chevy.total_rotation_rad * 180.0 / std::numbers::pi, 1) + "</td>"),
            std::string::npos);
  // Every EDR is in the correction table, with its |Δv| at the CG in mph.
  for (const auto& e : k_->c.correction->edrs) {
    ASSERT_TRUE(e.result.corrected);
    EXPECT_NE(p.find("<td>" + e.edr->id + "</td><td>chevy</td>"), std::string::npos) << e.edr->id;
    EXPECT_NE(p.find("<td class=\"num\">" + fixed(units::from_si(e.result.corrected->dv_1_mag_mps, "mph"), 2) + "</td>"),
              std::string::npos);
  }
  // Every piece of evidence appears with its source.
  for (const auto& a : k_->s.evidence.accelerometers) EXPECT_NE(p.find("<td>" + a.source + "</td>"), std::string::npos);
  for (const auto& c : k_->s.evidence.crush_profiles) EXPECT_NE(p.find("<td>" + c.source + "</td>"), std::string::npos);
  for (const char* section : {"id=\"summary\"", "id=\"plan\"", "id=\"correction\"", "id=\"impact\"", "id=\"rest\"",
                              "id=\"provenance\""}) {
    EXPECT_NE(p.find(section), std::string::npos) << section;
  }
  EXPECT_EQ(p.find("id=\"monte-carlo\""), std::string::npos);  // not run here
  // Without [fit] the summary says that the event shown is the file's motion, not a reconstruction.
  EXPECT_NE(between(p, "<section id=\"summary\">", "</section>").find("not a reconstruction"), std::string::npos);
  EXPECT_EQ(p.find("input type=\"radio\" name=\"event\""), std::string::npos);
}

}  // namespace report_html_stages_test
}  // namespace crashfit::report

// The summary of the case report (report/src/html_summary.cpp): without a [fit] it says the event is
// the file's own motion, and it lists every vehicle with its weight in display units and the
// evidence with its sources.
#include "html_parts.h"

#include <gtest/gtest.h>

#include <string>

#include "markup.h"
#include "tests/support/html_case.h"

namespace crashfit::report::html {
namespace report_html_summary_test {

TEST(HtmlSummary, VehiclesAndEvidenceWithoutAFit) {
  const auto k = test::case_of(scenario::load_scenario_file(test::kScenario));
  const std::string s = summary_section(k->c, Display{units::DisplaySystem::US});
  EXPECT_EQ(s.rfind("<section id=\"summary\">", 0), 0u);
  EXPECT_NE(s.find("The scenario has no [fit]"), std::string::npos);
  EXPECT_EQ(s.find("id=\"reconstruction\""), std::string::npos);
  for (const auto& v : k->s.vehicles) {
    EXPECT_NE(s.find("<td>" + v.id + "</td>"), std::string::npos) << v.id;
    // The weight m·g in lbf, as the table's header says.
    const std::string lbf = fixed(units::from_si(v.mass_kg * geom::kStandardGravity_mps2, "lbf"), 0);
    EXPECT_NE(s.find("<td class=\"num\">" + lbf + "</td>"), std::string::npos) << v.id << " " << lbf;
  }
  EXPECT_NE(s.find("weight (lbf)"), std::string::npos);
  EXPECT_NE(s.find("Evidence, with its sources"), std::string::npos);
  for (const auto& r : k->s.evidence.rests) EXPECT_NE(s.find(xml_escape(r.source)), std::string::npos) << r.source;
}

}  // namespace report_html_summary_test
}  // namespace crashfit::report::html

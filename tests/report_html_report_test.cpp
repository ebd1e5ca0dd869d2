// The case report's page (report/html_report.h): self-contained (it fetches nothing), it survives a
// refused impact and hostile text. Its parts are tested beside their files (report_html_*_test.cpp);
// the browser half of the checks (it renders, plays) is tests/browser/report_test.mjs.
#include "report/html_report.h"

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
namespace report_html_report_test {

using namespace crashfit::test;  // the page readers and the IPTM case (tests/support/html_case.h)

TEST_F(IptmReport, FetchesNothing) {
  const std::string& p = *page_;
  EXPECT_EQ(p.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(p.find("</html>"), std::string::npos);
  // The only URL is the SVG namespace name, which no browser fetches.
  EXPECT_EQ(count(p, "://"), count(p, "xmlns=\"http://www.w3.org/2000/svg\""));
  for (const char* fetching : {"<link", "<img", "<iframe", " src=", "@import", "url(", "fetch(", "XMLHttpRequest"}) {
    EXPECT_EQ(p.find(fetching), std::string::npos) << fetching;
  }
  EXPECT_NE(p.find("default-src 'none'"), std::string::npos);  // and the page forbids it itself
  EXPECT_FALSE(std::regex_search(p, std::regex("\\b(nan|inf|NaN|Infinity)\\b")));
}

TEST(HtmlReport, RefusedImpactStillGivesAPageThatSaysSo) {
  // The Buick driven away from the Chevy: the vehicles are not closing at the impact point.
  scenario::Scenario s = scenario::load_scenario_file(kScenario);
  s.impact->motion_2->v_W_mps = -s.impact->motion_2->v_W_mps;
  const auto k = case_of(std::move(s));
  ASSERT_NE(k->c.event.impact.result.status, sim::ImpactStatus::Ok);
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::US, html_report_defaults());
  EXPECT_NE(p.find("The impulse model refused the impact: " + std::string(sim::status_name(k->c.event.impact.result.status))),
            std::string::npos);
  EXPECT_EQ(p.find("id=\"play\""), std::string::npos);
  EXPECT_EQ(count(p, "class=\"at-impact\""), 2);
  EXPECT_EQ(count(p, "class=\"at-rest\""), 0);
  EXPECT_NE(p.find("</html>"), std::string::npos);
}

TEST(HtmlReport, TextFromTheScenarioIsEscaped) {
  scenario::Scenario s = scenario::load_scenario_file(kScenario);
  s.name = "Test </script><script>alert(1)</script> & \"quotes\"";
  s.evidence.rests[0].source = "<img src=x onerror=alert(2)>";
  const auto k = case_of(std::move(s));
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::US, html_report_defaults());
  EXPECT_EQ(p.find("<script>alert"), std::string::npos);
  EXPECT_EQ(p.find("<img"), std::string::npos);
  EXPECT_NE(p.find("Test &lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;quotes&quot;"), std::string::npos);
  // Two <script> elements: the playback data and the page's own script.
  EXPECT_EQ(count(p, "<script"), 2);
}

}  // namespace report_html_report_test
}  // namespace crashfit::report

// The pieces the case report's sections share (report/src/html_parts.cpp): an HTML table escapes its
// text and marks its number columns, an SVG made scalable gets the viewBox of its own size (and one
// that has a viewBox is left alone), and the events shown are the fitted one first.
#include "html_parts.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/html_case.h"

namespace crashfit::report::html {
namespace report_html_parts_test {

TEST(HtmlParts, TableEscapesAndMarksNumberColumns) {
  const Table t{{"name", "value"}, {{"a<b", "1.5"}}, {false, true}};
  const std::string h = html_table(t, "R&D");
  EXPECT_NE(h.find("<caption>R&amp;D</caption>"), std::string::npos);
  EXPECT_NE(h.find("<th>name</th><th class=\"num\">value</th>"), std::string::npos);
  EXPECT_NE(h.find("<td>a&lt;b</td><td class=\"num\">1.5</td>"), std::string::npos);
  EXPECT_EQ(html_table(t).find("<caption>"), std::string::npos);
}

TEST(HtmlParts, AsPrintedFoldsTheEscapedText) {
  EXPECT_EQ(as_printed("crashfit x", "a < b\n"),
            "<details><summary>The full output of <code>crashfit x</code></summary><pre>a &lt; b\n</pre></details>\n");
}

TEST(HtmlParts, ScalableGivesTheViewBoxOfItsSize) {
  const std::string svg = "<svg width=\"120\" height=\"80.5\" xmlns=\"http://www.w3.org/2000/svg\"></svg>";
  const auto [w, h] = svg_size(svg);
  EXPECT_EQ(w, 120.0);
  EXPECT_EQ(h, 80.5);
  EXPECT_EQ(scalable(svg).rfind("<svg viewBox=\"0 0 120.00 80.50\" width=\"120\"", 0), 0u);
  const std::string boxed = "<svg viewBox=\"0 0 1 1\" width=\"5\" height=\"5\"></svg>";
  EXPECT_EQ(scalable(boxed), boxed);
  EXPECT_EQ(scalable("<svg></svg>"), "<svg></svg>");
}

TEST(HtmlParts, WithoutAFitTheFilesMotionIsTheOnlyEvent) {
  const auto k = test::case_of(scenario::load_scenario_file(test::kScenario));
  const std::vector<ShownEvent> events = shown_events(k->c);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].id, "file");
  EXPECT_EQ(events[0].event, &k->c.event);
}

}  // namespace report_html_parts_test
}  // namespace crashfit::report::html

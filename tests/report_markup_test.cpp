// The markup escape: every character with a meaning in XML or HTML becomes its entity, the rest
// passes unchanged (a scenario's names reach SVG and HTML through it).
#include "markup.h"

#include <gtest/gtest.h>

namespace crashfit::report {
namespace report_markup_test {

TEST(XmlEscape, TheFiveMarkupCharacters) {
  EXPECT_EQ(xml_escape(R"(<a href="x">Tom's & Jerry's</a>)"),
            "&lt;a href=&quot;x&quot;&gt;Tom&#39;s &amp; Jerry&#39;s&lt;/a&gt;");
}

TEST(XmlEscape, OtherTextIsUnchanged) {
  EXPECT_EQ(xml_escape(""), "");
  EXPECT_EQ(xml_escape("Δv 27 mph, ψ = −90°"), "Δv 27 mph, ψ = −90°");  // UTF-8 passes byte for byte
  EXPECT_EQ(xml_escape("&amp;"), "&amp;amp;");  // already escaped text is escaped again, not guessed at
}

}  // namespace report_markup_test
}  // namespace crashfit::report

namespace crashfit::report {
namespace report_markup_test {

// Words folded at spaces into lines of at most N code points: every word kept in order, no line
// longer than N unless it is one word, and "Δv" counts as 2 characters, not its 3 bytes.
TEST(Markup, WrapWordsFoldsAtSpacesCountingCodePoints) {
  const std::vector<std::string> lines = wrap_words("the Δv of the Chevy at its CG", 10);
  EXPECT_EQ(lines, (std::vector<std::string>{"the Δv of", "the Chevy", "at its CG"}));  // "the Δv of" is 9 code points, 10 bytes
  EXPECT_EQ(wrap_words("incomprehensibilities x", 5), (std::vector<std::string>{"incomprehensibilities", "x"}));
  EXPECT_TRUE(wrap_words("", 5).empty());
}

}  // namespace report_markup_test
}  // namespace crashfit::report

// The pictures' opening (report/src/svg.h): the root element with the size, the font and the viewBox
// as given, and the white background.
#include "svg.h"

#include <gtest/gtest.h>

#include <string>

namespace crashfit::report {
namespace report_svg_test {

TEST(Svg, OpenWritesTheRootAndTheBackground) {
  EXPECT_EQ(svg_open("760.00", "440.00", "12"),
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760.00\" height=\"440.00\" font-family=\"sans-serif\" "
            "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
}

TEST(Svg, OpenWithAViewBox) {
  const std::string s = svg_open("1000.00", "812.50", "22.00", "0 0 1000.00 812.50");
  EXPECT_EQ(s.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000.00\" height=\"812.50\" viewBox=\"0 0 1000.00 "
                    "812.50\" font-family=\"sans-serif\" font-size=\"22.00\">\n",
                    0),
            0u);
}

}  // namespace report_svg_test
}  // namespace crashfit::report

// The case report's style sheet and script (report/src/assets.h) are the bytes of report/assets/ as
// compiled in, and the script cannot end its <script> element early.
#include "assets.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace crashfit::report {
namespace report_assets_test {

std::string file_text(const std::string& name) {
  std::ifstream f(std::string(CRASHFIT_SOURCE_DIR) + "/report/assets/" + name, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Assets, AreTheFilesBytes) {
  const std::string css = file_text("report.css"), js = file_text("report.js");
  ASSERT_FALSE(css.empty());
  ASSERT_FALSE(js.empty());
  EXPECT_EQ(std::string(report_css()), css);
  EXPECT_EQ(std::string(report_js()), js);
}

TEST(Assets, NeitherEndsItsElement) {
  EXPECT_EQ(std::string(report_css()).find("</style"), std::string::npos);
  EXPECT_EQ(std::string(report_js()).find("</script"), std::string::npos);
  EXPECT_NE(std::string(report_css()).find("#plan-view"), std::string::npos);
  EXPECT_NE(std::string(report_js()).find("playback-data"), std::string::npos);
}

}  // namespace report_assets_test
}  // namespace crashfit::report

// The provenance of the case report (report/src/html_provenance.cpp): the file's hash, the seed, the
// version and the command that reproduces the page.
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
namespace report_html_provenance_test {

using namespace crashfit::test;  // the page readers and the IPTM case (tests/support/html_case.h)

TEST_F(IptmReport, ProvenanceIsTheFilesHashSeedVersionAndCommand) {
  const std::string& p = *page_;
  std::ifstream f(kScenario, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(p.find("<td>" + geom::sha256_hex(bytes) + "</td>"), std::string::npos);  // of the file's bytes as read
  EXPECT_NE(p.find("<td>20180521</td>"), std::string::npos);                   // [scenario] seed
  EXPECT_NE(p.find("<td>v-test-1</td>"), std::string::npos);
  EXPECT_NE(p.find("rtol 1e-08, atol 1e-08"), std::string::npos);              // trajectory_defaults()
  EXPECT_NE(p.find("<td>1.25 s</td>"), std::string::npos);                     // the wall time
  EXPECT_NE(p.find("--out &#39;my out/&#39;</pre>"), std::string::npos);        // the command, escaped
}

}  // namespace report_html_provenance_test
}  // namespace crashfit::report

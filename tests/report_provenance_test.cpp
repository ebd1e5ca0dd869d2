// The JSON outputs' provenance header (report/src/provenance.h): the version and the scenario's name and
// file, and its SHA-256 where given, and nothing else.
#include "provenance.h"

#include <gtest/gtest.h>

namespace crashfit::report {
namespace report_provenance_test {

TEST(Provenance, VersionAndScenario) {
  const nlohmann::json j = provenance_json("v1", "case", "case.toml");
  EXPECT_EQ(j.dump(), R"({"crashfit_version":"v1","scenario":{"file":"case.toml","name":"case"}})");
}

TEST(Provenance, WithTheFilesHash) {
  const nlohmann::json j = provenance_json("v1", "case", "case.toml", "ab12");
  EXPECT_EQ(j.dump(), R"({"crashfit_version":"v1","scenario":{"file":"case.toml","name":"case","sha256":"ab12"}})");
}

}  // namespace report_provenance_test
}  // namespace crashfit::report

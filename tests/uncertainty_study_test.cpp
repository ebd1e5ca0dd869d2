// The header every study's result begins with (uncertainty/study.h).
#include "uncertainty/study.h"

#include <gtest/gtest.h>

namespace crashfit::uncertainty {
namespace uncertainty_study_test {

// The header names the scenario by the SHA-256 of its text: FIPS 180-2's test vector "abc" gives
// its published digest, so two files that differ in one byte give two headers.
TEST(Study, HeaderNamesTheScenarioByItsText) {
  scenario::Scenario s;
  s.name = "bench test";
  s.file = "cases/a.toml";
  s.text = "abc";
  s.display = units::DisplaySystem::SI;
  s.seed = 20180521;
  const StudyHeader h = study_header(s);
  EXPECT_EQ(h.scenario_name, "bench test");
  EXPECT_EQ(h.scenario_file, "cases/a.toml");
  EXPECT_EQ(h.scenario_sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(h.display, units::DisplaySystem::SI);
  EXPECT_EQ(h.seed, 20180521u);
  s.text = "abd";
  EXPECT_NE(study_header(s).scenario_sha256, h.scenario_sha256);
}

}  // namespace uncertainty_study_test
}  // namespace crashfit::uncertainty

#pragma once
// Test support: the bundled IPTM 2018 test 3 scenario and variants of it, run through the physical
// checks of vehicle/validation.h (validate_scenario), for the tests of vehicle/src/validation.cpp and
// vehicle/src/validation_impact.cpp. Needs CRASHFIT_SOURCE_DIR (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "vehicle/validation.h"

namespace crashfit::test {

inline std::string iptm_text() {
  std::ifstream f(std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline scenario::Scenario iptm() { return scenario::parse_scenario(iptm_text(), "iptm.toml"); }

// The bundled scenario with one text replaced, parsed.
inline scenario::Scenario variant(const std::string& from, const std::string& to) {
  std::string text = iptm_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return scenario::parse_scenario(text, "iptm.toml");
}

// The InputError of validate_scenario, or "" when it passes.
inline std::string refusal(scenario::Scenario s) {
  try {
    vehicle::validate_scenario(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The warnings of validate_scenario, each with its location.
inline std::vector<std::string> warnings(scenario::Scenario s) {
  vehicle::validate_scenario(s);
  std::vector<std::string> out;
  for (const auto& w : s.warnings) out.push_back(format_location(w.where) + w.message);
  return out;
}

inline bool any_contains(const std::vector<std::string>& v, const std::string& part) {
  for (const auto& x : v) {
    if (x.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace crashfit::test

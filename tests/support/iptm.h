#pragma once
// Test support: the bundled IPTM 2018 test 3 scenario (scenarios/iptm-2018-test3.toml), read and
// with its impulse centroids resolved, as every stage runs on it. Needs CRASHFIT_SOURCE_DIR
// (tests/CMakeLists.txt) and links crashfit_vehicle.
#include <string>

#include "scenario/scenario.h"
#include "tests/support/bundled.h"
#include "vehicle/crush_profile.h"

namespace crashfit::test {

inline scenario::Scenario iptm_scenario() {
  scenario::Scenario s = scenario::load_scenario_file(kIptm);
  vehicle::resolve_impulse_centroids(s);
  return s;
}

}  // namespace crashfit::test

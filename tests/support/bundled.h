#pragma once
// Test support: the path of the bundled IPTM 2018 Crash Test 3 scenario (scenarios/), which the
// tests of every module read. Needs CRASHFIT_SOURCE_DIR (tests/CMakeLists.txt).
#include <string>

namespace crashfit::test {

inline const std::string kIptm = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml";

}  // namespace crashfit::test

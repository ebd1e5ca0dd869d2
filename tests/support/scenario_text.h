#pragma once
// Fixtures of the scenario loader's tests (tests/scenario_*_test.cpp): exact unit factors, the
// bundled file, a minimal valid scenario that each error test changes in one place, and the check
// that a text fails with an InputError at a given line and key whose message holds given words.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/conversions.h"

namespace crashfit::scenario::fixture {

// Exact definitions (NIST SP 811), written out here so that the test does not trust the units
// module it is checking the loader against.
inline constexpr double kLbf_N = 4.4482216152605;
using crashfit::test::kG;
inline constexpr double kIn_m = 0.0254;
inline constexpr double kFt_m = 0.3048;
inline constexpr double kMph_mps = 0.44704;
inline constexpr double kDeg_rad = std::numbers::pi / 180.0;
inline constexpr double kSlugFt2_kgm2 = kLbf_N / kFt_m * kFt_m * kFt_m;

inline constexpr double kTol = 1e-12;  // relative; the conversions are a product or two of exact factors

inline void expect_rel(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, kTol * std::max(1.0, std::abs(expected))) << what;
}

inline std::string bundled_path() { return std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml"; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The [scenario] table and the first vehicle's id and name, which every inline scenario starts with.
inline const std::string kHeaderAndCarA = R"([scenario]
name = "t"
units = "si"
seed = 1

[[vehicles]]
id = "a"
name = "Car A"
)";

// A minimal valid scenario; error tests change one thing in it.
inline const std::string kBase = kHeaderAndCarA + R"(weight = "2832 lbf"
front_axle_weight = "1806 lbf"
rear_axle_weight = "1026 lbf"
length = "190 in"
wheelbase = "107 in"
yaw_inertia = "estimate"

[[vehicles.edrs]]
id = "A"
position = ["-7.8 ft", "-1.5 ft"]
axes = "vehicle"
dv = ["5.09 mph", "-24.19 mph"]

[[vehicles]]
id = "b"
name = "Car B"
mass = "1700 kg"
cg_to_front_axle = "1.2 m"
length = "5 m"
width = "1.8 m"
wheelbase = "2.8 m"
yaw_inertia = "2500 kg*m^2"

[impact]
vehicle_1 = "a"
vehicle_2 = "b"
centroid_1 = ["-8.2 ft", "1.46 ft"]
centroid_2 = ["2 m", "0.3 m"]
heading_2_in_1 = "-90 deg"
restitution = 0.15

[[evidence.crush]]
vehicle = "a"
label = "contact"
side = "right"
length = "23 in"
offset = "-91.5 in"
depths = ["13 in", "16.5 in", "8 in"]
source = "hand"
)";

// `text` with the first occurrence of `from` replaced; the test fails if it is not there.
inline std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first line of `text` that starts with `start`.
inline int line_starting(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind(start, 0) == 0) return n;
  }
  ADD_FAILURE() << "test setup: no line starts with " << start;
  return -1;
}

// Loads `text` and checks it fails with an InputError at `line` and `key` whose message holds
// every one of `parts`; what() must carry the file name, line and key too.
inline void expect_error(const std::string& text, int line, const std::string& key,
                  std::initializer_list<std::string> parts) {
  try {
    (void)parse_scenario(text, "test.toml");
    ADD_FAILURE() << "no error; expected one at " << key;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().file, "test.toml") << what;
    EXPECT_EQ(e.where().line, line) << what;
    EXPECT_EQ(e.where().key, key) << what;
    EXPECT_NE(what.find("test.toml:" + std::to_string(line) + ":"), std::string::npos) << what;
    if (!key.empty()) {
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
    for (const std::string& p : parts)
      EXPECT_NE(e.message().find(p), std::string::npos) << "want: " << p << "\n got: " << what;
  }
}

// 1-based line of the first occurrence of `needle` in `text`; -1 if it is not there.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  if (pos == std::string::npos) return -1;
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

// expect_error at the line where `at` first occurs.
inline void expect_error_at(const std::string& text, const std::string& at, const std::string& key,
                            std::initializer_list<std::string> parts) {
  expect_error(text, line_of(text, at), key, parts);
}

// [vehicles.wheels], [road] and [trajectory]: what the trajectory to rest reads.
inline const std::string kWheels = R"(
[vehicles.wheels]
front_left = "free"
front_right = { mode = "braked", brake = 0.3, steer = "5 deg" }
rear_left = "locked"
rear_right = { mode = "free", drag = 0.2 }
)";
inline const std::string kRoad = R"(
[road]
friction = 0.75

[[road.zones]]
name = "grass"
friction = 0.4
polygon = [["0 m", "5 m"], ["50 m", "5 m"], ["50 m", "20 m"], ["0 m", "20 m"]]

[[road.obstacles]]
name = "pole"
polygon = [["30 m", "-3 m"], ["30.3 m", "-3 m"], ["30.3 m", "-2.7 m"]]

[trajectory]
tire_model = "brush"
load_transfer = true
rtol = 1e-7
max_time = "20 s"
)";

inline std::string with_trajectory(const std::string& base) {
  return with(base, "\n[[vehicles]]\nid = \"b\"", kWheels + "\n[[vehicles]]\nid = \"b\"") + kRoad;
}

inline const std::string kLengthUnits = "m, cm, mm, km, in, ft";

}  // namespace crashfit::scenario::fixture

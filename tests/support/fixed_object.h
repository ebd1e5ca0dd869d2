#pragma once
// Test support: a one-vehicle scenario whose [impact] is with a fixed object ([impact.object]),
// as TOML text with the object's table and the impact's keys passed in, so each test states the
// geometry it checks. The car is a made-up mid-size sedan (test data, not a cited vehicle; its
// table is tests/support/fixed_object_car.toml): its rectangle runs from x = +2.0 m (front bumper)
// to −2.8 m, y = ±0.9 m, the CG at the origin of B. Needs CRASHFIT_SOURCE_DIR (tests/CMakeLists.txt).
#include <fstream>
#include <iterator>
#include <string>

#include "scenario/scenario.h"
#include "vehicle/crush_profile.h"

namespace crashfit::test {

inline constexpr double kCarMass_kg = 1500.0, kCarYawInertia_kgm2 = 2500.0;
inline constexpr double kCarFront_m = 2.0, kCarRear_m = -2.8, kCarHalfWidth_m = 0.9;

// [scenario] and the car's [[vehicles]] table (tests/support/fixed_object_car.toml) as text, from
// the first table on: the file's leading comment is left out, so that the scenario's line numbers
// count from its [scenario] line.
inline std::string car_text() {
  std::ifstream f(std::string(CRASHFIT_SOURCE_DIR) + "/tests/support/fixed_object_car.toml");
  const std::string text{std::istreambuf_iterator<char>(f), {}};
  return text.substr(text.find("\n[scenario]\n") + 1);
}

// `impact_keys` go into [impact] (model, friction, centroid_1, normal ...), `motion` is the body of
// [impact.motion_1], `object` the body of [impact.object]; `extra` is appended (evidence, fit).
inline std::string object_scenario_text(const std::string& impact_keys, const std::string& motion,
                                        const std::string& object, const std::string& extra = "") {
  return car_text() + R"([impact]
vehicle_1 = "car"
restitution = 0.1
)" + impact_keys + "\n[impact.motion_1]\n" + motion + "\n[impact.object]\n" + object +
         "\n[road]\nfriction = 0.75\n" + extra;
}

// The scenario of that text, its centroids resolved.
inline scenario::Scenario object_scenario(const std::string& impact_keys, const std::string& motion,
                                          const std::string& object, const std::string& extra = "") {
  scenario::Scenario s = scenario::parse_scenario(object_scenario_text(impact_keys, motion, object, extra), "object.toml");
  vehicle::resolve_impulse_centroids(s);
  return s;
}

// A wall across the car's path: the face line X = x_m; the car at the origin heading along +X.
inline std::string wall_at(double x_m) {
  const std::string x = std::to_string(x_m) + " m";
  return "name = \"rigid wall\"\nkind = \"wall\"\nline = [[\"" + x + "\", \"-10 m\"], [\"" + x + "\", \"10 m\"]]\n";
}

}  // namespace crashfit::test

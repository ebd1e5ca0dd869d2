// libFuzzer target: the scenario loader (scenario::parse_scenario) on arbitrary bytes, and the
// stages that read what it accepts (the physical checks with the impulse centroids from crush
// profiles, vehicle/validation.h; the paper's EDR correction), so that they see fuzzed data too. The contract under test (scenario.h, DEVELOPERS.md):
// bad input is an InputError and nothing else; what loads is finite; a correction the solver calls
// Ok or NearSingular is finite. Anything else (a crash, a sanitizer report, another exception, a
// broken contract) is a finding; tests/scenario_fuzz_regression_test.cpp replays the ones found.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "edr/scenario_correction.h"
#include "scenario/scenario.h"
#include "units/input_error.h"
#include "vehicle/validation.h"

namespace {

using crashfit::scenario::Vec2;

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "contract broken: %s\n", what);
  std::abort();
}
using crashfit::geom::finite;

// What the correction stage reads from a loaded scenario must be finite and physical.
void check_loaded(const crashfit::scenario::Scenario& s) {
  for (const auto& v : s.vehicles) {
    require(std::isfinite(v.mass_kg) && v.mass_kg > 0.0, "vehicle mass finite and > 0");
    require(std::isfinite(v.wheelbase_m) && v.wheelbase_m > 0.0, "wheelbase finite and > 0");
    require(std::isfinite(v.length_m) && v.length_m > 0.0, "length finite and > 0");
    require(!v.yaw_inertia_kgm2 || (std::isfinite(*v.yaw_inertia_kgm2) && *v.yaw_inertia_kgm2 > 0.0),
            "yaw inertia finite and > 0");
    for (const auto& e : v.edrs) {
      require(finite(e.r_BA_m) && finite(e.dv_A_B_mps) && finite(e.dv_reading_mps), "EDR position and reading finite");
    }
  }
  if (s.impact) {
    require(std::isfinite(s.impact->heading_2_in_1_rad), "relative heading finite");
    require(s.impact->restitution >= 0.0 && s.impact->restitution <= 1.0, "restitution in [0, 1]");
  }
}

void check_correction(const crashfit::edr::ScenarioCorrection& c) {
  using crashfit::edr::CorrectionStatus;
  for (const auto& e : c.edrs) {
    const auto st = e.result.status;
    if (st != CorrectionStatus::Ok && st != CorrectionStatus::NearSingular) continue;
    require(e.result.corrected.has_value(), "an Ok correction has its values");
    const auto& k = *e.result.corrected;
    require(finite(k.dv_1_mps) && std::isfinite(k.domega_1_radps) && std::isfinite(k.pdof_1_rad) &&
                finite(k.dv_2_mps) && std::isfinite(k.domega_2_radps) && std::isfinite(k.closing_speed_pdof_mps) &&
                finite(k.sensitivity),
            "an Ok correction is finite");
    require(!e.closing_speed_mps || std::isfinite(*e.closing_speed_mps), "closing speed finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    crashfit::scenario::Scenario s = crashfit::scenario::parse_scenario(text, "fuzz.toml");
    crashfit::vehicle::validate_scenario(s);
    check_loaded(s);
    if (s.impact && s.impact->centroids_resolved) {
      require(finite(s.impact->r_1P_m) && finite(s.impact->r_2P_m), "impulse centroids finite");
      check_correction(crashfit::edr::correct_scenario(s, std::nullopt, crashfit::edr::correction_defaults()));
    }
  } catch (const crashfit::InputError& e) {
    require(e.what()[0] != '\0', "an InputError says what is wrong");
  }
  return 0;
}

#pragma once
// [uncertainty.cuts]: the post-impact sampling behind the selection cuts of `crashfit cuts` and
// `crashfit mc --cuts` (the paper's "Focus on Post-Impact Motion", Figures 24-25;
// uncertainty/cuts.h runs it). Plain data in SI (m/s, rad, rad/s, m); the format is in
// docs/scenario-format.md. The sampling ranges are physical data and never default; the
// tolerances are read only for the parts of the rest evidence they apply to, and the cuts module
// refuses a documented rest component without its tolerance.
//
// (This header includes no other scenario header: scenario.h includes it.)
#include <array>
#include <cstdint>
#include <optional>

#include "units/input_error.h"

namespace crashfit::scenario {

// The most samples one cuts study may ask for (each is a trajectory to rest, about a millisecond).
inline constexpr std::uint64_t kMaxCutSamples = 10'000'000;

struct CutsSpec {
  std::optional<std::uint64_t> samples;  // 1..kMaxCutSamples; nullopt: cuts_defaults().samples
  // |Δv1| of impact.vehicle_1 at its CG, uniform in [lo, hi], m/s (0 <= lo < hi).
  std::array<double, 2> dv1_mps{0.0, 0.0};
  // The direction of Δv1 in vehicle_1's frame, from +x towards +y, uniform in [lo, hi], rad
  // (lo < hi, hi − lo <= 2π).
  std::array<double, 2> dv1_direction_rad{0.0, 0.0};
  // Δω2 of impact.vehicle_2, uniform in [lo, hi], rad/s: read when vehicle_2 has a documented rest
  // (its post-impact heading is then simulated too).
  std::optional<std::array<double, 2>> domega2_radps;
  // The rest tolerances (> 0): CG displacement and total rotation for a partial rest, position and
  // heading for a full pose.
  std::optional<double> tolerance_displacement_m;
  std::optional<double> tolerance_rotation_rad;
  std::optional<double> tolerance_position_m;
  std::optional<double> tolerance_heading_rad;
  InputLocation where;  // the [uncertainty.cuts] table
};

}  // namespace crashfit::scenario

#pragma once
// [uncertainty] of a scenario file: the Monte Carlo inputs (the paper's Table 3) and the EDR error
// model (the paper's "Δv corridor"). docs/scenario-format.md has the format; uncertainty/monte_carlo.h
// runs it.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario/choices.h"
#include "scenario/cuts.h"
#include "units/input_error.h"

namespace crashfit::scenario {

// What one uncertain input perturbs. Offsets are added to the best (scenario) value.
enum class UncertainTarget {
  Heading2In1,  // impact.heading_2_in_1 (angle)
  Restitution,  // impact.restitution (bare number)
  Centroid1,    // impact.centroid_1 (2-vector, vehicle_1's frame)
  Centroid2,    // impact.centroid_2 (2-vector, vehicle_2's frame)
  YawInertia,   // vehicles.<id>.yaw_inertia
  Mass,         // vehicles.<id>.mass
  EdrPosition,  // vehicles.<id>.edrs.<edr id>.position (2-vector)
};

// A normal distribution is truncated at ±4σ unless `truncate` says otherwise (docs/scenario-format.md).
inline constexpr double kDefaultTruncateSigma = 4.0;

// One uncertain input, in SI, as offsets from the best value. Per component c (one for a scalar
// target, two for a 2-vector):
//   Uniform:    an offset uniform in [lo[c], hi[c]];
//   Triangular: an offset triangular on [lo[c], hi[c]] with its mode at 0 (the best value);
//   Normal:     an offset normal with standard deviation sigma[c], truncated to ±truncate_sigma·σ.
// With `relative` the offsets (lo, hi, sigma) are fractions of the best value (plus_minus_percent,
// sigma_percent), which the Monte Carlo turns into absolute offsets once the best value is known.
// Always lo <= 0 <= hi and sigma >= 0.
struct UncertainInput {
  std::string target;  // as written, e.g. "vehicles.chevy.edrs.A.position"
  UncertainTarget kind = UncertainTarget::Heading2In1;
  std::string vehicle;  // YawInertia, Mass, EdrPosition: the vehicle's id
  std::string edr;      // EdrPosition: the EDR's id
  int components = 1;   // 1 for a scalar target, 2 for a 2-vector
  DistributionKind distribution = DistributionKind::Uniform;
  std::array<double, 2> lo{0.0, 0.0};
  std::array<double, 2> hi{0.0, 0.0};
  std::array<double, 2> sigma{0.0, 0.0};
  double truncate_sigma = 0.0;  // Normal only: the truncation in standard deviations
  bool relative = false;
  EdrAxes axes = EdrAxes::Vehicle;  // EdrPosition only: the axes of the offsets
  std::string basis;  // the "uncertainty basis" of Table 3, free text, may be empty
  InputLocation where;
};

// The EDR error model of the paper ("Uncertainty Due to EDR Inaccuracy and the Δv Corridor").
enum class CorridorModel { None, Paper, Custom };
enum class CorridorComponents {
  Both,          // every component of the reading
  Longitudinal,  // only the module's own x component (the paper's Figure 31 variant)
};
struct CorridorSpec {
  CorridorModel model = CorridorModel::None;
  // Upper bound max(threshold, |Δv| + offset, (1 + upper)·|Δv|), lower bound (1 − lower)·|Δv|,
  // both with the reading's sign (uncertainty/corridor.h). Filled for Paper and Custom.
  double threshold_mps = 0.0;
  double offset_mps = 0.0;
  double lower_fraction = 0.0;
  double upper_fraction = 0.0;
  CorridorComponents components = CorridorComponents::Both;
  InputLocation where;
};

// The paper's corridor: threshold 4.4 kph, offset 2.9 kph, lower bound −10 %, upper bound +17 %.
CorridorSpec paper_corridor();

// The largest number of trials a scenario (or the command line) may ask for, sharded or not:
// about 6 minutes of one core per EDR and corridor at 3e6 trials/s, and small enough that the
// shard arithmetic K·T/N (K <= N <= T) is exact in 64 bits.
inline constexpr std::uint64_t kMaxTrials = 1'000'000'000;

struct UncertaintySpec {
  std::optional<std::uint64_t> trials;   // 1..kMaxTrials; nullopt: the Monte Carlo's default
  std::vector<UncertainInput> inputs;    // [[uncertainty.inputs]], distinct targets
  std::optional<CorridorSpec> corridor;   // [uncertainty.corridor]
  std::optional<CutsSpec> cuts;   // [uncertainty.cuts] (scenario/cuts.h)
  InputLocation where;
};

// A corridor file for `crashfit mc --corridor FILE`: the keys of [uncertainty.corridor] at the top
// level of a TOML file. Throws InputError.
CorridorSpec load_corridor_file(const std::filesystem::path& path);

}  // namespace crashfit::scenario

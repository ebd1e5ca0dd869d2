#pragma once
// One trial of the Monte Carlo (monte_carlo.h): the quantities it records, how it ends, the
// selection cut it applies, and the plan it runs on (the inputs resolved to absolute offsets, each
// EDR under each corridor). run_trial is pure and allocation-free, so trials run in any order on
// any thread; the cuts (cuts.h) and the benches drive it directly.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "edr/correction.h"
#include "edr/scenario_correction.h"
#include "scenario/scenario.h"
#include "uncertainty/corridor.h"
#include "uncertainty/rng.h"

namespace crashfit::uncertainty {

// The recorded quantities, in this order. SI: m/s, rad/s, rad.
enum Quantity : int {
  kDvX = 0,           // Δv at the EDR vehicle's CG, x (eqs. 81-82)
  kDvY = 1,           // y
  kDvMag = 2,         // |Δv|
  kDomega = 3,        // Δω of the EDR's vehicle (eq. 67)
  kPdof = 4,          // PDOF (eq. 84), unwrapped about the best estimate (see monte_carlo.cpp)
  kClosingSpeed = 5,  // closing speed along the known closing direction (Appendix 2)
};
inline constexpr int kQuantities = 6;

// How a trial ended. The four failures are counted per reason, never fatal.
enum class TrialStatus {
  Ok,
  Singular,        // |R| <= CorrectionDef::singular_det_R (an EDR position on the R0 line)
  NoImpulse,       // the corrected Δv is zero
  InvalidInput,    // a sampled input outside the correction's domain (edr::CorrectionStatus)
  NoClosingSpeed,  // at_rest or a departure is given, but the geometry gives no closing speed (cos φ = 0;
                   // a degenerate Appendix 1 triangle, or a negative speed)
  Cut,             // rejected by the selection cut (not a failure)
};
inline constexpr int kFailureReasons = 4;  // Singular .. NoClosingSpeed, in that order
// "singular", "no_impulse", "invalid_input", "no_closing_speed" for reasons 0..3.
const char* failure_name(int reason);

// Selection cuts (issue 6, section 4), the extension point for bounds derived from post-impact
// simulation: a trial passes when |Δv1| of impact.vehicle_1 at its CG, |Δω1| and |Δω2| (of
// impact.vehicle_1 and impact.vehicle_2) all lie in their closed intervals. Applied per trial,
// after the correction; a rejected trial is counted as cut, not as failed.
struct Bounds {
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  bool contains(double x) const { return x >= lo && x <= hi; }
  bool operator==(const Bounds&) const = default;
};
struct SelectionCut {
  bool enabled = false;
  Bounds dv1_mag_mps;
  Bounds domega1_abs_radps;
  Bounds domega2_abs_radps;
  bool operator==(const SelectionCut&) const = default;
};
bool passes(const SelectionCut& cut, double dv1_mag_mps, double domega1_abs_radps, double domega2_abs_radps);

// One uncertain input as the trial loop applies it: absolute offsets (percentages resolved
// against the best value), and for an EDR position in module axes the rotation into vehicle axes.
enum class Slot { Heading, Restitution, Centroid1, Centroid2, Inertia1, Inertia2, Mass1, Mass2, EdrPosition };
struct Perturbation {
  Slot slot = Slot::Heading;
  scenario::DistributionKind distribution = scenario::DistributionKind::Uniform;
  int components = 1;
  std::array<double, 2> lo{0.0, 0.0};
  std::array<double, 2> hi{0.0, 0.0};
  std::array<double, 2> sigma{0.0, 0.0};
  double truncate_sigma = 0.0;
  bool rotate = false;  // module-axes EDR offset: d_B = [[c, −s], [s, c]]·d_module
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
  std::uint64_t stream = 0;  // a hash of the target: adding an input leaves the others' draws alone
};
// The offsets of one trial (component 1 is 0 for a scalar).
std::array<double, 2> sample_offsets(const Perturbation& p, Stream& g);

// The EDR reading's corridor in the axes it applies in (the module's when its mounting yaw is
// known, else the vehicle's).
struct CorridorPlan {
  bool active = false;
  std::array<Interval, 2> interval;  // per component, in the corridor axes
  bool rotate = false;               // corridor axes = module axes
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
};

struct EdrPlan {
  std::size_t index = 0;  // position among the scenario's EDRs (file order): part of the RNG key
  std::uint64_t key = 0;  // edr_key(Plan::seed, index) (rng.h), the part of its trials' keys they share
  std::string id;
  std::string vehicle;
  bool on_vehicle_1 = true;                // the EDR is on impact.vehicle_1
  edr::Vec2 r_A_m = edr::Vec2::Zero();     // best position, vehicle frame
  edr::Vec2 dv_A_mps = edr::Vec2::Zero();  // the reading, vehicle axes
  bool mounting_known = false;
  double mounting_yaw_rad = 0.0;
  std::vector<Perturbation> perturbations;  // the inputs that act on this EDR
};

// What one trial gives. values[kClosingSpeed] is NaN when the scenario has no closing direction.
struct TrialResult {
  TrialStatus status = TrialStatus::Ok;
  bool near_singular = false;  // |R| below CorrectionDef::warn_det_R
  std::array<double, kQuantities> values{};
  bool operator==(const TrialResult&) const = default;
};

// One EDR under one corridor.
struct RunPlan {
  std::size_t edr = 0;       // into Plan::edrs
  std::size_t corridor = 0;  // into Plan::corridors
  CorridorPlan corridor_plan;
  TrialResult best;  // from the best inputs and the reading as recorded
};

struct Plan {
  std::uint64_t seed = 0;
  edr::ImpactInputs best;  // the impact's best inputs (impact roles)
  edr::ClosingKnowledge closing;  // impact.at_rest or a departure direction (Appendix 1)
  std::vector<EdrPlan> edrs;
  std::vector<scenario::CorridorSpec> corridors;
  std::vector<RunPlan> runs;  // edr-major: runs[e·corridors + c]
  SelectionCut cut;
  edr::CorrectionDef correction;
};

// Builds the plan: every EDR of the impact's vehicles, under each corridor. Throws InputError when
// the scenario has no [impact] or no EDRs, an EDR is on a vehicle outside the impact, an input's
// distribution leaves the physical range (restitution outside [0, 1], a mass or inertia <= 0), or
// a corridor along the module's x axis meets an EDR without a mounting yaw. Precondition: the
// impulse centroids are resolved (vehicle::resolve_impulse_centroids).
Plan make_plan(const scenario::Scenario& s, const std::vector<scenario::CorridorSpec>& corridors,
               const SelectionCut& cut, const edr::CorrectionDef& correction);

// Trial `trial` of one run: samples the inputs and the reading, corrects, measures. Pure and
// allocation-free. With `sample` false it is the best estimate (no sampling, no corridor, no cut).
// The cosine and sine of the sampled heading are computed once, for the correction and the closing
// direction alike, and the PDOF angle of a sampled trial is taken relative to the best estimate's
// direction (one atan2, see monte_carlo.cpp).
TrialResult run_trial(const Plan& plan, const RunPlan& run, std::uint64_t trial, bool sample = true);

}  // namespace crashfit::uncertainty

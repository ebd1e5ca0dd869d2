#pragma once
// The Monte Carlo of the paper's "Δv_x and Δv_y Estimates" and "Closing-speed Estimates" sections
// (Tables 3, 5 and 7): every uncertain input of [uncertainty] (scenario.h) is sampled per trial,
// optionally the EDR reading within the Δv corridor (corridor.h), and the closed-form correction
// (edr/correction.h, eqs. 61-105) gives each trial's Δv at the CG, |Δv|, Δω, PDOF and the closing
// speed along the known closing direction (Appendix 2). The best estimate comes from the best
// inputs; the minimum and maximum are the extremes of the trials' distribution (the paper's
// definition) and the percentiles come from mergeable histograms (histogram.h).
//
// Reproducibility (CONVENTIONS.md): trial i of EDR e draws from streams keyed by (scenario seed,
// e, i, input) (rng.h), so a trial's result does not depend on threads, scheduling or shards, and
// every statistic is merged exactly: the result is bit-identical for any number of threads, and
// shards merged with merge_shards() give exactly the single run.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "edr/correction.h"
#include "edr/scenario_correction.h"
#include "scenario/scenario.h"
#include "uncertainty/corridor.h"
#include "uncertainty/histogram.h"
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

struct McDef {
  std::uint64_t trials = 100000;       // when neither the scenario nor the caller gives a number
  std::uint64_t chunk_trials = 8192;   // trials per task: the granularity of threads and budget
  int chunks_per_thread_per_wave = 4;  // a wave is this many chunks per thread; the time budget
                                       // and the progress report are checked between waves
  edr::CorrectionDef correction;
};
// trials = 100000 (the paper's Table 5 extents are compared at 1e5, docs/validation.md);
// chunk_trials = 8192; chunks_per_thread_per_wave = 4; correction = edr::correction_defaults()
// (CorrectionDef{}). The in-class values are these defaults, and mc_defaults() returns McDef{}.
McDef mc_defaults();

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
  std::vector<scenario::CorridorDef> corridors;
  std::vector<RunPlan> runs;  // edr-major: runs[e·corridors + c]
  SelectionCut cut;
  edr::CorrectionDef correction;
};

// The inputs a Monte Carlo samples: the scenario's [[uncertainty.inputs]] as given and, for each
// vehicle of the impact whose yaw inertia is estimated (yaw_inertia = "estimate") and that no input
// targets, the estimate's measured spread: a normal offset with σ = vehicle::kMacInnisRelativeSd
// (7.86 %) of the estimate, truncated at ±scenario::kDefaultTruncateSigma σ (docs/validation.md,
// "How good is 'estimate'?"; docs/scenario-format.md, [uncertainty]).
std::vector<scenario::UncertainInput> monte_carlo_inputs(const scenario::Scenario& s);

// Builds the plan: every EDR of the impact's vehicles, under each corridor. Throws InputError when
// the scenario has no [impact] or no EDRs, an EDR is on a vehicle outside the impact, an input's
// distribution leaves the physical range (restitution outside [0, 1], a mass or inertia <= 0), or
// a corridor along the module's x axis meets an EDR without a mounting yaw. Precondition: the
// impulse centroids are resolved (vehicle::resolve_impulse_centroids).
Plan make_plan(const scenario::Scenario& s, const std::vector<scenario::CorridorDef>& corridors,
               const SelectionCut& cut, const edr::CorrectionDef& correction);

// Trial `trial` of one run: samples the inputs and the reading, corrects, measures. Pure and
// allocation-free. With `sample` false it is the best estimate (no sampling, no corridor, no cut).
TrialResult run_trial(const Plan& plan, const RunPlan& run, std::uint64_t trial, bool sample = true);

// The statistics of one EDR under one corridor.
struct RunResult {
  std::string edr_id;
  std::string vehicle_id;
  std::size_t corridor = 0;  // into McResult::corridors
  std::uint64_t trials = 0;  // trials run: ok + failed + cut
  std::array<std::uint64_t, kFailureReasons> failed{};
  std::uint64_t near_singular = 0;  // among the ok trials
  std::uint64_t cut = 0;
  bool closing_speed_known = false;  // the scenario resolves it: impact.at_rest or impact.departure_k
  TrialResult best;
  std::array<QuantityStats, kQuantities> stats;
  std::uint64_t failed_total() const;
  bool operator==(const RunResult&) const = default;
};

// Which part of the trials a run covers: shard K of N (K from 0) runs [K·T/N, (K+1)·T/N).
struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  bool operator==(const Shard&) const = default;
};
std::uint64_t shard_begin(std::uint64_t total_trials, const Shard& shard);

struct McConfig {
  std::uint64_t trials = 0;                      // T, the whole study (1..kMaxTrials)
  Shard shard;                                   // {0, 1}: all of them
  unsigned threads = 0;                          // 0: all of oneTBB's default concurrency
  std::optional<double> time_budget_s;           // stop after the wave in which it ran out
  std::vector<scenario::CorridorDef> corridors;  // at least one; e.g. none and the paper's
  SelectionCut cut;
  McDef def = mc_defaults();
  // Called on the calling thread between waves with (trials done, trials of this run).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

struct McResult {
  // What was run on what.
  std::string scenario_name;
  std::string scenario_file;
  std::string scenario_sha256;
  units::DisplaySystem display = units::DisplaySystem::US;
  std::uint64_t seed = 0;
  std::uint64_t total_trials = 0;  // T asked for
  std::uint64_t begin = 0;         // trials [begin, end) ran
  std::uint64_t end = 0;
  Shard shard;
  bool stopped_by_time_budget = false;
  std::vector<scenario::UncertainInput> inputs;  // as read (locations are not kept by merges)
  std::vector<scenario::CorridorDef> corridors;
  SelectionCut cut;
  edr::CorrectionDef correction;
  std::vector<RunResult> runs;  // edr-major, corridor-minor
  // How it was run; not part of the result's identity (threads, wall time, merged shards).
  unsigned threads = 0;
  double wall_time_s = 0.0;
  std::uint64_t merged_shards = 0;  // 0 for a direct run
};

// The corridor a study applies when none is asked for: [uncertainty.corridor] when it names one,
// else the paper's (Figures 21 and 22): the EDRs' accuracy is part of the uncertainty.
scenario::CorridorDef default_corridor(const scenario::Scenario& s);

// Runs the Monte Carlo. Throws InputError (make_plan; trials outside 1..kMaxTrials; a shard K/N
// with K >= N). Never throws for a failed trial.
McResult run_monte_carlo(const scenario::Scenario& s, const McConfig& cfg);

// Combines shards of one study into the result of the single run: counts added, min/max and
// histograms merged exactly. Throws InputError, naming the part (its `scenario_file` or index),
// when the parts are of different scenarios (hash), seeds, trial counts, corridors, cuts or EDRs,
// or do not cover [0, T) exactly once (a missing shard, an overlap, or a shard stopped by its time
// budget).
McResult merge_shards(const std::vector<McResult>& parts, const std::vector<std::string>& part_names);

// The result's identity: everything but threads, wall time and merged_shards.
bool same_result(const McResult& a, const McResult& b);

// "dv_cg_x_mps", "dv_cg_y_mps", "dv_cg_magnitude_mps", "domega_radps", "pdof_rad", "closing_speed_mps".
const char* quantity_key(int q);

}  // namespace crashfit::uncertainty

#pragma once
// Selection cuts from post-impact simulation (issue 6, section 4; the paper's "Focus on
// Post-Impact Motion", Figures 24-25), which the paper did by hand in Virtual CRASH and crashfit
// does by sampling:
//   1. sample post-impact states consistent with eq. (67): |Δv1| and its direction in vehicle 1's
//      frame ([uncertainty.cuts] dv1, dv1_direction), and Δω1 = (r_1P × Δv1)/k1² from them, with
//      the best impulse centroid r_1P and radius of gyration k1² = I1/m1; when vehicle 2 has a
//      documented rest, Δω2 uniform in [uncertainty.cuts] domega2 and Δv2 from conservation of
//      momentum, m2·Δv2 = −m1·Δv1 (eq. 102);
//   2. simulate each vehicle with a documented rest from its pre-impact motion ([impact.motion_k])
//      plus that change to rest with the trajectory module (sim/trajectory.h);
//   3. keep the samples whose every documented rest component lies within its tolerance;
//   4. the bounds on |Δv1|, |Δω1| and |Δω2| are the extremes of the kept samples (|Δω2| is
//      unbounded when vehicle 2's rest is not documented: nothing constrains it).
// The bounds become a SelectionCut of the closed-form Monte Carlo (monte_carlo.h).
//
// The likelihood weighting goes beyond the paper: instead of a hard cut, each trial of the
// closed-form Monte Carlo is simulated to rest from its own corrected Δv and Δω, and weighted by
// the Gaussian likelihood of its rest residual, w = exp(−½·Σ_j (r_j/τ_j)²), r_j the residual of
// rest component j and τ_j its tolerance (read as one standard deviation); the weighted
// percentiles of the closing speed are its posterior under the Monte Carlo's prior.
//
// A sample is not allocation-free: CVODE creates its context, vectors and solver for each run
// (sim/src/trajectory.cpp), and the run's path holds two samples (the plan sets the output interval to
// the time limit). About 0.4 ms of CPU per trajectory on the IPTM Chevy (docs/validation.md).
//
// Reproducibility (CONVENTIONS.md): sample i draws from counter-based streams keyed by (scenario
// seed, a cuts domain tag, i, stream) (rng.h), and each sample's result is stored at its index,
// so the bounds and every statistic are bit-identical for any number of threads. A sample whose
// simulation does not reach rest (time limit, solver failure) is counted as failed, never fatal.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/trajectory.h"
#include "uncertainty/monte_carlo.h"

namespace crashfit::uncertainty {

struct CutsDef {
  std::uint64_t samples = 10000;         // when neither the scenario nor the caller gives a number
  std::uint64_t chunk_samples = 16;      // samples per task: the granularity of the threads
  std::uint64_t weighted_trials = 2000;  // trials per EDR and corridor of the likelihood weighting
};
// samples = 10000 (the 10^4 trajectory simulations: about 200 accepted with the IPTM
// file's ranges, enough to place the extremes, docs/validation.md); chunk_samples = 16 (a sample is
// about a millisecond, so a task of 16 is long against the scheduling cost and short against the
// run); weighted_trials = 2000 (each trial is a trajectory: 8 EDR-corridor runs of the IPTM file
// are 16000 simulations, about 10 s on two cores). The in-class values are these defaults, and
// cuts_defaults() returns CutsDef{}.
CutsDef cuts_defaults();

// Why a sample has no verdict.
enum class CutSampleStatus {
  Ok,
  NotAtRest,   // a simulated vehicle reached the trajectory's time limit still moving
  SimFailure,  // CVODE failed (or the model refused the state)
};

// One documented rest and its tolerances, with the residual of a simulated rest.
struct RestTarget {
  int role = 0;  // 0: impact.vehicle_1, 1: impact.vehicle_2
  const scenario::RestEvidence* evidence = nullptr;
  std::optional<double> tolerance_displacement_m;
  std::optional<double> tolerance_rotation_rad;
  std::optional<double> tolerance_position_m;
  std::optional<double> tolerance_heading_rad;
};

// The normalised residuals of a rest (r_j/τ_j for each documented component, in the order
// displacement, rotation, position, heading; absent components are 0) and their count.
struct RestResidual {
  std::array<double, 4> normalised{};
  int components = 0;
  double max_abs() const;
  double chi2() const;  // Σ (r_j/τ_j)²
};
RestResidual rest_residual(const RestTarget& t, const sim::TrajectoryResult& r);

struct CutsPlan {
  std::uint64_t seed = 0;
  std::string vehicle_1;
  std::string vehicle_2;
  double m1_kg = 0.0, m2_kg = 0.0;
  double k1_sq_m2 = 0.0;               // I1/m1, eq. (61)
  edr::Vec2 r_1P_m = edr::Vec2::Zero();  // best impulse centroid of vehicle 1 (eq. 67)
  std::array<sim::TrajectoryModel, 2> model;
  std::array<sim::TrajectoryState, 2> pre;  // pre-impact state of each vehicle (earth frame)
  scenario::CutsSpec ranges;
  std::vector<RestTarget> targets;  // vehicle 1's rest first, then vehicle 2's if documented
  bool simulate_2 = false;          // vehicle 2 has a documented rest: Δω2 is sampled and simulated
};

// Builds the plan. Throws InputError (file:line:key) when the scenario has no [impact], no
// [impact.motion_1] or no position for it, no [uncertainty.cuts], no documented rest for
// impact.vehicle_1, a documented rest component without its tolerance, or a documented rest of
// vehicle_2 without domega2 or [impact.motion_2] (or domega2 without one). The trajectory models
// come from sim::trajectory_model_of (its own InputErrors); only the end of each run is kept.
CutsPlan make_cuts_plan(const scenario::Scenario& s);

// One sample: the sampled change and its verdict.
struct CutSample {
  CutSampleStatus status = CutSampleStatus::Ok;
  double dv1_mag_mps = 0.0;
  double dv1_direction_rad = 0.0;
  double domega1_radps = 0.0;
  double domega2_radps = 0.0;  // 0 unless vehicle 2 is simulated
  bool accepted = false;
  double max_normalised_residual = 0.0;
  std::array<double, 2> cg_displacement_m{};  // of each simulated vehicle
  std::array<double, 2> total_rotation_rad{};
  bool operator==(const CutSample&) const = default;
};

// Sample `index` of the study. Pure: the same plan and index give the same sample.
CutSample run_cut_sample(const CutsPlan& plan, std::uint64_t index);

struct CutsConfig {
  std::uint64_t samples = 0;  // 1..kMaxCutSamples
  unsigned threads = 0;       // 0: oneTBB's default concurrency
  CutsDef def = cuts_defaults();
};

struct CutsResult : StudyHeader {
  std::uint64_t samples = 0;
  std::uint64_t accepted = 0;
  std::uint64_t not_at_rest = 0;
  std::uint64_t sim_failures = 0;
  bool domega2_simulated = false;
  scenario::CutsSpec ranges;
  // The bounds; nullopt when no sample was accepted. |Δω2| is [0, inf) unless simulated.
  std::optional<SelectionCut> cut;
  std::vector<CutSample> sample_results;  // by index
  sim::TrajectoryDef trajectory;          // the solver settings the runs used (vehicle 1's)
  unsigned threads = 0;
  double wall_time_s = 0.0;
  std::uint64_t failed() const { return not_at_rest + sim_failures; }
  // accepted / (samples − failed), 0 when every sample failed.
  double acceptance_fraction() const;
};

// Runs the study. Throws InputError (make_cuts_plan; samples outside 1..kMaxCutSamples).
CutsResult run_cuts(const scenario::Scenario& s, const CutsConfig& cfg);

// The same on a prepared plan (for tests that change a model).
CutsResult run_cuts(const CutsPlan& plan, const CutsConfig& cfg);

// The bounds of a set of samples: min and max of |Δv1|, |Δω1| and (when simulated) |Δω2| over the
// accepted ones; nullopt when none is accepted.
std::optional<SelectionCut> bounds_of(const std::vector<CutSample>& samples, bool domega2_simulated);

// ------------------------------------------------------------------------------------------------
// The likelihood weighting of the closed-form Monte Carlo.

// The weighted posterior of one quantity: percentiles of the weighted distribution (the smallest
// value whose cumulative weight reaches q·Σw, trials sorted by value then index), the weighted
// mean, and Kish's effective sample size (Σw)²/Σw².
struct WeightedStats {
  std::uint64_t count = 0;  // trials with a weight (ok trials whose simulation reached rest)
  double weight_sum = 0.0;
  double effective_samples = 0.0;
  double mean = 0.0;
  double p2_5 = 0.0, p50 = 0.0, p97_5 = 0.0;
  double min = 0.0, max = 0.0;  // of the trials with weight > 0 (the unweighted support)
};
// nullopt when the total weight is 0. Values and weights are parallel; weights >= 0.
std::optional<WeightedStats> weighted_stats(const std::vector<double>& values, const std::vector<double>& weights);

struct WeightedRun {
  std::string edr_id;
  std::string vehicle_id;
  std::size_t corridor = 0;
  std::uint64_t trials = 0;
  std::uint64_t failed = 0;       // closed-form failures (monte_carlo.h's reasons)
  std::uint64_t sim_failed = 0;   // trajectories that did not reach rest
  std::optional<WeightedStats> closing_speed_prior;      // unweighted, same trials
  std::optional<WeightedStats> closing_speed_posterior;  // likelihood-weighted
};

struct WeightedResult : StudyHeader {
  std::uint64_t trials = 0;
  std::vector<scenario::CorridorSpec> corridors;
  std::vector<RestTarget> targets;
  std::vector<WeightedRun> runs;  // edr-major, corridor-minor
  sim::TrajectoryDef trajectory;  // the solver settings the runs used (vehicle 1's)
  unsigned threads = 0;
  double wall_time_s = 0.0;
};

// Runs `trials` closed-form trials per EDR and corridor (the same trials as run_monte_carlo's
// first ones), simulates the EDR's vehicle to rest from each trial's Δv and Δω, and weights the
// trial by exp(−½·χ²) of that vehicle's rest residual. Throws InputError as make_plan and
// make_cuts_plan, without impact.at_rest or a departure direction (no closing speed), and when an EDR is on a vehicle
// without a documented rest or pre-impact motion.
WeightedResult run_weighted(const scenario::Scenario& s, const McConfig& cfg);

}  // namespace crashfit::uncertainty

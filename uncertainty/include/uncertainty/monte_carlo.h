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
// shards merged with merge_shards() give exactly the single run. One trial and its plan are
// mc_trial.h.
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
#include "uncertainty/mc_trial.h"
#include "uncertainty/rng.h"
#include "uncertainty/study.h"

namespace crashfit::uncertainty {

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

// The inputs a Monte Carlo samples: the scenario's [[uncertainty.inputs]] as given and, for each
// vehicle of the impact whose yaw inertia is estimated (yaw_inertia = "estimate") and that no input
// targets, the estimate's measured spread: a normal offset with σ = vehicle::kMacInnisRelativeSd
// (7.86 %) of the estimate, truncated at ±scenario::kDefaultTruncateSigma σ (docs/validation.md,
// "How good is 'estimate'?"; docs/scenario-format.md, [uncertainty]).
std::vector<scenario::UncertainInput> monte_carlo_inputs(const scenario::Scenario& s);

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
  std::vector<scenario::CorridorSpec> corridors;  // at least one; e.g. none and the paper's
  SelectionCut cut;
  McDef def = mc_defaults();
  // Called on the calling thread between waves with (trials done, trials of this run).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

struct McResult : StudyHeader {
  std::uint64_t total_trials = 0;  // T asked for
  std::uint64_t begin = 0;         // trials [begin, end) ran
  std::uint64_t end = 0;
  Shard shard;
  bool stopped_by_time_budget = false;
  std::vector<scenario::UncertainInput> inputs;  // as read (locations are not kept by merges)
  std::vector<scenario::CorridorSpec> corridors;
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
scenario::CorridorSpec default_corridor(const scenario::Scenario& s);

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

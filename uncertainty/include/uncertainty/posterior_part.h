#pragma once
// The result of the ensemble sampler (ensemble_sampler.h) for some or all of a study's K
// independent ensembles, as plain data: the stored draws of each ensemble, its move counts, the
// kernels of its sampling phase's KDE move, and where its walkers are now, with everything that
// identifies the study (the model's hash, the seed, the parameters and their prior box, the
// walkers and those of the sampling phase, K, the warm-up and thinning, the move's a, the start). An ensemble's draws depend only on the study and the ensemble's index (its
// random numbers are keyed by (seed, ensemble, step, walker)), so shards that ran different
// ensembles on different machines merge into exactly the part of one machine that ran them all,
// and a part can be continued for more steps into exactly the longer run (docs/posterior-design.md).
//
// The diagnostics treat each ensemble as one chain (mcmc_diagnostics.h): a parameter's draws are
// laid out ensemble-major, then step, then walker.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "uncertainty/mcmc_diagnostics.h"

namespace crashfit::uncertainty {

// What became of the proposed moves of one phase (warm-up or sampling) of one ensemble.
struct MoveCounts {
  std::uint64_t proposals = 0;  // moves proposed (stretch, mode jump or KDE)
  std::uint64_t accepted = 0;
  std::uint64_t outside = 0;    // outside the prior's box: rejected without evaluating the model
  std::uint64_t failed = 0;     // the model failed (a failed simulation): rejected and counted
  bool operator==(const MoveCounts&) const = default;
};
MoveCounts& operator+=(MoveCounts& a, const MoveCounts& b);
// accepted/proposals; NaN without proposals.
double acceptance_fraction(const MoveCounts& c);

struct EnsembleDraws {
  std::uint64_t index = 0;         // the ensemble's number k in 0..K−1: part of its random streams' key
  std::uint64_t steps_done = 0;    // steps taken (warm-up and sampling): the counter of the next step
  std::uint64_t stored_steps = 0;
  std::vector<double> theta;        // stored_steps × sampling_walkers × dimension, step-major
  std::vector<double> log_density;  // stored_steps × sampling_walkers
  MoveCounts warmup;
  MoveCounts sampling;
  std::uint64_t init_outside = 0;  // start candidates outside the box, redrawn
  std::uint64_t init_failed = 0;   // start candidates whose evaluation failed or had zero density, redrawn
  std::vector<double> state_theta;        // walkers × dimension: where the walkers are now
  std::vector<double> state_log_density;  // walkers
  // The kernels of the sampling phase's KDE move (SamplerDef::warmup_kernels): states of the
  // warm-up's second half, kernels × dimension; empty when the move uses the other half throughout.
  std::vector<double> kernels;
  bool operator==(const EnsembleDraws&) const = default;
};

enum class InitKind {
  Ball,   // around a point (the fit's best), a truncated normal of given sd per parameter
  Prior,  // dispersed over the prior (its sampler, or uniform over the box)
  Given,  // positions given by the caller
};
const char* init_name(InitKind k);  // "ball", "prior", "given"

enum class SamplerStatus {
  Ok,
  InitFailed,     // a walker found no start with a finite density in SamplerDef::init_attempts draws
  EssNotReached,  // the target ESS was not reached within the maximum number of steps
};
const char* status_name(SamplerStatus s);  // "ok", "init_failed", "ess_not_reached"

struct PosteriorPart {
  // Identity of the study: parts merge only when all of this agrees.
  std::string crashfit_version;  // set by the caller; parts of different versions are refused
  std::string scenario_sha256;   // the model's identity (the scenario file's hash)
  std::uint64_t seed = 0;
  std::vector<std::string> names;  // one per parameter
  std::vector<double> lo;          // the prior's box, per parameter (±inf allowed)
  std::vector<double> hi;
  std::size_t walkers = 0;         // W per ensemble
  std::size_t sampling_walkers = 0; // G ≤ W: walkers 0 .. G − 1 move in the sampling phase and are stored
  std::uint64_t ensembles = 0;     // K in the whole study
  std::uint64_t warmup_steps = 0;  // steps per ensemble before the first stored one
  std::uint64_t thin = 1;          // one step in `thin` is stored
  double stretch_a = 0.0;
  double mode_jump_fraction = 0.0;  // SamplerDef::mode_jump_fraction
  double kde_fraction = 0.0;        // SamplerDef::kde_fraction
  double kde_bandwidth = 0.0;       // SamplerDef::kde_bandwidth
  std::uint64_t warmup_kernels = 0; // SamplerDef::warmup_kernels (0 without KDE moves)
  InitKind init = InitKind::Prior;
  std::vector<double> init_centre;  // Ball
  std::vector<double> init_radius;  // Ball
  // The result.
  SamplerStatus status = SamplerStatus::Ok;
  std::vector<EnsembleDraws> runs;  // by increasing index; every one with the same stored_steps
  // How it was run: not part of the result's identity.
  unsigned threads = 0;
  double wall_time_s = 0.0;
  std::uint64_t merged_parts = 0;  // 0 for a direct run
};

std::size_t dimension(const PosteriorPart& p);
// Every ensemble 0..K−1 present.
bool complete(const PosteriorPart& p);
// The layout of one parameter's draws: the part's ensembles as chains.
ChainLayout chain_layout(const PosteriorPart& p);
// Parameter i's draws in chain_layout order.
std::vector<double> parameter_draws(const PosteriorPart& p, std::size_t i);
// A derived quantity (an impact speed, a Δv) of every draw, in chain_layout order.
std::vector<double> derived_draws(const PosteriorPart& p, const std::function<double(const double* theta)>& f);
// `count` draws that are nearly independent, into out[ℓ·dimension + i]: the walkers of every
// ensemble at the last stored step, then `stride_steps` stored steps before it (choose about the
// autocorrelation time τ), and so on. At stationarity the walkers of one step are independent
// (the ensemble's law is the product of the target's), and independent ensembles are. False
// when the part holds fewer draws at that spacing.
bool independent_draws(const PosteriorPart& p, std::size_t count, std::size_t stride_steps, double* out);
// The move counts of all the part's ensembles, of one phase.
MoveCounts total_counts(const PosteriorPart& p, bool sampling);

// Summary (mean, sd, quantiles, MCSEs, R̂, ESS, τ) of parameter i.
Summary summarise_parameter(const PosteriorPart& p, std::size_t i);
// The smallest bulk or tail ESS over the parameters (NaN if any is NaN): the stopping rule's figure.
double min_ess(const PosteriorPart& p);
// The posterior probability of a statement about θ (e.g. "speed > 13.4 m/s"): the fraction of
// draws for which it holds, with its MCSE from the indicator's ESS.
Probability posterior_probability(const PosteriorPart& p, const std::function<bool(const double* theta)>& holds);

// Combines parts (shards) of one study into the part of a single run of all K ensembles. Throws
// InputError naming the part (its name in part_names, or "part N") when the parts differ in
// identity (version, scenario hash, seed, parameters, box, walkers, sampling walkers, K, warm-up,
// thinning, a, the
// shares of moves, the KDE bandwidth and warm-up kernels, start) or in their stored steps, or when
// the ensembles are not each present exactly once.
PosteriorPart merge_parts(const std::vector<PosteriorPart>& parts, const std::vector<std::string>& part_names);

// Equal results: everything but threads, wall time and merged_parts, compared bit for bit.
bool same_result(const PosteriorPart& a, const PosteriorPart& b);

// The part as JSON text (format 4; doubles in the shortest form that reads back to the same bits;
// an infinite bound as null) and back. The reader throws InputError naming `file` and the key
// when the text is not a partial posterior result of this format or is inconsistent.
std::string part_to_json(const PosteriorPart& p);
PosteriorPart part_from_json(std::string_view text, const std::string& file);

}  // namespace crashfit::uncertainty

#pragma once
// The affine-invariant ensemble sampler of Goodman & Weare, "Ensemble samplers with affine
// invariance", Comm. App. Math. Comp. Sci. 5(1):65-80 (2010), with the stretch move, in the
// parallel form of Foreman-Mackey, Hogg, Lang & Goodman, "emcee: the MCMC hammer", PASP 125:306
// (2013), §3 (Algorithm 3):
//   - W walkers (even, W >= 2d) are split into halves S0 = [0, W/2) and S1 = [W/2, W);
//   - every walker k of S0 picks a partner j uniformly from S1, draws z from g(z) ∝ 1/√z on
//     [1/a, a] (z = ((a − 1)u + 1)²/a), proposes Y = X_j + z(X_k − X_j) and accepts it with
//     probability min(1, z^(d−1)·p(Y)/p(X_k)); then S1 does the same with partners from the updated
//     S0. Within a half the moves are independent, so they run in parallel (oneTBB).
// A proposal outside the prior's box is rejected without evaluating the model; a failed
// evaluation (a failed simulation) is rejected and counted, never replaced by a penalty, which
// would bias the posterior (../shared/notes/inference.md).
//
// Reproducibility (CONVENTIONS.md): every random number of walker k of ensemble e at step s comes
// from its own counter-based stream keyed by (seed, e, s, k) (rng.h), so the draws are bit-identical
// for any number of threads, and K independent ensembles can run on different machines and merge
// into exactly the single run (posterior_part.h).
//
// The target is generic: a log density with a per-thread workspace (the event model's per-thread
// data, later), which must be a pure function of θ (the workspace is scratch, not state).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "uncertainty/posterior_part.h"
#include "uncertainty/rng.h"

namespace crashfit::uncertainty {

// One evaluation of the log density.
struct Evaluation {
  double log_density = 0.0;  // log p(θ) up to a constant; −inf is a zero density (a rejection)
  bool ok = false;           // false: the model failed; a NaN or +inf log density counts as failed too
};

// The target as the sampler sees it. make_workspace is called once per thread when the sampler is
// made (it may allocate); log_density is called only inside the box, concurrently from several
// threads, each with its own workspace, and should not allocate.
struct Target {
  std::vector<double> lo;  // the prior's box per parameter (lo < hi; ±inf allowed), e.g. a
  std::vector<double> hi;  // uniform prior's bounds or the support of another prior
  std::function<std::shared_ptr<void>()> make_workspace;  // empty: no workspace (nullptr is passed)
  std::function<Evaluation(const double* theta, void* workspace)> log_density;
  // Dispersed starts: one draw from the prior into theta. Empty: uniform over the (finite) box.
  std::function<void(Stream& g, double* theta)> sample_prior;
};

// A target with a typed workspace: make() -> Workspace, log_p(const double*, Workspace&) -> Evaluation.
template <class Workspace, class Make, class LogP>
Target make_target(std::vector<double> lo, std::vector<double> hi, Make make, LogP log_p) {
  Target t;
  t.lo = std::move(lo);
  t.hi = std::move(hi);
  t.make_workspace = [make] { return std::static_pointer_cast<void>(std::make_shared<Workspace>(make())); };
  t.log_density = [log_p](const double* theta, void* ws) { return log_p(theta, *static_cast<Workspace*>(ws)); };
  return t;
}

struct SamplerDef {
  double stretch_a = 2.0;
  // The share of moves that are differential-evolution mode jumps instead of stretch moves
  // (below), each walker choosing by its own uniform.
  double mode_jump_fraction = 0.0;
  // The share of moves that are independence proposals drawn from a kernel density estimate of
  // the other half (below), chosen by the same uniform.
  double kde_fraction = 0.0;
  // The KDE's bandwidth: this times Scott's factor (kde_proposal.h).
  double kde_bandwidth = 1.5;
  // The sampling phase's KDE move draws from a kernel density estimate of at most this many states
  // of the warm-up's second half, fixed for the whole sampling phase (below); 0: from the other
  // half throughout, as emcee 3.
  std::uint64_t warmup_kernels = 1024;
  // The walkers that move and are stored in the sampling phase: walkers 0 .. this − 1 of each
  // ensemble (below); 0: all of them.
  std::size_t sampling_walkers = 0;
  int init_attempts = 1000;
  double ball_truncation_sd = 3.0;
  std::uint64_t ess_check_every = 100;
};
// stretch_a = 2 (Goodman & Weare 2010, §3, and emcee's default);
// mode_jump_fraction = 0 (the stretch move alone, as published). A walker cannot leave a mode by a
// stretch along the line through one partner, so the walkers of a multimodal posterior keep the
// share of modes they started with. The mode jump of differential-evolution MCMC (ter Braak,
// "A Markov Chain Monte Carlo version of the genetic algorithm Differential Evolution", Stat.
// Comput. 16:239-249, 2006, §2.2: γ = 1) proposes Y = X_k + (X_a − X_b) with a ≠ b drawn from the
// other half: with X_a and X_b in different modes, Y lands in X_a's mode where X_k sits in X_b's.
// The proposal is symmetric, so it is accepted with min(1, p(Y)/p(X_k)); a mixture of the two
// kernels with a fixed share keeps the target invariant. A share of 0.1 is ter Braak's "γ = 1
// every 10th generation";
// kde_fraction = 0 (off). The KDE move of emcee 3 (Foreman-Mackey et al., "emcee v3: A Python
// ensemble sampling toolkit for affine-invariant MCMC", JOSS 4(43):1864, 2019, moves.KDEMove):
// the other half's n walkers define a Gaussian kernel density estimate q, one kernel on each
// walker; walker k proposes Y ~ q, independently of X_k, and accepts with
// min(1, p(Y) q(X_k) / (p(X_k) q(Y))), the Metropolis–Hastings ratio of an independence proposal
// (Tierney, "Markov chains for exploring posterior distributions", Ann. Stat. 22:1701-1728, 1994,
// §2.3.3). q depends only on the other half, which stands still while this half moves, so each
// walker's move keeps p invariant given the other half, as the stretch move does (Foreman-Mackey
// et al. 2013, §3). Where a mode jump needs two partners in two modes and modes of one shape, a KDE
// proposal lands in any mode that holds walkers of the other half, in proportion to them, and the
// ratio corrects the proportion. The kernels come in up to two clusters by 2-means, each with its
// own covariance, so that each of two modes gets kernels of its own shape (kde_proposal.h). With
// too few walkers for a covariance that is positive definite, a KDE move is a stretch move;
// kde_bandwidth = 1.5: Scott's factor is the bandwidth of least mean integrated squared error for
// a normal density (Scott 1992, §6.3), the best estimate of p; an independence proposal is better
// somewhat wider than p, since the chain sticks where q ≪ p (Tierney 1994, §2.3.3: it is
// uniformly ergodic only when p/q is bounded). On the IPTM posterior (a) (docs/validation.md), at
// 1024 warm-up kernels and KDE moves only, scales 1, 1.25, 1.5 and 2 gave a KDE acceptance of
// 0.44, 0.40, 0.36, 0.23 and a smallest bulk ESS over four seeds of 8880 (one seed), 3232-10831,
// 8410-12182, 2749-5060 (the smallest tail ESS 2982, 2176-6032, 2866-9390, 1942-3387); 0.5 gave
// 0.23 and 120;
// warmup_kernels = 1024. The other half's n = W/2 walkers are few kernels for a density in d
// dimensions, and they move: the proposal follows the half. Once the warm-up has brought the
// walkers to the posterior, the states of its second half (W walkers at up to ⌊w/2⌋ steps, at
// most this many, at every stride-th step back from the last warm-up step) are a sample of it, and
// a KDE of them, fitted once at the end of the warm-up and fixed for the whole sampling phase, is
// the proposal of an independence Metropolis–Hastings chain for each walker (Tierney 1994): the
// proposal depends on no other walker, the target stays invariant for any q, and the walkers'
// draws are as nearly independent as q is close to p. Fitting a proposal in the warm-up and
// freezing it for the draws is what Stan does with its step size and metric (Stan Reference
// Manual, "HMC algorithm parameters", "Automatic parameter tuning"). On the IPTM posterior (a)
// the fixed kernels gave a smallest bulk ESS of 8410-12182 against 1250-5439 with the other half
// (4 seeds, KDE moves only, bandwidth 1.5), and R̂ 1.04-1.06 against 1.09-1.17, in 16 s against
// 13.6 s (19 s before q(X_k) was kept per walker); at bandwidth 1 (one seed), 256 kernels gave an
// acceptance of 0.38 and a bulk ESS of 1747 against 1024's 0.44 and 8880, and 4000 gave 0.43 and
// 5282 in 50 % more time. The kernels are kept with the part
// (PosteriorPart's runs[].kernels), so a continued or merged run has the very q of the single run;
// sampling_walkers = 0 (all W). Under the warm-up's fixed kernels every move is an independence
// proposal whose acceptance depends on the walker's own state alone, so the walkers of the sampling
// phase are independent Markov chains, each keeping p invariant whatever the others do (Tierney
// 1994). The W walkers the warm-up needs for its kernels are then not needed to draw: G < W walkers
// for W/G times as many steps give the same draws and the same ESS from chains W/G times as long,
// and split-R̂, which compares each chain's halves, is about 1 + (τ − 1)/(2n) at stationarity for
// n steps per half and τ steps of autocorrelation, so its excess falls W/G times. Walker k's draws
// are bit for bit those of walker k in the run of all W (its streams are keyed by k alone). The
// other W − G walkers stay where the warm-up left them. G < W needs every move of the sampling
// phase to be a KDE move on the warm-up's kernels (kde_fraction = 1, warmup_kernels > 0): a
// stretch move or a mode jump would draw on partners that no longer move;
// init_attempts = 1000 candidate starts per walker before the run reports InitFailed;
// ball_truncation_sd = 3 (a ball start's normal is cut at ±3 sd, so a start stays near the point);
// ess_check_every = 100 stored steps between checks of the target ESS.
// The in-class values are these defaults, and sampler_defaults() returns SamplerDef{}.
SamplerDef sampler_defaults();

// Whether every move of the sampling phase is a KDE move on the warm-up's kernels (kde_fraction = 1,
// warmup_kernels > 0): then each walker draws as a chain of its own, and fewer than all may draw
// (sampling_walkers).
bool walkers_draw_independently(const SamplerDef& def);

struct Init {
  InitKind kind = InitKind::Prior;
  std::vector<double> centre;  // Ball: the point (inside the box)
  std::vector<double> radius;  // Ball: the sd per parameter (> 0), in the parameter's units
  std::vector<double> given;   // Given: this run's ensembles × walkers × dimension
};

struct SamplerConfig {
  std::uint64_t seed = 0;
  std::size_t walkers = 0;          // W per ensemble: even, >= 2·dimension and >= 4
  std::uint64_t ensembles = 4;      // K in the whole study (K >= 4 for a meaningful R̂)
  std::uint64_t first_ensemble = 0; // this run's ensembles: [first, first + count)
  std::uint64_t ensemble_count = 0; // 0: all K
  std::uint64_t warmup_steps = 0;   // discarded steps per ensemble
  std::uint64_t steps = 0;          // stored steps per ensemble (>= 4); with target_ess, the most
  std::optional<double> target_ess; // end when min_ess() >= this (checked every ess_check_every)
  std::uint64_t thin = 1;           // store one step in thin
  Init init;
  unsigned threads = 0;             // 0: oneTBB's default concurrency
  std::string crashfit_version;     // recorded for merges
  std::string scenario_sha256;      // the model's identity, recorded for merges
  std::vector<std::string> names;   // parameter names (default "theta[i]")
  SamplerDef def = sampler_defaults();
  // Called on the calling thread every 10 steps with (steps done, steps at most), per ensemble.
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

// The stepping engine behind run_sampler, for tests and benchmarks. Construction validates the
// configuration (InputError with the key, e.g. "posterior.walkers"), makes one workspace per
// thread and places the walkers (in parallel). step() moves every ensemble of the run by one
// step, stores it when it is a sampling step that the thinning keeps, and allocates nothing
// once reserve() has made room for the stored steps.
class EnsembleSampler {
 public:
  EnsembleSampler(const Target& target, const SamplerConfig& cfg);
  // Continues a part (from its walkers' state and step counters), storing into a copy of it.
  EnsembleSampler(const Target& target, const PosteriorPart& from, unsigned threads);
  ~EnsembleSampler();
  EnsembleSampler(const EnsembleSampler&) = delete;
  EnsembleSampler& operator=(const EnsembleSampler&) = delete;

  bool ready() const { return ready_; }  // every walker placed; else part().status is InitFailed
  void reserve(std::uint64_t stored_steps);
  void step();
  std::uint64_t steps_done() const;  // per ensemble
  std::uint64_t stored_steps() const;
  PosteriorPart part() const;

 private:
  struct Ensemble;
  struct Arena;  // the oneTBB arena of `threads_` slots (kept out of this header)
  void start_threads(const Target& target, unsigned threads);  // threads_, the arena, a workspace per slot
  void place_walkers(const Init& init);
  void move_half(Ensemble& e, std::size_t walker, std::size_t half, bool sampling, void* workspace);
  template <class F>
  void for_each_walker(std::size_t per_ensemble, F&& f);

  const Target* target_ = nullptr;
  std::size_t dim_ = 0;
  PosteriorPart meta_;  // identity and counters; runs hold the stored draws
  std::vector<Ensemble> ensembles_;
  std::vector<std::shared_ptr<void>> workspaces_;  // one per thread slot
  std::unique_ptr<Arena> arena_;
  unsigned threads_ = 1;
  bool ready_ = false;
  std::uint64_t init_attempts_ = 0;
  double ball_truncation_sd_ = 0.0;
};

// A whole run: place, warm up, sample for cfg.steps (or until the target ESS), and return the
// part. Never throws for a failed evaluation; throws InputError for an invalid configuration
// (and for a target ESS on a run of only some of the ensembles: the stopping rule needs them all,
// so shards run a step count, or are continued with continue_sampler).
PosteriorPart run_sampler(const Target& target, const SamplerConfig& cfg);

// `more_steps` further stored steps of every ensemble of a part (its warm-up long done): the
// result is bit for bit the part that a run of the longer length would have given.
PosteriorPart continue_sampler(const Target& target, const PosteriorPart& part, std::uint64_t more_steps,
                               unsigned threads = 0);

// The key of walker k's stream at step s of ensemble e: rng.h's stream_key on a seed separated
// from the Monte Carlo's, so a study's streams never coincide with those of `crashfit mc` under
// the same scenario seed. Starts use step kInitStep.
inline constexpr std::uint64_t kInitStep = ~std::uint64_t{0};
std::uint64_t sampler_stream_key(std::uint64_t seed, std::uint64_t ensemble, std::uint64_t step, std::uint64_t walker);

}  // namespace crashfit::uncertainty

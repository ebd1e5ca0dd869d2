#pragma once
// The posterior of the event (issue 15): what the evidence says about the free parameters of
// [fit], and about every quantity they determine, as a distribution rather than a tuned point.
//
//   p(θ | evidence) ∝ p(θ) · Π_i N(simulated_i(θ) − documented_i; 0, σ_i²)
//
// θ are the fit's free parameters (optimizer/fit_problem.h), each with its prior
// (scenario::FitPriorSpec: uniform over the bounds unless the file gives a normal truncated to them
// or a triangular on them). Each target's residual is Gaussian with σ its tolerance unless the
// target states its own sigma (docs/scenario-format.md), so log p = log prior − ½ Σ z_i², with
// z_i = (simulated − documented)/σ: the fit's objective with σ in place of the tolerance. The
// simulator is the full event: impulse model and trajectories to rest (sim/event.h). A parameter
// combination the simulator refuses (an impact that does not close, a trajectory the integrator
// cannot finish) is a failed evaluation: rejected and counted, never a penalty (a penalty would put
// probability where the model does not work; ../shared/notes/inference.md).
//
// The sampler is the affine-invariant ensemble sampler (uncertainty/ensemble_sampler.h),
// deterministic from [scenario] seed and bit-identical for any thread count. The derived
// quantities (impact speeds, Δv, PDOF, Δω, closing speed, energy lost) need only the impulse
// stage of each stored draw; the posterior predictive of each target needs the whole event, on
// nearly independent draws (every walker of every ensemble at steps spaced by the autocorrelation
// time).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optimizer/fit_problem.h"
#include "uncertainty/ensemble_sampler.h"
#include "uncertainty/mcmc_diagnostics.h"
#include "uncertainty/posterior_part.h"
#include "units/units.h"

namespace crashfit::inference {

struct PosteriorDef {
  std::size_t walkers = 0;          // W per ensemble; 0: 20·d for d free parameters, at least 16
  std::uint64_t ensembles = 4;      // K independent ensembles (the chains R̂ compares)
  std::uint64_t draws = 64000;      // stored draws in all: steps per ensemble = draws/(K·G), G the sampling walkers
  std::uint64_t warmup_steps = 0;   // discarded steps per ensemble; 0: half of draws/(K·W)
  std::optional<double> target_ess; // end early when min(bulk, tail ESS) reaches it
  unsigned threads = 0;             // 0: oneTBB's default concurrency
  std::size_t predictive_draws = 200; // nearly independent draws simulated to rest for the predictive
  std::size_t prior_draws = 4000;     // prior draws for the prior's interval of every quantity
  double rhat_warn = 1.01;            // warn when a quantity's R̂ exceeds it
  double mode_jump_fraction = 0.0;    // share of DE-MCMC mode jumps (uncertainty::SamplerDef)
  double kde_fraction = 1.0;          // share of KDE independence moves (uncertainty::SamplerDef)
  std::uint64_t warmup_kernels = 1024; // the sampling phase's KDE kernels (uncertainty::SamplerDef)
  std::size_t sampling_walkers = 8;    // G walkers per ensemble draw in the sampling phase (uncertainty::SamplerDef); 0: all W
};
// walkers = 0 (20·d, at least 16: in the warm-up the KDE move's proposal is a kernel density
//   estimate of the other half, W/2 kernels in two clusters of more than d + 1 each, and its
//   acceptance grows with the kernels: on the IPTM posterior (d = 5) the smallest bulk ESS at
//   ~60000 evaluations measured a median of about 300 with 40 walkers, 390-1070 with 64 and
//   830-2110 with 96 (before the warm-up's kernels); with the warm-up's kernels and KDE moves only,
//   2626-7138 with 40 walkers, 5736-9274 with 60 and 8410-12182 with 100 (4 seeds each),
//   docs/validation.md; Goodman & Weare need only W > d);
// ensembles = 4 (Vehtari et al. 2021 recommend at least 4 chains for R̂);
// draws = 64000 stored draws (2000 stored steps of 4 × 8 sampling walkers; about 64000 event
//   evaluations with the warm-up, 16 s on 2 cores for the bundled scenario, docs/validation.md);
// warmup_steps = 0 (half the steps the draws would take with all W walkers: on the IPTM posterior
//   (d = 5, W = 100) 80 steps from starts dispersed over the prior; its second half gives the
//   sampling phase's KDE kernels; a run whose ensembles have not forgotten their starts shows it
//   in R̂);
// target_ess = none (the run ends on its draws);
// predictive_draws = 200 (the predictive's 5-95 % band to about ±2 % in probability);
// prior_draws = 4000 (the prior's 2.5/97.5 % quantiles to about ±0.5 % in probability);
// rhat_warn = 1.01 (Vehtari et al. 2021);
// mode_jump_fraction = 0 and kde_fraction = 1: every move is a KDE move (emcee 3's KDEMove in the
//   warm-up, then an independence sampler on the warm-up's kernels, uncertainty::SamplerDef). Its
//   proposals land in every mode that holds kernels, with kernels of each mode's own shape, so the
//   mode jumps of DE-MCMC (ter Braak 2006) are not needed to carry walkers between the modes of the
//   IPTM Chevy's steer (docs/validation.md). On the IPTM posterior (a), 4 seeds, the smallest bulk
//   ESS was 8410-12182 with KDE moves only, 2469-6865 with 0.9 of them and 0.1 of stretch moves, and
//   3649-7012 with 0.8 and 0.1 of mode jumps: a stretch move's proposal is local, and where the
//   kernels already propose nearly independent points it only adds autocorrelation. The stretch
//   move stays where a KDE cannot be fitted (too few walkers for a covariance), and on request;
// warmup_kernels = 1024 (uncertainty::SamplerDef);
// sampling_walkers = 8, at most W, and all W unless every move is a KDE move on the warm-up's
//   kernels (uncertainty::SamplerDef: under the fixed kernels each walker is an independent chain,
//   so fewer walkers for more steps give the same draws from longer chains). Split-R̂ is about
//   1 + (τ − 1)/(2n) for n steps per half-chain; the IPTM posterior's τ measured 5-8 steps with
//   160 stored steps of 100 walkers (R̂ 1.02-1.05 from n = 80). 64000 draws from 4 × 8 walkers are
//   2000 steps, n = 1000, so R̂ − 1 ≈ 0.002-0.0035 at those τ, a third of Vehtari et al.'s 0.01:
//   the margin is for the noise of the between-chain variance, estimated from 2K = 8 half-chains.
// The in-class values are these defaults, and posterior_defaults() returns PosteriorDef{}.
PosteriorDef posterior_defaults();

// A quantity's prior interval (the central 95 %) beside its posterior summary.
struct QuantityResult {
  std::string name;  // e.g. "buick.speed", "buick.impact_speed_mps"
  units::Dimension dimension = units::Dimension::Speed;
  std::string prior;         // e.g. "uniform", "normal(0.72, 0.04)", "derived"
  double prior_q025 = 0.0;   // SI
  double prior_q975 = 0.0;
  uncertainty::Summary summary;  // SI
  bool ok = true;  // false: some draw gave no value (the impact stage failed); summary not filled
};

// The posterior predictive of one residual of one target: the simulated value over nearly
// independent draws, against the documented one.
struct PredictiveResult {
  std::string target;    // e.g. "chevy.rest"
  std::string residual;  // e.g. "displacement"
  units::Dimension dimension = units::Dimension::Length;
  double documented = 0.0;  // SI
  double sigma = 0.0;       // the likelihood's σ, SI
  std::size_t draws = 0;    // simulated successfully
  double mean = 0.0;
  double sd = 0.0;
  double q05 = 0.0;
  double q95 = 0.0;
};

// A statement about one quantity, e.g. "buick.speed > 30 mph".
struct Statement {
  std::string text;      // as given
  std::size_t quantity = 0;  // into the parameters, then the derived quantities
  bool greater = true;   // > or >= (ties have probability zero for a continuous posterior)
  double value_si = 0.0;
};
struct ProbabilityResult {
  Statement statement;
  uncertainty::Probability probability;
};

struct EventPosterior {
  uncertainty::PosteriorPart part;
  std::vector<QuantityResult> parameters;
  std::vector<QuantityResult> derived;
  std::vector<PredictiveResult> predictive;
  std::vector<ProbabilityResult> probabilities;
  std::uint64_t evaluations = 0;  // of the event, by the sampler (starts, warm-up and sampling)
  std::uint64_t failed = 0;       // evaluations whose simulation failed (rejected, counted)
  double acceptance = 0.0;        // of the sampling phase
  double wall_s = 0.0;
  std::vector<std::string> warnings;  // R̂ above rhat_warn, a target ESS not reached, ...
};

// Whether a quantity's draws are constant up to rounding (sd ≤ 1e-9·max(1, |mean|) in SI: the
// speed of a vehicle at rest, a PDOF the parameters do not move): it has no R̂ and no ESS.
bool is_constant(const uncertainty::Summary& s);

// The names and dimensions of the derived quantities of a problem, in the order of
// EventPosterior::derived: per vehicle of the impact "<id>.impact_speed_mps", "<id>.dv_cg_x_mps",
// "<id>.dv_cg_y_mps", "<id>.dv_cg_mps", "<id>.pdof_rad", "<id>.domega_radps", then
// "closing_speed_mps" (|v1 − v2| of the CGs before the impact) and "energy_lost_j".
struct DerivedName {
  std::string name;
  units::Dimension dimension;
};
std::vector<DerivedName> derived_names(const optimizer::FitProblem& problem);

// The derived quantities of θ (impulse stage only), into out[0 .. derived_names().size()); false
// when the impact stage fails for θ (out then NaN).
// The second form runs on a per-thread workspace (optimizer::make_workspace).
bool derived_values(const optimizer::FitProblem& problem, const double* theta, double* out);
bool derived_values(const optimizer::FitProblem& problem, const double* theta, double* out, optimizer::Workspace& ws);

// The log density of θ (log prior − ½ χ²), for the sampler and the tests.
// The second form runs on a per-thread workspace (optimizer::make_workspace), as the sampler does.
uncertainty::Evaluation log_posterior(const optimizer::FitProblem& problem, const double* theta);
uncertainty::Evaluation log_posterior(const optimizer::FitProblem& problem, const double* theta, optimizer::Workspace& ws);

// The sampler's target: the box of the bounds, the log density, the prior's sampler.
uncertainty::Target posterior_target(const optimizer::FitProblem& problem);

// A statement "NAME > VALUE UNIT" (or >=, <, <=) about a parameter or a derived quantity (its
// name with or without the unit suffix, e.g. "buick.impact_speed"). Throws InputError (key
// "--probability") naming what was expected: an unknown name (with the names), an operator, or a
// value of the wrong dimension.
Statement parse_statement(const std::string& text, const optimizer::FitProblem& problem);

// Runs the sampler with `cfg` (its seed, version, hash and names are the caller's; the rest from
// def) and summarises. Throws InputError for an invalid configuration; a failed simulation is
// never fatal. A run whose walkers found no start is returned with part.status InitFailed and no
// summaries.
EventPosterior run_event_posterior(const optimizer::FitProblem& problem, const PosteriorDef& def,
                                   const uncertainty::SamplerConfig& cfg, const std::vector<Statement>& statements);

// The summaries (parameters, derived, predictive, probabilities, warnings) of a complete part, as
// run_event_posterior makes them: for a part merged from shards.
EventPosterior summarise_event_posterior(const optimizer::FitProblem& problem, const PosteriorDef& def,
                                         uncertainty::PosteriorPart part, const std::vector<Statement>& statements);

// The sampler configuration of a posterior run (walkers, ensembles, steps, warm-up from def and
// the dimension) without the caller's identity fields. Throws InputError when draws is smaller
// than 4 steps of every walker.
uncertainty::SamplerConfig sampler_config(const optimizer::FitProblem& problem, const PosteriorDef& def);

}  // namespace crashfit::inference

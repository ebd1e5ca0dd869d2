#pragma once
// Simulation-based calibration of the event's posterior (Talts et al. 2018; uncertainty/sbc.h) on
// the full simulator: draw the parameters of a synthetic event from the prior of a fit problem,
// simulate its evidence (every target's documented value) and add the likelihood's noise, run the
// posterior on it, and record the rank of the truth among nearly independent posterior draws. If
// the posterior is right, the ranks are uniform. This checks the whole chain at once: the
// likelihood's σ, the priors, the sampler and its convergence on the event.
#include <cstdint>
#include <optional>

#include "inference/event_posterior.h"
#include "uncertainty/rng.h"
#include "uncertainty/sbc.h"

namespace crashfit::inference {

// The problem with every target's documented value replaced by the event simulated at theta plus
// N(0, σ²) noise (σ the likelihood's, per residual; a rest position gets an isotropic 2-D normal).
// nullopt when the event at theta fails. Throws InputError for a target whose evidence cannot be
// synthesised with Gaussian noise: a path point (a distance to a path) and a bound.
std::optional<optimizer::FitProblem> synthetic_evidence(const optimizer::FitProblem& problem, const double* theta,
                                                        uncertainty::Stream& g);

struct EventSbcDef {
  uncertainty::SbcConfig sbc;  // seed, replications N, draws L, bins B
  PosteriorDef posterior;      // the sampler of each replication (its threads too)
};

struct EventSbcResult {
  uncertainty::SbcResult sbc;
  std::vector<std::string> names;  // the parameters, in the order of sbc.parameters
  std::uint64_t unconverged = 0;   // replications with some R̂ > posterior.rhat_warn (kept: SBC judges them)
  double wall_s = 0.0;
};

// Runs the calibration. A replication whose truth does not simulate, or whose posterior finds no
// start or too few draws, is counted in sbc.failed and left out.
EventSbcResult run_event_sbc(const optimizer::FitProblem& problem, const EventSbcDef& def);

}  // namespace crashfit::inference

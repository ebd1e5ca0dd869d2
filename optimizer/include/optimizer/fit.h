#pragma once
// The fit: NLopt searches the free parameters (optimizer/fit_problem.h) for the least objective
// Σ((simulated − documented)/tolerance)² in two stages, as PC-Crash's collision optimizer does
// (Moser & Steffan, SAE 980373): a global derivative-free stage over the whole box of bounds,
// because the rest-position error surface is discontinuous and has several valleys (McHenry,
// SAE 2003-01-0486), then a local stage from the best point found. Then a profile of each free
// parameter: how far it can move with the objective still within best + 1 (every target is
// scaled by its tolerance, so +1 is one tolerance on one residual): the fit's honest uncertainty.
// The answer is that interval, not the best point: a parameter whose profile reaches a bound,
// spans most of its bounds, or is flat around the best point is not determined by the evidence
// (Profile::determined; the profile-likelihood identifiability of Raue et al., Bioinformatics 25,
// 2009, with a flat profile their structurally, one open at a bound their practically
// non-identifiable case). And a best point whose residuals stay far outside their tolerances does
// not reproduce the evidence at all (FitQuality).
//
// The search runs in normalised coordinates u = (x − lower)/(upper − lower) in [0, 1]^n, so that
// the algorithms' steps and tolerances mean the same share of every parameter's range.
//
// Deterministic: DIRECT-L, BOBYQA and Subplex use no random numbers; CRS2 and MLSL draw from
// NLopt's generator, which is seeded with the scenario's seed (nlopt::srand) before each stage,
// so the same scenario gives the same answer. The time budget is a safety stop only: when it ends
// a stage the result says so (time_budget_hit), and such a result depends on the machine.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "optimizer/fit_problem.h"
#include "scenario/fit.h"

namespace crashfit::optimizer {

// The algorithm settings (not physical data). The defaults are fit_options_defaults().
struct FitOptions {
  scenario::FitGlobalAlgorithm global = scenario::FitGlobalAlgorithm::DirectL;
  scenario::FitLocalAlgorithm local = scenario::FitLocalAlgorithm::Bobyqa;
  int max_evaluations = 2000;
  double time_budget_s = 10.0;
  double global_share = 0.5;
  int multistart = 16;
  double local_xtol = 1e-7;
  double local_initial_step = 0.05;
  double failure_penalty = 1e6;
  scenario::FitProfileMode profile = scenario::FitProfileMode::Reoptimize;
  double profile_threshold = 1.0;
  int profile_evaluations = 60;
  double profile_first_step = 1.0 / 64.0;
  int profile_bisections = 5;
  // What the evidence determines (Profile::determined) and whether the fit reproduces it at all
  // (FitQuality), below.
  double undetermined_width = 0.5;
  double flat_rise = 1.0 / 16.0;
  double inconsistent_residual = 3.0;
  double inconsistent_probability = 1e-3;
  unsigned threads = 0;
};

// The defaults, each with its unit and reason:
//   global = DirectL: deterministic, needs only finite bounds, and divides the whole box, so it
//     does not miss a narrow valley for want of a lucky start;
//   local = Bobyqa: the objective is smooth within a valley (CVODE at rtol 1e-8), where BOBYQA's
//     quadratic models converge in few evaluations; Sbplx for a noisier objective;
//   max_evaluations = 2000 (simulations of the event, for both stages): one event costs 1-10 ms,
//     so the fit stays within a few seconds;
//   time_budget_s = 10 s: a safety stop of both stages' wall time (not reached by the default
//     evaluation budget on the bundled scenario);
//   global_share = 0.5 (dimensionless): half of the evaluations for the global stage, half left
//     for the local polish (the local stage usually stops on local_xtol well before);
//   multistart = 16 (points per MLSL iteration, GN_MLSL_LDS's population): 4-8 per dimension for
//     the 2-5 free parameters of a typical reconstruction;
//   local_xtol = 1e-7 (dimensionless, of each parameter's range): the local stage stops when a
//     step moves every normalised parameter by less; a 40 mph speed range then resolves 4e-6 mph;
//   local_initial_step = 0.05 (of each range): BOBYQA's initial trust radius from the global
//     stage's best point, about the size of DIRECT-L's boxes after a few hundred evaluations;
//   failure_penalty = 1e6 (dimensionless, in units of the objective): the objective of an
//     evaluation whose simulation fails (impact refused, trajectory solver failure, impossible
//     parameters) — a thousand tolerances on one residual, far above any objective the search
//     compares it with, but finite so that DIRECT-L's box bookkeeping and BOBYQA's models stay
//     finite;
//   profile = Reoptimize: at each scanned value the other free parameters are re-optimised locally
//     (a profile of the objective, the honest interval when the parameters trade off against
//     each other; Fixed, which holds them at their best values, gives narrower intervals);
//   profile_threshold = 1 (dimensionless): the profile's edge is where the objective reaches
//     best + 1;
//   profile_evaluations = 60: the budget of each local re-optimisation of a profile point;
//   profile_first_step = 1/64 (of the range): the scan leaves the best value in steps 1/64,
//     1/32, 1/16, ... of the range (doubling) until the objective exceeds the threshold or the
//     bound is reached;
//   profile_bisections = 5: then the edge is bisected 5 times, to 1/32 of the last step;
//   undetermined_width = 0.5 (of the parameter's range): a profile wider than half the bounds
//     ("the objective stays within 1 of the best over most of its bounds") is not determined;
//   flat_rise = 1/16 (of profile_threshold): the best point is an artefact of a flat objective when,
//     half-way from it to each edge of its profile, the objective has risen by less than this. A
//     quadratic minimum (the objective of a parameter the residuals fix, to first order) rises by
//     1/4 there; 1/16 is a quarter of that, i.e. a curvature at the best point at most a quarter of
//     what the profile's width implies. Then the evidence bounds the parameter (the interval) but
//     does not pick a value inside it: the best point is wherever the search first met the flat
//     bottom (DIRECT's first sample is the centre of the bounds);
//   inconsistent_residual = 3 (tolerances): a residual beyond three tolerances;
//   inconsistent_probability = 1e-3: or an objective above the (1 − 1e-3) quantile of χ² with as
//     many degrees of freedom as residuals. Reading each tolerance as one standard deviation (as
//     the likelihood weighting does, uncertainty/cuts.h), a fit that agrees with its evidence
//     gives either in under 0.3 % of cases; FitQuality then says the fit does not reproduce the
//     evidence, and the CLI exits 1.
//   threads = 0 (every core): the profiles run in parallel, one parameter per task, each with its
//     own workspace (the search itself is sequential: each NLopt step needs the one before). A
//     profile does not depend on the others or on the thread it runs on, so the result is the same
//     bit for bit for any count.
// The in-class values are these defaults, and fit_options_defaults() returns FitOptions{}.
FitOptions fit_options_defaults();

// The configuration to run: the scenario's [fit] as written (variant empty), or with the
// parameters and targets of [fit.variants.NAME] added (its description replaces [fit]'s, and
// FitSpec::variant names it). Throws InputError (at [fit]) for a variant the scenario does not have.
scenario::FitSpec fit_configuration(const scenario::Scenario& s, const std::string& variant);

// The defaults overridden by the [fit] settings that are given.
FitOptions fit_options(const scenario::FitSpec& def);

// One evaluation of the objective, in the order evaluated.
struct TracePoint {
  int stage = 0;            // 1 global, 2 local
  double objective = 0.0;   // this evaluation (failure_penalty for a failed one)
  double best = 0.0;        // the best so far
  bool failed = false;
};

// One point of a profile: the parameter's value (SI) and the objective there, the other
// parameters re-optimised (or held, FitProfileMode::Fixed).
struct ProfilePoint {
  double value = 0.0;
  double objective = 0.0;
};

// Why the evidence does not determine a parameter (Profile::reasons).
enum class Undetermined {
  ReachesBound,  // the profile reaches a bound: the evidence limits the parameter on one side at most
  Wide,          // the profile spans more than undetermined_width of the bounds
  Flat,          // the best point is an artefact of a flat objective (FitOptions::flat_rise)
};
// "reaches_bound", "wide", "flat" (the JSON's words).
const char* undetermined_name(Undetermined u);

// How far one parameter can move with the objective still at most best + threshold.
struct Profile {
  double lower = 0.0;  // SI: the smallest value inside, and the largest
  double upper = 0.0;
  bool lower_at_bound = false;  // the scan reached the parameter's bound still inside
  bool upper_at_bound = false;
  int evaluations = 0;
  std::vector<ProfilePoint> points;  // every value scanned, with the best point, by value
  // The objective's rise above the best half-way from the best point to each edge (interpolated
  // between scanned points); NaN on a side where the best point is the edge.
  double rise_lower = 0.0;
  double rise_upper = 0.0;
  bool determined = false;           // reasons is empty
  std::vector<Undetermined> reasons;
};

// Whether the best point reproduces the evidence at all: its residuals against the limits of
// FitOptions (inconsistent_residual, inconsistent_probability).
struct FitQuality {
  bool consistent = true;
  int residuals = 0;
  double objective = 0.0;
  double objective_limit = 0.0;   // the χ² quantile for `residuals` degrees of freedom
  double max_abs_residual = 0.0;  // the largest |scaled residual|
  std::string worst;              // its target and component, e.g. "chevy.rest.rotation"
  std::string reason;             // empty when consistent
};


struct FitResult {
  std::vector<double> x_best;   // SI, in the order of problem.parameters
  Evaluation best;              // the targets' residuals at x_best
  std::vector<double> x_global; // the global stage's best point
  double objective_global = 0.0;
  int evaluations = 0;          // of both stages
  int failed_evaluations = 0;   // penalised evaluations of both stages
  std::vector<std::string> failure_examples;  // the first distinct failure messages (at most 5)
  double wall_s = 0.0;          // both stages
  std::string global_status;    // NLopt's result code (or the exception it threw)
  std::string local_status;
  // Empty, or the first stage whose NLopt run failed (a negative result code, or an exception
  // while setting it up or optimising) with NLopt's own message. The best point evaluated until
  // then is still in x_best; the CLI reports it and exits 1.
  std::string solver_failure;
  bool time_budget_hit = false;
  std::vector<TracePoint> trace;
  std::vector<Profile> profiles;  // one per parameter, empty with FitProfileMode::None
  FitQuality quality;             // of x_best (consistent when no evaluation succeeded: see best.ok)
  int profile_evaluations = 0;
  int profile_failed_evaluations = 0;
  double profile_wall_s = 0.0;
  std::uint64_t seed = 0;
  FitOptions options;
};

// Runs both stages and the profiles. Never throws for a failed evaluation (it is penalised and
// counted) or for NLopt's own failures (caught: the best point evaluated so far is kept and the
// status says what happened).
// Progress of a running fit, for a user watching: the stage ("global", "local", "profiles"), the
// work done in it and its budget (evaluations; for the profiles, parameters).
using FitProgress = std::function<void(const char* stage, int done, int budget)>;

FitResult run_fit(const FitProblem& problem, const FitOptions& options, const FitProgress& progress = {});

}  // namespace crashfit::optimizer

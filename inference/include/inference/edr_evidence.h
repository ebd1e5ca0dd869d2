#pragma once
// An EDR's Δv corrected to the CG as evidence of the simulated event (issue 15): the edr_dv target
// (scenario/fit.h) compares the simulated Δv of the vehicle's CG with the EDR's reading
// corrected by eqs. (61)-(105) with the scenario's best values. When the target gives no
// tolerance, each component's σ is the spread of that EDR's corrected Δv in the Monte Carlo of
// the correction (uncertainty/monte_carlo.h, as `crashfit mc` runs it with its default corridor):
// the uncertain inputs of [uncertainty] (centroid, inertia, masses, heading, EDR position) and the
// EDR's accuracy corridor. This joins the paper's two halves: the corrected Δv and the event.
#include <cstdint>
#include <string>
#include <vector>

#include "optimizer/fit_problem.h"
#include "scenario/scenario.h"

namespace crashfit::inference {

// The spread of one EDR's corrected Δv at the CG, from the Monte Carlo.
struct EdrSpread {
  std::string vehicle;
  std::string edr;
  double sigma_x_mps = 0.0;  // half-width of the central 68.3 % interval of Δv_x, vehicle frame
  double sigma_y_mps = 0.0;
  std::uint64_t trials_ok = 0;
  std::uint64_t trials_failed = 0;
  std::string corridor;  // the corridor model of the run the spread is from
};

// The Monte Carlo's trials: the scenario's [uncertainty] trials, else uncertainty::mc_defaults().
// The corridor: [uncertainty.corridor], else the paper's (the accuracy of the EDRs is part of σ).
// Sets Target::edr_tolerance_B_mps of every edr_dv target with tolerance_from_monte_carlo and
// returns the spreads it used. Throws InputError (naming the target) when the scenario has no
// [uncertainty] to run, or when the spread of an EDR is zero (nothing uncertain: give a tolerance).
std::vector<EdrSpread> fill_edr_tolerances(optimizer::FitProblem& problem, unsigned threads = 0);

}  // namespace crashfit::inference

#pragma once
// Output of `crashfit posterior` (inference/event_posterior.h): every parameter and derived
// quantity with its posterior mean, median and 95 %/90 % intervals beside its prior's 95 %
// interval, so the reader sees what the evidence determined; R̂ and the ESS of each; the posterior
// predictive of every target; the probabilities of the statements asked about; the sampler's
// counts. As a table in display units, and as SI JSON (the keys of issue 15).
#include <nlohmann/json.hpp>
#include <string>

#include "inference/event_posterior.h"
#include "optimizer/fit_problem.h"
#include "units/units.h"

namespace crashfit::report {

// The unit a posterior quantity is shown in: a parameter's as the fit shows it (parameter_unit),
// a derived quantity's the display unit of its dimension (degrees for angles).
std::string posterior_unit(const optimizer::FitProblem& p, std::size_t quantity, units::DisplaySystem sys);
// A value SI -> that unit.
double posterior_display(const optimizer::FitProblem& p, std::size_t quantity, units::DisplaySystem sys, double si);

std::string posterior_table(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys,
                            const std::string& version);

nlohmann::json posterior_json(const optimizer::FitProblem& p, const inference::EventPosterior& r, const std::string& version);

}  // namespace crashfit::report

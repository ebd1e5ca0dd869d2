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
#include "report/table.h"
#include "units/units.h"

namespace crashfit::report {

// The unit a posterior quantity is shown in: a parameter's as the fit shows it (parameter_unit),
// a derived quantity's the display unit of its dimension (degrees for angles).
std::string posterior_unit(const optimizer::FitProblem& p, std::size_t quantity, units::DisplaySystem sys);
// A value SI -> that unit.
double posterior_display(const optimizer::FitProblem& p, std::size_t quantity, units::DisplaySystem sys, double si);

// The quantities' table (parameters, then the derived quantities) and the predictive's, in
// display units: shared by the terminal table and the case report.
Table posterior_quantity_table(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys);
Table posterior_predictive_table(const inference::EventPosterior& r, units::DisplaySystem sys);
// One line per --probability statement: "P(buick.speed > 30 mph) = 0.3430 +- 0.0816 (MCSE)".
std::vector<std::string> probability_lines(const inference::EventPosterior& r);
// How the run went, in one sentence (sampler, ensembles, walkers, steps, evaluations, failures).
std::string sampler_line(const inference::EventPosterior& r);

// The pictures (report/src/posterior_plots.h) in display units: the corner plot of the parameters,
// with each parameter's prior 95 % interval and, for a speed parameter, the documented impact
// speed ([[evidence.impact_speed]]) as its reference line; and the trace of every parameter.
std::string posterior_corner_svg(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys);
std::string posterior_trace_svg(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys);

std::string posterior_table(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys,
                            const std::string& version);

nlohmann::json posterior_json(const optimizer::FitProblem& p, const inference::EventPosterior& r, const std::string& version);

}  // namespace crashfit::report

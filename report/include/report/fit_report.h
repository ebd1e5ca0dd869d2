#pragma once
// Output of `crashfit fit`: the best parameters with their profiles, each target's residuals and
// its share of the objective, the evaluations and wall time, the convergence trace as SVG, and the
// cross-check of the fitted Δv and Δω against each EDR corrected to the CG (edr::correct_scenario,
// the paper's eqs. 61-84) and against the laboratory instruments.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "optimizer/fit.h"
#include "scenario/scenario.h"
#include "sim/event.h"
#include "units/units.h"

namespace crashfit::report {

using Vec2 = Eigen::Vector2d;

// One row of the cross-check: a measurement of a vehicle's Δv (and Δω) beside the fitted one.
struct CrossCheckRow {
  std::string vehicle;
  std::string source;  // "EDR A", "accelerometer cg-global", "yaw rate"
  std::string edr;     // the EDR's id; empty for the laboratory instruments
  Vec2 dv_fit_B_mps = Vec2::Zero();  // the fitted impact's Δv at the CG, vehicle frame at impact
  std::optional<Vec2> dv_measured_B_mps;  // the EDR corrected to the CG, or the accelerometer
  double domega_fit_radps = 0.0;
  std::optional<double> domega_measured_radps;  // the EDR's eq. (67), or the rate gyro's peak
  std::string note;  // e.g. the accelerometer's frame, a near-singular correction
};

// The cross-check on the fitted scenario: every EDR of the impact's vehicles corrected to the CG
// with the fitted geometry (impulse centroid, restitution, relative heading), each accelerometer
// (as recorded, in its own frame) and each rate gyro's peak. An EDR whose correction is singular is
// listed without a corrected Δv.
std::vector<CrossCheckRow> fit_cross_check(const scenario::Scenario& fitted, const sim::EventResult& e);

// Whether the evidence determines parameter i, in words: "yes", or "no: " and the reasons (the
// profile reaches the lower bound; spans 87 % of the bounds; the objective is flat around the
// best point, so the best value is arbitrary within the interval). "no profile" without one.
std::string determination_text(const optimizer::FitResult& r, std::size_t i);

// The targets the fit used, one line each: name, kind and source ("chevy.rest: rest (hand
// measurements ...)").
std::vector<std::string> target_lines(const optimizer::FitProblem& p);

// Whether the Δv cross-check is independent of the targets (optimizer::cross_check_independence),
// as a sentence for the reports.
std::string independence_text(const optimizer::FitProblem& p);

// The unit a parameter is shown in (inches for impact_offset in US units, centimetres in SI, as
// crush is measured; degrees for angles; else the display unit), and a value in it.
std::string parameter_unit(const optimizer::Parameter& q, units::DisplaySystem sys);
std::string parameter_value(const optimizer::Parameter& q, units::DisplaySystem sys, double si, int decimals);

// The caveat beside a cross-check of a best point that some parameter's evidence does not fix.
std::string best_point_caveat();

// The status of the fit in one word: "ok", "inconsistent" (the best point does not reproduce the
// evidence: FitQuality), "solver failure" or "failed" (no evaluation succeeded).
std::string fit_status(const optimizer::FitResult& r);

// The report table in display units: the configuration and its targets, then the profile
// interval of each parameter with whether the evidence determines it, then the best point, the
// residuals, the fit's quality and the cross-check.
std::string fit_table(const optimizer::FitProblem& p, const optimizer::FitResult& r, const std::vector<CrossCheckRow>& cross,
                      units::DisplaySystem display, const std::string& version);

// SI JSON: status, configuration (variant, description, targets with their sources, whether the
// cross-check is independent), parameters (name -> value), profiles (interval, at_bound flags,
// determined and the reasons when not, the scanned points), quality, targets (name, residual,
// tolerance, ...), objective, objective_by_target, evaluations, failed_evaluations, wall_s,
// cross_check (edr, dv_fit_mps, dv_edr_mps, diff_mps, ...), the algorithm settings and the
// provenance.
nlohmann::json fit_json(const optimizer::FitProblem& p, const optimizer::FitResult& r, const std::vector<CrossCheckRow>& cross,
                        const std::string& version);

// The convergence trace: the objective of every evaluation and the best so far against the
// evaluation number, on a log scale, with the stage boundary marked and failed evaluations shown
// at the penalty.
std::string fit_trace_svg(const optimizer::FitResult& r);

// The profiles as small multiples, one panel per parameter over its bounds: the objective above
// the best at each scanned value (clipped at 3 × the threshold), the threshold, the interval
// shaded, the best point, and whether the evidence determines the parameter.
std::string fit_profiles_svg(const optimizer::FitProblem& p, const optimizer::FitResult& r, units::DisplaySystem sys);

}  // namespace crashfit::report

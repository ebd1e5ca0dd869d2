#pragma once
// The fit as a function of its free parameters: a parameter vector applied to a copy of the
// scenario (each kind of parameter sets one field, scenario/fit.h), the event simulated
// (sim::simulate_event) and the targets' residuals, each scaled by its tolerance. The objective
// is the sum of the squared scaled residuals, so a target met to within its tolerance contributes
// at most 1, and objective <= best + 1 is the region a profile scans (optimizer/fit.h).
//
// An evaluation never throws for what a parameter combination does to the simulation: an impact
// the impulse model refuses, a trajectory the integrator cannot finish, an InputError from an
// impossible combination are a failed evaluation with a message, which the fit penalises and
// counts. Bad fit input (unknown vehicles, wheels or crush labels, bounds that do not contain the
// initial value, a target without a tolerance, no free parameters) is an InputError from
// make_fit_problem(), before anything runs.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "scenario/fit.h"
#include "scenario/scenario.h"
#include "sim/event.h"
#include "units/units.h"

namespace crashfit::optimizer {

using Vec2 = Eigen::Vector2d;

// A free parameter, checked against its scenario.
struct Parameter {
  scenario::FitParameterSpec def;
  std::string name;            // e.g. "buick.speed", "chevy.rear_right.brake", "impact.restitution"
  units::Dimension dimension;  // for display
  int vehicle_index = -1;      // into Scenario::vehicles (Speed, Heading, Brake, Steer)
  int motion = 0;              // Speed, Heading: 1 or 2, the impact.motion_k the vehicle has
  Vec2 offset_dir_1 = Vec2::Zero();  // ImpactOffset: unit direction of the shift, vehicle 1's frame
};

// A target, checked against its scenario.
struct Target {
  scenario::FitTargetSpec def;
  std::string name;     // e.g. "chevy.rest", "chevy.impact_point"
  int role = 0;         // 1 or 2: the target's vehicle is impact.vehicle_1 or impact.vehicle_2
  int rest_index = -1;  // Rest: the vehicle's first documented rest, index into base.evidence.rests
  Vec2 crush_point_B_m = Vec2::Zero();           // ImpactPoint: the crush point in the vehicle's frame
  // EdrDv: the EDR's reading corrected to the CG with the scenario's best values (eqs. 61-105,
  // edr::correct_scenario), vehicle frame, and the tolerance of each component: the target's
  // `tolerance`, or when it has none the Monte Carlo's spread of that EDR's corrected Δv, which
  // inference::fill_edr_tolerances() sets (NaN until then; run_fit refuses it unset).
  Vec2 edr_dv_B_mps = Vec2::Zero();
  Vec2 edr_tolerance_B_mps = Vec2::Constant(geom::kUnset);
  bool tolerance_from_monte_carlo = false;
};

struct FitProblem {
  scenario::Scenario base;  // the scenario with its impulse centroids resolved
  std::vector<Parameter> parameters;
  std::vector<Target> targets;
  std::string variant;      // empty for the [fit] section as written, else the variant's name
  std::string description;  // the configuration's description ([fit] or the variant's), may be empty
  // The event of `base`, validated once (sim::make_event_model), as an evaluation runs it: the
  // paths are recorded only when a target needs them (path_point). An evaluation also runs only
  // the trajectories to rest that a target reads (rest, path_point, a bound on the time to rest or
  // the path length), and looks for no secondary contacts (no target reads them). It points into `base`, so a copy or
  // a move of the problem builds it again for its own base.
  sim::EventModel model;

  FitProblem() = default;
  FitProblem(const FitProblem& o);
  FitProblem(FitProblem&& o) noexcept(false);
  FitProblem& operator=(const FitProblem& o);
  FitProblem& operator=(FitProblem&& o) noexcept(false);
  ~FitProblem() = default;
};

// Checks the fit against the scenario and resolves what it refers to. Throws InputError (at the
// location of the offending [[fit.parameters]] or [[fit.targets]] entry, or of [fit]) for: no
// free parameters; a parameter that is not finite or whose bounds do not satisfy lower < upper
// and lower <= initial <= upper; a parameter given twice; an unknown vehicle, a vehicle outside
// the impact, a missing wheel, a missing [impact.motion_k] or [road]; an impact_offset without a
// crush profile to give its direction; no targets; a target without its tolerance (or with one
// that is not > 0), an unknown crush label, a rest target for a vehicle without a documented rest,
// a bound target without limits.
FitProblem make_fit_problem(const scenario::Scenario& s, const scenario::FitSpec& fit);

// The scenario with the parameter values x (SI, in the order of problem.parameters) applied:
//   Speed: v_W = x·(cos ψ, sin ψ) of the vehicle's motion (along its heading, no sideslip);
//   Heading: ψ = x, and the velocity turned with it (its speed kept); impact.heading_2_in_1 is set
//     to ψ2 − ψ1, so the EDR correction of the fitted scenario sees the same geometry;
//   ImpactOffset: r_1P = r_1P(scenario) + x·offset_dir_1; vehicle 2, when the scenario places it
//     by its centroid, follows;
//   ContactAngle: impact.normal = x; Restitution: impact.restitution = x; Friction:
//     impact.friction = x; RoadFriction: road.friction = x;
//   Brake: the wheel braked with fraction x (mode braked; its steer and drag kept);
//   Steer: the wheel's steer = x (its mode kept).
// Precondition: x.size() == problem.parameters.size().
scenario::Scenario apply_parameters(const FitProblem& problem, const std::vector<double>& x);

// The parameter values x (SI, in the order of problem.parameters) set on `model`, a copy of
// problem.model: every field a parameter sets is first taken from problem.model again, then each
// parameter sets it as apply_parameters() sets the scenario's (a test checks that the two give the
// same event bit for bit). No allocation.
void set_parameters(const FitProblem& problem, const double* x, sim::EventModel& model);

// One scaled residual: (simulated − documented)/tolerance, or for a bound the distance outside
// its limits over the tolerance (0 inside).
struct Residual {
  std::string name;  // e.g. "displacement", "rotation", "distance"
  double simulated = 0.0;   // SI
  double documented = 0.0;  // SI (a bound: the nearer limit)
  double tolerance = 0.0;   // SI
  double scaled = 0.0;      // dimensionless
  units::Dimension dimension = units::Dimension::Length;
  // The likelihood's standard deviation (the target's sigma keys, else the tolerance), SI: the
  // posterior's log likelihood is −½ Σ (scaled·tolerance/sigma)² (inference/event_posterior.h).
  double sigma = 0.0;
};

struct TargetEvaluation {
  std::string name;
  std::vector<Residual> residuals;
  double objective = 0.0;  // Σ scaled²
  double chi_square = 0.0; // Σ ((simulated − documented)/sigma)²
};

struct Evaluation {
  bool ok = false;
  std::string failure;  // why the simulation failed, when !ok
  double objective = 0.0;  // Σ over targets; meaningful only when ok
  double chi_square = 0.0; // Σ over targets of the σ-scaled squares: −2 log likelihood + const
  std::vector<TargetEvaluation> targets;
};

// Whether every target has its tolerances: false while an edr_dv target waits for the Monte
// Carlo's spread (Target::tolerance_from_monte_carlo).
bool tolerances_known(const FitProblem& problem);

// Simulates the event with x applied and evaluates every target. Never throws for a simulation
// failure or an InputError of the simulated scenario (both are !ok with the message). Without
// `scenario_out` and `event` it runs problem.model on a workspace of its own. With them it runs the
// fitted scenario (apply_parameters) as `crashfit simulate` does, paths and secondary contacts
// included, for the reports: `event` receives the simulated event (valid when ok; it points into
// `scenario_out`, which must then be given too and outlive it). The objective is the same.
Evaluation evaluate(const FitProblem& problem, const std::vector<double>& x, scenario::Scenario* scenario_out = nullptr,
                    sim::EventResult* event = nullptr);

// The residuals of the targets on a simulated event (the part of evaluate() after the simulation).
// The second form writes into `out`, reusing its storage.
Evaluation evaluate_targets(const FitProblem& problem, const sim::EventResult& e);
void evaluate_targets(const FitProblem& problem, const sim::EventResult& e, Evaluation& out);

// Per-thread scratch of an evaluation: a copy of problem.model whose parameter fields each
// evaluation sets, and the event and the evaluation it writes in place. After the first
// evaluation on a workspace, an evaluation that does not fail allocates nothing (without path
// targets; a path is a vector of samples).
struct Workspace {
  sim::EventModel model;
  sim::EventResult event;
  Evaluation evaluation;
};
Workspace make_workspace(const FitProblem& problem);

// evaluate() on a workspace: x has problem.parameters.size() values; the result is ws.evaluation.
// The same Evaluation as evaluate(problem, x) bit for bit.
const Evaluation& evaluate(const FitProblem& problem, const double* x, Workspace& ws);

// The initial values of the parameters, SI.
std::vector<double> initial_values(const FitProblem& problem);

// Whether the cross-check of the fitted Δv against the EDRs corrected to the CG is independent of
// the fit's targets. It is not when a target measures the impact itself: a Δv target (or a bound
// on |Δv|) directly, and a Δω target (or a bound on Δω) through eq. (67), Δω = (r_P × Δv)/k²: with
// the impact point held at its crush point and the contact plane given, the moment of the impulse
// fixes the impulse (m·Δv) and so both vehicles' Δv (m1·Δv1 = −m2·Δv2). Rest poses, path points
// and the impact point are evidence of the motion and the damage, not of Δv.
struct CrossCheckIndependence {
  bool independent = true;
  std::vector<std::string> targets;  // the names of the targets that make it dependent
};
CrossCheckIndependence cross_check_independence(const FitProblem& problem);

}  // namespace crashfit::optimizer

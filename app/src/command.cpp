#include "command.h"

#include "inference/edr_evidence.h"

#include <unistd.h>

#include <fstream>
#include <iostream>

#include "app/cli.h"
#include "sim/event.h"
#include "units/input_error.h"
#include "vehicle/validation.h"

namespace crashfit::app {

scenario::Scenario load_scenario(const std::string& path, std::ostream& err, const std::string& vehicles) {
  scenario::Scenario s = scenario::load_scenario_file(path, vehicles);
  vehicle::validate_scenario(s);
  for (const auto& w : s.warnings) err << "crashfit: warning: " << format_location(w.where) << w.message << "\n";
  return s;
}

int report_impact_refusal(const scenario::Scenario& s, const sim::ImpactStage& st, units::DisplaySystem display,
                          std::ostream& err, const std::string& context) {
  const std::string at = "crashfit: error: " + format_location(s.impact->where) + context;
  const std::string V = std::string(units::display_unit(units::Dimension::Speed, display));
  switch (st.result.status) {
    case sim::ImpactStatus::Ok:
      return kExitOk;
    // The configuration the file describes cannot collide this way: bad input.
    case sim::ImpactStatus::NotClosing:
      err << at << "the vehicles are not closing at the impact point (normal closing speed "
          << units::format_quantity(st.result.closing_n_mps, V) << "): check the motions, impact.normal and the centroids\n";
      return kExitBadInput;
    case sim::ImpactStatus::TensileImpulse:
      err << at << "the impulse model gives a tensile (pulling) normal impulse: check impact.normal and the centroids\n";
      return kExitBadInput;
    case sim::ImpactStatus::EnergyGain:
      err << at
          << "this impulse would create kinetic energy (a given impulse ratio of the wrong sign or size, or a large "
             "restitution in an eccentric impact): check impact.impulse_ratio, impact.restitution\n";
      return kExitBadInput;
    case sim::ImpactStatus::NonFiniteInput:
    case sim::ImpactStatus::InvalidInput:
      err << at << "the impact's inputs are invalid (" << sim::status_name(st.result.status) << ")\n";
      return kExitBadInput;
    case sim::ImpactStatus::SingularK:
    case sim::ImpactStatus::Overflow:
      break;
  }
  err << "crashfit: computation failed: " << sim::status_name(st.result.status) << "\n";
  return kExitComputation;
}

int report_failed_fit(const optimizer::FitProblem& problem, const optimizer::FitResult& r, units::DisplaySystem display,
                      std::ostream& err) {
  const std::string none = "no parameter values within the bounds of [[fit.parameters]] give an event (" +
                           std::to_string(r.failed_evaluations) + " of " + std::to_string(r.evaluations) +
                           " evaluations failed); at the best point: ";
  scenario::Scenario at_best;
  sim::EventResult e;
  try {
    at_best = optimizer::apply_parameters(problem, r.x_best);
    e = sim::simulate_event(at_best);
  } catch (const InputError& x) {
    throw InputError(x.where(), none + x.message());
  }
  if (e.impact.result.status != sim::ImpactStatus::Ok) return report_impact_refusal(at_best, e.impact, display, err, none);
  err << "crashfit: computation failed: no evaluation of the fit succeeded: " << r.best.failure << "\n";
  return kExitComputation;
}

int report_trajectory_failures(const sim::EventResult& e, std::ostream& err) {
  int code = kExitOk;
  for (const auto& run : e.vehicles) {
    if (run.trajectory.status == sim::TrajectoryStatus::SolverFailure || run.trajectory.status == sim::TrajectoryStatus::InvalidInput) {
      err << "crashfit: computation failed: " << run.vehicle->id << "'s trajectory: " << sim::status_name(run.trajectory.status)
          << (run.trajectory.cvode_flag_name.empty() ? "" : " (" + run.trajectory.cvode_flag_name + ")") << ": "
          << run.trajectory.message << "\n";
      code = kExitComputation;
    }
  }
  return code;
}

int report_fit_quality(const optimizer::FitResult& r, std::ostream& err) {
  if (!r.solver_failure.empty()) {
    err << "crashfit: computation failed: " << r.solver_failure << "\n";
    return kExitComputation;
  }
  if (!r.quality.consistent) {
    err << "crashfit: computation failed: the fit does not reproduce the evidence: " << r.quality.reason << "\n";
    return kExitComputation;
  }
  return kExitOk;
}

units::DisplaySystem display_system(const scenario::Scenario& s, const std::string& flag) {
  if (flag.empty()) return s.display;
  return flag == "si" ? units::DisplaySystem::SI : units::DisplaySystem::US;
}

void add_units_option(CLI::App& cmd, std::string& units) {
  cmd.add_option("--units", units, "Display units (default: the scenario's)")->check(CLI::IsMember({"us", "si"}));
}

void add_json_flag(CLI::App& cmd, bool& json, const std::string& instead_of) {
  cmd.add_flag("--json", json, "Write SI JSON instead of " + instead_of);
}

void add_units_and_vehicles_options(CLI::App& cmd, ScenarioOptions& o) {
  add_units_option(cmd, o.units);
  add_vehicles_option(cmd, o.vehicles);
}

void add_vehicles_option(CLI::App& cmd, std::string& vehicles) {
  cmd.add_option("--vehicles", vehicles,
                 "Spec table (CSV with the columns of data/nhtsa-inertia.csv) for the scenario's spec keys, in place of "
                 "[scenario] vehicles and the bundled NHTSA table");
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw InputError({path.string(), 0, ""}, "cannot write the output file (check --out)");
}

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError({dir, 0, ""}, "cannot create the output directory (--out): " + ec.message());
}

bool shows_progress(const std::ostream& err) { return &err == &std::cerr && isatty(STDERR_FILENO) != 0; }

void print_edr_spreads(const std::vector<inference::EdrSpread>& spreads, units::DisplaySystem display, std::ostream& err) {
  for (const inference::EdrSpread& e : spreads) {
    err << "crashfit: EDR " << e.edr << " of " << e.vehicle << ": sigma of the corrected dv from the Monte Carlo ("
        << e.trials_ok << " trials, corridor " << e.corridor << "): "
        << units::format_quantity(e.sigma_x_mps, units::Dimension::Speed, display) << " along x, "
        << units::format_quantity(e.sigma_y_mps, units::Dimension::Speed, display) << " along y\n";
  }
}

optimizer::FitProblem fit_problem_for(const scenario::Scenario& s, const std::string& variant, units::DisplaySystem display,
                                      std::ostream& err, unsigned threads) {
  optimizer::FitProblem problem = optimizer::make_fit_problem(s, optimizer::fit_configuration(s, variant));
  print_edr_spreads(inference::fill_edr_tolerances(problem, threads), display, err);
  return problem;
}

}  // namespace crashfit::app

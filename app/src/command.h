#pragma once
// The subcommands of the CLI. Each lives in its own file (app/<name>_command.cpp) and registers
// itself on the parent CLI11 app; run_cli() runs the one that was parsed and maps the error tiers
// to exit codes (InputError -> 2, ComputationError -> 1).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "inference/edr_evidence.h"
#include "optimizer/fit.h"
#include "scenario/scenario.h"
#include "sim/event.h"
#include "sim/impact_stage.h"
#include "uncertainty/cuts.h"
#include "units/units.h"

namespace crashfit::app {

// What every scenario subcommand takes: the scenario file, --units, --vehicles, --out and --json
// (a command that has no --out or --json leaves them unset). Each command's options add to it.
struct ScenarioOptions {
  std::string scenario;
  std::string units;
  std::string vehicles;  // --vehicles: the spec table for `spec` keys
  std::string out_dir;
  bool json = false;
};

struct Command {
  CLI::App* cli = nullptr;
  std::function<int(std::ostream& out, std::ostream& err)> run;  // the exit code
};

// A scenario file loaded, validated and made ready for every stage (vehicle::validate_scenario:
// the physical checks, the impulse centroids from crush profiles resolved); its warnings are
// printed on `err` as "crashfit: warning: FILE:LINE: KEY: ..."; `vehicles` (--vehicles) is the spec
// table that its `spec` keys name, when not empty.
scenario::Scenario load_scenario(const std::string& path, std::ostream& err, const std::string& vehicles = {});

// An impact the impulse model refused (st.result.status other than Ok), on `err`, and its exit
// code. What the input makes impossible (not closing, a tensile impulse, an energy gain, invalid
// inputs) is bad input, 2, from every command that runs the impact (impact, simulate, report, fit);
// a numerical failure (singular K, overflow) is 1. Speeds in `display` units; `context` goes
// before the reason.
int report_impact_refusal(const scenario::Scenario& s, const sim::ImpactStage& st, units::DisplaySystem display,
                          std::ostream& err, const std::string& context = "");

// After a fit none of whose evaluations succeeded (!r.best.ok): its best point run once more, so
// that the failure is reported in the tier of its cause, as for the file's own values. An
// InputError of the fitted scenario is rethrown (exit 2), an impact refusal goes through
// report_impact_refusal, and anything else is a failed computation (1). A single evaluation that
// fails inside a fit is not an exit: it is penalised and counted (optimizer/fit.h).
int report_failed_fit(const optimizer::FitProblem& problem, const optimizer::FitResult& r, units::DisplaySystem display,
                      std::ostream& err);

// The trajectories that failed as computations (a solver failure, an invalid input), each on `err`;
// 1 when there is one, else 0. A trajectory that stops short of rest is shown, not a failure.
int report_trajectory_failures(const sim::EventResult& e, std::ostream& err);

// The exit code of a fit with a successful best point: a solver failure, or a fit that does not
// reproduce the evidence (r.quality.consistent false), is a failed computation (1) named on `err`;
// else 0. (A fit none of whose evaluations succeeded goes through report_failed_fit.)
int report_fit_quality(const optimizer::FitResult& r, std::ostream& err);

// Names on `err` each σ of an EDR's corrected Δv that the Monte Carlo gave an edr_dv target.
void print_edr_spreads(const std::vector<inference::EdrSpread>& spreads, units::DisplaySystem display, std::ostream& err);

// The fit problem of a scenario's [fit] (or its variant), checked, with the Monte Carlo's σ of
// every edr_dv target that gives no tolerance (inference/edr_evidence.h); each such σ is named on
// `err` (print_edr_spreads). Shared by fit and posterior; the report runs it in report::run_case.
optimizer::FitProblem fit_problem_for(const scenario::Scenario& s, const std::string& variant, units::DisplaySystem display,
                                      std::ostream& err, unsigned threads = 0);

// The display units: the --units flag ("us"/"si") when given, else the scenario's.
units::DisplaySystem display_system(const scenario::Scenario& s, const std::string& flag);

// Adds the --units option with its check.
void add_units_option(CLI::App& cmd, std::string& units);

// Adds the --json flag: SI JSON on stdout instead of `instead_of` (the command's table or tables).
void add_json_flag(CLI::App& cmd, bool& json, const std::string& instead_of = "the table");

// Adds --units and then --vehicles (add_units_option, add_vehicles_option).
void add_units_and_vehicles_options(CLI::App& cmd, ScenarioOptions& o);

// Adds the --vehicles option: a spec table (CSV, the columns of data/nhtsa-inertia.csv) for the
// scenario's `spec` keys, in place of [scenario] vehicles and the bundled NHTSA table.
void add_vehicles_option(CLI::App& cmd, std::string& vehicles);

// Writes a text file; InputError naming the path when it cannot.
void write_file(const std::filesystem::path& path, const std::string& text);

// Creates the output directory of --out; InputError when it cannot.
void make_output_dir(const std::string& dir);

// Whether long work should show progress on `err`: only when it is the process's stderr and that
// is a terminal (never in a pipe, a log or the in-process tests).
bool shows_progress(const std::ostream& err);

Command add_correct_command(CLI::App& parent);
Command add_impact_command(CLI::App& parent);
Command add_simulate_command(CLI::App& parent);
Command add_mc_command(CLI::App& parent);     // mc and merge: app/src/mc_command.cpp
Command add_merge_command(CLI::App& parent);
Command add_map_command(CLI::App& parent);
Command add_pulse_command(CLI::App& parent);
Command add_report_command(CLI::App& parent);
Command add_fit_command(CLI::App& parent);  // the case report: app/src/report_command.cpp
Command add_cuts_command(CLI::App& parent);  // app/src/cuts_command.cpp
Command add_vehicles_command(CLI::App& parent);  // app/src/vehicles_command.cpp
Command add_posterior_command(CLI::App& parent);  // app/src/posterior_command.cpp

// The cuts' configuration: --samples when given (> 0), else [uncertainty.cuts] samples, else
// uncertainty::cuts_defaults().samples (app/src/cuts_command.cpp; `mc --cuts` uses it too).
uncertainty::CutsConfig cuts_config(const scenario::Scenario& s, std::uint64_t samples_flag, unsigned threads);

}  // namespace crashfit::app

// crashfit fit SCENARIO [--variant NAME] [--threads T] [--units us|si] [--json] [--out DIR]
#include <memory>
#include <string_view>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "optimizer/fit.h"
#include "report/fit_report.h"
#include "report/plan_view.h"

namespace crashfit::app {

namespace {

struct FitCommandOptions : ScenarioOptions {
  std::string variant;
  unsigned threads = 0;
};

int run_fit_command(const FitCommandOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  const scenario::FitSpec def = optimizer::fit_configuration(s, o.variant);
  const optimizer::FitProblem problem = fit_problem_for(s, o.variant, display_system(s, o.units), err);
  optimizer::FitProgress progress;
  if (shows_progress(err)) {
    progress = [&err](const char* stage, int done, int budget) {
      const bool profiles = std::string_view(stage) == "profiles";
      err << "\rcrashfit fit: " << (profiles ? "profiles, parameter " : std::string(stage) + " search, ") << done << " of "
          << budget << (profiles ? "" : " evaluations") << "   " << std::flush;
    };
  }
  optimizer::FitOptions options = optimizer::fit_options(def);
  options.threads = o.threads;
  const optimizer::FitResult r = optimizer::run_fit(problem, options, progress);
  if (progress) err << "\r\033[K" << std::flush;  // the progress line gives way to the results

  // The fitted event, simulated once more for the cross-check and the plan view.
  scenario::Scenario fitted;
  sim::EventResult event;
  const optimizer::Evaluation best = optimizer::evaluate(problem, r.x_best, &fitted, &event);
  const std::vector<report::CrossCheckRow> cross = best.ok ? report::fit_cross_check(fitted, event) : std::vector<report::CrossCheckRow>{};
  const units::DisplaySystem display = display_system(s, o.units);
  if (o.json) {
    out << report::fit_json(problem, r, cross, kVersion).dump(2) << "\n";
  } else {
    out << report::fit_table(problem, r, cross, display, kVersion);
  }
  if (!o.out_dir.empty()) {
    make_output_dir(o.out_dir);
    write_file(std::filesystem::path(o.out_dir) / "fit.svg", report::fit_trace_svg(r));
    if (best.ok) {
      write_file(std::filesystem::path(o.out_dir) / "plan.svg",
                 report::plan_view_svg(fitted, event, display, report::plan_view_defaults(),
                                       "the reconstruction (the fitted event, best point)"));
    }
    if (!o.json) out << "\nWrote " << o.out_dir << "/fit.svg" << (best.ok ? " and plan.svg (the fitted event)" : "") << "\n";
  }
  if (!best.ok) return report_failed_fit(problem, r, display, err);
  return report_fit_quality(r, err);
}

}  // namespace

Command add_fit_command(CLI::App& parent) {
  auto o = std::make_shared<FitCommandOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "fit", "Fit the event to the evidence ([fit]: free parameters, targets) with NLopt, and cross-check Δv with the EDRs");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML) with a [fit] section")->required();
  cmd->add_option("--variant", o->variant, "Run the [fit.variants.NAME] configuration: [fit] with its parameters and targets added");
  cmd->add_option("--threads", o->threads,
                  "Worker threads of the profiles (default: all cores); the result does not depend on it")
      ->check(CLI::Range(1u, 4096u));
  add_units_and_vehicles_options(*cmd, *o);
  cmd->add_option("--out", o->out_dir, "Write fit.svg (the convergence trace) and plan.svg (the fitted event) into this directory");
  add_json_flag(*cmd, o->json);
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_fit_command(*o, out, err); }};
}

}  // namespace crashfit::app

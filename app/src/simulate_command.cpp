// crashfit simulate SCENARIO [--units us|si] [--json] [--out DIR]
#include <memory>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "report/plan_view.h"
#include "report/simulate_report.h"
#include "sim/event.h"

namespace crashfit::app {

namespace {

struct SimulateOptions : ScenarioOptions {
  bool resolve_contacts = false;
};

int run_simulate(const SimulateOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  sim::EventDef def = sim::event_defaults();
  def.resolve_secondary_contacts = o.resolve_contacts;
  const sim::EventResult e = sim::simulate_event(s, def);
  const units::DisplaySystem display = display_system(s, o.units);
  if (o.json) {
    out << report::simulate_json(s, e, kVersion).dump(2) << "\n";
  } else {
    out << report::simulate_table(s, e, display);
  }
  if (!o.out_dir.empty() && e.vehicles.size() == 2) {
    make_output_dir(o.out_dir);
    for (const auto& run : e.vehicles) {
      write_file(std::filesystem::path(o.out_dir) / (run.vehicle->id + "_path.csv"), report::path_csv(run.trajectory));
    }
    write_file(std::filesystem::path(o.out_dir) / "plan.svg", report::plan_view_svg(s, e, display, report::plan_view_defaults()));
    if (!o.json) out << "\nWrote " << o.out_dir << "/plan.svg and one <vehicle>_path.csv per vehicle\n";
  }
  if (e.impact.result.status != sim::ImpactStatus::Ok) return report_impact_refusal(s, e.impact, display, err);
  return report_trajectory_failures(e, err);
}

}  // namespace

Command add_simulate_command(CLI::App& parent) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "simulate", "The impact, then both vehicles' trajectories to rest (CVODE), beside the documented rest positions");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  add_units_and_vehicles_options(*cmd, *o);
  cmd->add_option("--out", o->out_dir, "Write <vehicle>_path.csv and plan.svg into this directory");
  add_json_flag(*cmd, o->json);
  cmd->add_flag("--resolve-contacts", o->resolve_contacts,
                "Resolve secondary contacts with a second impulse and carry on (default: report the first one)");
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_simulate(*o, out, err); }};
}

}  // namespace crashfit::app

// crashfit impact SCENARIO [--units us|si] [--json]
#include <algorithm>
#include <memory>
#include <optional>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "edr/scenario_correction.h"
#include "report/impact_report.h"
#include "sim/impact_stage.h"

namespace crashfit::app {

namespace {

using ImpactOptions = ScenarioOptions;

int run_impact(const ImpactOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  const sim::ImpactStage st = sim::run_impact_stage(s, sim::impact_stage_defaults());
  // The paper's correction of the same scenario, for the cross-check, when it has EDRs.
  std::optional<edr::ScenarioCorrection> edrs;
  // The paper's correction is a two-vehicle model: an impact with a fixed object has no cross-check.
  const bool has_edrs = !s.impact->object && std::any_of(s.vehicles.begin(), s.vehicles.end(), [](const auto& v) { return !v.edrs.empty(); });
  if (has_edrs) edrs = edr::correct_scenario(s, std::nullopt, edr::correction_defaults());
  if (o.json) {
    out << report::impact_json(s, st, edrs, kVersion).dump(2) << "\n";
  } else {
    out << report::impact_table(s, st, edrs, display_system(s, o.units));
  }
  for (const auto& w : st.warnings) err << "crashfit: warning: " << w << "\n";
  return report_impact_refusal(s, st, display_system(s, o.units), err);
}

}  // namespace

Command add_impact_command(CLI::App& parent) {
  auto o = std::make_shared<ImpactOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "impact", "Post-impact state of both vehicles from the impulse-momentum model (Brach / Kudlich-Slibar)");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  add_units_and_vehicles_options(*cmd, *o);
  add_json_flag(*cmd, o->json);
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_impact(*o, out, err); }};
}

}  // namespace crashfit::app

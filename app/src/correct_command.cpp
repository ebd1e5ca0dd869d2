// crashfit correct SCENARIO [--edr ID] [--units us|si] [--json]
#include <memory>
#include <optional>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "edr/scenario_correction.h"
#include "report/correct_report.h"

namespace crashfit::app {

namespace {

struct CorrectOptions : ScenarioOptions {
  std::string edr;
};

int run_correct(const CorrectOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  const edr::CorrectionDef def = edr::correction_defaults();
  const edr::ScenarioCorrection c =
      edr::correct_scenario(s, o.edr.empty() ? std::nullopt : std::optional<std::string>(o.edr), def);
  if (o.json) {
    out << report::correct_json(s, c, def, kVersion).dump(2) << "\n";
  } else {
    out << report::correct_table(s, c, def, display_system(s, o.units));
  }
  // A singular R is bad input (an EDR position on the R0 line for this impulse centroid): every
  // other EDR has been reported above, and the exit code says the file needs attention.
  int code = kExitOk;
  for (const auto& e : c.edrs) {
    if (e.result.status == edr::CorrectionStatus::Singular) {
      err << "crashfit: error: " << format_location(e.edr->where) << "EDR \"" << e.edr->id
          << "\": R is singular (|R| = " << e.result.det_R << ", " << e.result.distance_to_r0_line_m
          << " m from the R0 line); move the EDR position or the impulse centroid\n";
      code = kExitBadInput;
    } else if (e.result.status == edr::CorrectionStatus::InvalidInput && code == kExitOk) {
      err << "crashfit: computation failed: EDR \"" << e.edr->id << "\": the correction's inputs are not finite\n";
      code = kExitComputation;
    }
  }
  return code;
}

}  // namespace

Command add_correct_command(CLI::App& parent) {
  auto o = std::make_shared<CorrectOptions>();
  CLI::App* cmd = parent.add_subcommand("correct", "Correct off-axis EDR Δv readings to the CG (the paper's eqs. 61-105)");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--edr", o->edr, "Correct only the EDR with this id");
  add_units_and_vehicles_options(*cmd, *o);
  add_json_flag(*cmd, o->json);
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_correct(*o, out, err); }};
}

}  // namespace crashfit::app

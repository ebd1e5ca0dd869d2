#include "app/cli.h"

#include <CLI/CLI.hpp>

#include "command.h"
#include "version.h"
#include "units/input_error.h"

namespace crashfit::app {

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"crashfit: open, reproducible vehicle collision reconstruction", "crashfit"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  const std::vector<Command> commands = {add_correct_command(app), add_impact_command(app), add_simulate_command(app),
                                         add_mc_command(app), add_merge_command(app), add_map_command(app), add_pulse_command(app),
                                         add_report_command(app), add_fit_command(app), add_cuts_command(app),
                                         add_vehicles_command(app), add_posterior_command(app)};

  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    for (const Command& c : commands) {
      if (c.cli->parsed()) return c.run(out, err);
    }
  } catch (const InputError& e) {
    err << "crashfit: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ComputationError& e) {
    err << "crashfit: computation failed: " << e.what() << "\n";
    return kExitComputation;
  }
  return kExitOk;
}

}  // namespace crashfit::app

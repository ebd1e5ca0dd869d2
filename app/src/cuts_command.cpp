// crashfit cuts SCENARIO [--samples N] [--threads T] [--json] [--units us|si]
#include <memory>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "report/cuts_report.h"
#include "uncertainty/cuts.h"

namespace crashfit::app {

namespace {

struct CutsOptions : ScenarioOptions {
  std::uint64_t samples = 0;  // 0: the scenario's, else cuts_defaults()
  unsigned threads = 0;
};

int run_cuts_command(const CutsOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  const uncertainty::CutsResult r = uncertainty::run_cuts(s, cuts_config(s, o.samples, o.threads));
  if (o.json) {
    out << report::cuts_json(r, kVersion).dump(2) << "\n";
  } else {
    out << report::cuts_table(r, display_system(s, o.units), kVersion);
  }
  if (r.failed() > 0) {
    err << "crashfit: warning: " << r.failed() << " of " << r.samples
        << " simulations did not reach rest; they are counted and left out\n";
  }
  if (!r.cut) {
    err << "crashfit: computation failed: no sample's rest lies within the tolerances of [uncertainty.cuts]\n";
    return kExitComputation;
  }
  return kExitOk;
}

}  // namespace

uncertainty::CutsConfig cuts_config(const scenario::Scenario& s, std::uint64_t samples_flag, unsigned threads) {
  uncertainty::CutsConfig cfg;
  cfg.samples = samples_flag > 0 ? samples_flag
                : (s.uncertainty && s.uncertainty->cuts && s.uncertainty->cuts->samples)
                    ? *s.uncertainty->cuts->samples
                    : uncertainty::cuts_defaults().samples;
  cfg.threads = threads;
  return cfg;
}

Command add_cuts_command(CLI::App& parent) {
  auto o = std::make_shared<CutsOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "cuts",
      "Selection cuts from post-impact simulation: sample post-impact states (eq. 67), simulate them to rest, keep "
      "those that match the documented rest, and bound |Δv1|, |Δω1| and |Δω2| (the paper's Figures 24-25)");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML) with [uncertainty.cuts]")->required();
  cmd->add_option("--samples", o->samples,
                  "Number of samples (default: [uncertainty.cuts] samples, else 10000; at most 1e7)")
      ->check(CLI::Range(std::uint64_t{1}, scenario::kMaxCutSamples));
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores); the result does not depend on it")
      ->check(CLI::Range(1u, 4096u));
  add_units_and_vehicles_options(*cmd, *o);
  add_json_flag(*cmd, o->json, "the tables");
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_cuts_command(*o, out, err); }};
}

}  // namespace crashfit::app

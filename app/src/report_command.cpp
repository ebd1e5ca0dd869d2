// crashfit report SCENARIO --out DIR [--units us|si] [--fit-variant NAME]
// The full reconstruction of a scenario (EDR correction, impact, trajectories to rest; when the
// scenario has them, the Monte Carlo of [uncertainty], the fit of [fit] and the EDR position maps)
// written as one self-contained page,
// DIR/report.html (report/html_report.h).
#include <algorithm>
#include <chrono>
#include <memory>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "geom/sha256.h"
#include "report/case_run.h"
#include "report/html_report.h"
#include "sim/event.h"

namespace crashfit::app {

namespace {

struct ReportOptions : ScenarioOptions {
  std::string fit_variant;
  long long posterior_draws = -1;  // -1: inference::posterior_defaults().draws; 0: no posterior
};

// A word as a POSIX shell reads it back: bare when it holds only characters the shell leaves
// alone, else in single quotes (a quote inside written as '\'').
std::string shell_word(const std::string& w) {
  const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("_-./=:+@%,").find(c) != std::string_view::npos;
  });
  if (plain) return w;
  std::string out = "'";
  for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_report(const ReportOptions& o, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  const units::DisplaySystem display = display_system(s, o.units);

  // On a terminal, each stage as it starts (the page takes seconds: the Monte Carlo and the fit).
  const bool progress = shows_progress(err);
  auto stage = [&](const std::string& what) { err << "\rcrashfit report: " << what << "                    " << std::flush; };

  report::CaseRunDef def = report::case_run_defaults();
  def.fit_variant = o.fit_variant;
  if (o.posterior_draws >= 0) def.posterior_draws = static_cast<std::uint64_t>(o.posterior_draws);
  def.crashfit_version = kVersion;
  report::CaseRun run = report::run_case(s, def, progress ? report::CaseProgress(stage) : report::CaseProgress());
  const report::CaseResults& c = run.results;
  print_edr_spreads(run.edr_spreads, display, err);
  if (c.posterior) {
    for (const std::string& w : c.posterior->warnings) err << "crashfit: warning: posterior: " << w << "\n";
  }
  const std::string& maps_skipped = run.maps_skipped;

  report::Provenance p;
  p.version = kVersion;
  p.scenario_sha256 = geom::sha256_hex(s.text);
  p.command_line = "crashfit report " + shell_word(o.scenario) + " --out " + shell_word(o.out_dir) +
                   (o.units.empty() ? "" : " --units " + o.units) +
                   (o.fit_variant.empty() ? "" : " --fit-variant " + shell_word(o.fit_variant)) +
                   (o.posterior_draws >= 0 ? " --posterior-draws " + std::to_string(o.posterior_draws) : "");
  p.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (progress) err << "\r\033[K" << std::flush;  // the progress line gives way to the results
  make_output_dir(o.out_dir);
  const std::filesystem::path page = std::filesystem::path(o.out_dir) / "report.html";
  write_file(page, report::html_report(c, p, display, report::html_report_defaults()));
  out << "Wrote " << page.string() << "\n";

  if (!maps_skipped.empty()) err << "crashfit: note: the EDR position maps are left out: " << maps_skipped << "\n";
  // The page shows every failure; the exit code says it too, as `crashfit simulate` does.
  for (const auto& w : c.event.impact.warnings) err << "crashfit: warning: " << w << "\n";
  if (c.event.impact.result.status != sim::ImpactStatus::Ok) return report_impact_refusal(s, c.event.impact, display, err);
  int code = report_trajectory_failures(c.event, err);
  if (c.fit && !c.fit->result.best.ok) {
    code = std::max(code, report_failed_fit(c.fit->problem, c.fit->result, display, err));
  } else if (c.fit) {
    code = std::max(code, report_fit_quality(c.fit->result, err));
  }
  return code;
}

}  // namespace

Command add_report_command(CLI::App& parent) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "report", "The full reconstruction as one self-contained HTML page (DIR/report.html): plan view, playback, tables, "
                "provenance");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--out", o->out_dir, "Write report.html into this directory")->required();
  add_units_and_vehicles_options(*cmd, *o);
  cmd->add_option("--fit-variant", o->fit_variant, "Run the fit as [fit.variants.NAME] (crashfit fit --variant)");
  cmd->add_option("--posterior-draws", o->posterior_draws,
                  "Stored draws of the posterior section (as crashfit posterior --draws, default 64000; 0 leaves it out)")
      ->check(CLI::Range(0LL, 100000000LL));
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_report(*o, out, err); }};
}

}  // namespace crashfit::app

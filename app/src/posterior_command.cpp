// crashfit posterior SCENARIO [--variant NAME] [--draws N] [--walkers W] [--ensembles K] [--threads T]
//                             [--warmup STEPS] [--sampling-walkers G] [--mode-jumps SHARE] [--target-ess E] [--probability "buick.speed > 30 mph"]... [--json] [--out DIR]
//                             [--shard K/N] [--merge PART...]
#include <fstream>
#include <memory>
#include <sstream>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "geom/sha256.h"
#include "inference/event_posterior.h"
#include "optimizer/fit.h"
#include "report/posterior_report.h"

namespace crashfit::app {

namespace {

struct PosteriorOptions : ScenarioOptions {
  std::string variant;
  std::uint64_t draws = 0;
  std::uint64_t warmup = 0;
  std::size_t walkers = 0;
  std::uint64_t ensembles = 0;
  unsigned threads = 0;
  double target_ess = 0.0;
  double mode_jumps = -1.0;  // -1: inference::posterior_defaults()
  double kde_moves = -1.0;   // -1: inference::posterior_defaults()
  std::int64_t warmup_kernels = -1;  // -1: inference::posterior_defaults()
  std::int64_t sampling_walkers = -1;  // -1: inference::posterior_defaults()
  std::vector<std::string> probabilities;
  std::string shard;
  std::vector<std::string> merge;
};

// "K/N" with 0 <= K < N <= ensembles: ensembles [K·E/N, (K+1)·E/N) of the study.
std::pair<std::uint64_t, std::uint64_t> shard_ensembles(const std::string& text, std::uint64_t ensembles) {
  std::uint64_t k = 0, n = 0;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> k >> slash >> n) || slash != '/' || (in >> extra) || n < 1 || k >= n || n > ensembles) {
    throw InputError({"", 0, "--shard"}, "expected K/N with 0 <= K < N <= " + std::to_string(ensembles) +
                                             " (shard K of N over the ensembles, counted from 0), got \"" + text + "\"");
  }
  const std::uint64_t first = k * ensembles / n, last = (k + 1) * ensembles / n;
  return {first, last - first};
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError({path, 0, ""}, "cannot open the partial posterior");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int run_posterior(const PosteriorOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  optimizer::FitProblem problem = fit_problem_for(s, o.variant, display_system(s, o.units), err, o.threads);
  inference::PosteriorDef pd = inference::posterior_defaults();
  if (o.draws > 0) pd.draws = o.draws;
  if (o.walkers > 0) pd.walkers = o.walkers;
  if (o.warmup > 0) pd.warmup_steps = o.warmup;
  if (o.ensembles > 0) pd.ensembles = o.ensembles;
  if (o.target_ess > 0.0) pd.target_ess = o.target_ess;
  if (o.mode_jumps >= 0.0) pd.mode_jump_fraction = o.mode_jumps;
  if (o.kde_moves >= 0.0) pd.kde_fraction = o.kde_moves;
  if (o.warmup_kernels >= 0) pd.warmup_kernels = static_cast<std::uint64_t>(o.warmup_kernels);
  if (o.sampling_walkers >= 0) pd.sampling_walkers = static_cast<std::size_t>(o.sampling_walkers);
  pd.threads = o.threads;
  std::vector<inference::Statement> statements;
  for (const std::string& text : o.probabilities) statements.push_back(inference::parse_statement(text, problem));

  uncertainty::SamplerConfig cfg = inference::sampler_config(problem, pd);
  if (o.sampling_walkers > 0 && cfg.def.sampling_walkers != static_cast<std::size_t>(o.sampling_walkers)) {
    std::ostringstream m;
    m << "expected at most the " << cfg.walkers << " walkers per ensemble, with KDE moves only on the warm-up's kernels "
      << "(--kde-moves 1, --warmup-kernels > 0), got " << o.sampling_walkers << " with --kde-moves " << pd.kde_fraction
      << " and --warmup-kernels " << pd.warmup_kernels;
    throw InputError({"", 0, "--sampling-walkers"}, m.str());
  }
  cfg.seed = s.seed;
  cfg.crashfit_version = kVersion;
  cfg.scenario_sha256 = geom::sha256_hex(s.text);
  const bool sharded = !o.shard.empty();
  if (sharded) {
    if (o.json || !o.out_dir.empty() || !o.probabilities.empty() || !o.merge.empty() || pd.target_ess) {
      throw InputError({"", 0, "--shard"}, "a shard writes its partial result (JSON) on standard output; the summaries, "
                                           "--json, --out and --probability come from `crashfit posterior SCENARIO --merge "
                                           "PART...`, and a target ESS needs every ensemble in one run");
    }
    std::tie(cfg.first_ensemble, cfg.ensemble_count) = shard_ensembles(o.shard, cfg.ensembles);
  }
  if (shows_progress(err)) {
    cfg.progress = [&err](std::uint64_t done, std::uint64_t total) {
      err << "\rcrashfit posterior: step " << done << " of " << total << " per ensemble   " << std::flush;
    };
  }
  inference::EventPosterior r;
  if (!o.merge.empty()) {
    std::vector<uncertainty::PosteriorPart> parts;
    for (const std::string& path : o.merge) parts.push_back(uncertainty::part_from_json(read_text(path), path));
    uncertainty::PosteriorPart merged = uncertainty::merge_parts(parts, o.merge);
    if (merged.scenario_sha256 != cfg.scenario_sha256) {
      throw InputError({o.merge.front(), 0, "scenario_sha256"},
                       "the parts were run on another scenario file than " + o.scenario + " (its SHA-256 differs)");
    }
    r = inference::summarise_event_posterior(problem, pd, std::move(merged), statements);
  } else {
    uncertainty::PosteriorPart part = uncertainty::run_sampler(inference::posterior_target(problem), cfg);
    if (cfg.progress) err << "\r\033[K" << std::flush;
    if (sharded) {
      out << uncertainty::part_to_json(part) << "\n";
      return part.status == uncertainty::SamplerStatus::InitFailed ? kExitComputation : kExitOk;
    }
    r = inference::summarise_event_posterior(problem, pd, std::move(part), statements);
  }
  const units::DisplaySystem display = display_system(s, o.units);
  if (o.json) {
    out << report::posterior_json(problem, r, kVersion).dump(2) << "\n";
  } else {
    out << report::posterior_table(problem, r, display, kVersion);
  }
  if (!o.out_dir.empty()) {
    make_output_dir(o.out_dir);
    const std::filesystem::path dir(o.out_dir);
    write_file(dir / "posterior.json", report::posterior_json(problem, r, kVersion).dump(2) + "\n");
    if (!r.parameters.empty()) {
      write_file(dir / "posterior_corner.svg", report::posterior_corner_svg(problem, r, display));
      write_file(dir / "posterior_trace.svg", report::posterior_trace_svg(problem, r, display));
    }
    if (!o.json) out << "\nWrote " << o.out_dir << "/posterior.json, posterior_corner.svg and posterior_trace.svg\n";
  }
  if (o.json) {
    for (const std::string& w : r.warnings) err << "crashfit: warning: " << w << "\n";
  } else if (!r.warnings.empty()) {
    err << "crashfit: warning: " << r.warnings.size() << " warning" << (r.warnings.size() > 1 ? "s" : "")
        << " at the end of the table\n";
  }
  if (r.part.status == uncertainty::SamplerStatus::InitFailed) {
    err << "crashfit: computation failed: the sampler found no start: no draw from the prior simulates the event\n";
    return kExitComputation;
  }
  return kExitOk;
}

}  // namespace

Command add_posterior_command(CLI::App& parent) {
  auto o = std::make_shared<PosteriorOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "posterior",
      "The posterior of the [fit]'s free parameters given its targets on the full simulator (ensemble MCMC), with "
      "every derived quantity, R-hat and ESS, the predictive of each target and the probability of statements");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML) with a [fit] section")->required();
  cmd->add_option("--variant", o->variant, "Use the [fit.variants.NAME] configuration");
  cmd->add_option("--draws", o->draws, "Stored draws in all (default 64000)")->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000000}));
  cmd->add_option("--warmup", o->warmup,
                  "Discarded steps per ensemble before the stored ones (default: half of draws / (ensembles x walkers))")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000000}));
  cmd->add_option("--walkers", o->walkers, "Walkers per ensemble (even, >= 2 x parameters; default 20 x parameters, at least 16)")
      ->check(CLI::Range(std::size_t{2}, std::size_t{10000}));
  cmd->add_option("--ensembles", o->ensembles, "Independent ensembles, the chains of R-hat (default 4)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1024}));
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores); the result does not depend on it")
      ->check(CLI::Range(1u, 4096u));
  cmd->add_option("--target-ess", o->target_ess, "End when every parameter's bulk and tail ESS reach this (at most --draws)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mode-jumps", o->mode_jumps,
                  "Share of DE-MCMC mode jumps among the moves (ter Braak 2006; default 0)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--kde-moves", o->kde_moves,
                  "Share of KDE independence moves among the moves (emcee 3's KDEMove; default 1; 0 with --mode-jumps 0: the stretch move alone)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--warmup-kernels", o->warmup_kernels,
                  "Kernels of the sampling phase's KDE moves, from the warm-up's second half (default 1024; 0: the "
                  "other half's walkers, as emcee 3)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000}));
  cmd->add_option("--sampling-walkers", o->sampling_walkers,
                  "Walkers per ensemble that draw in the sampling phase, for draws / (ensembles x this) steps (default 8, "
                  "at most --walkers; 0: all; with KDE moves only on the warm-up's kernels, else all)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{10000}));
  cmd->add_option("--probability", o->probabilities,
                  "The posterior probability of a statement about a parameter or derived quantity, e.g. \"buick.speed > 30 "
                  "mph\" (repeatable)");
  cmd->add_option("--shard", o->shard, "Run only shard K of N of the ensembles and write its partial result on stdout");
  cmd->add_option("--merge", o->merge, "Summarise these partial results of --shard (exactly the single run's result)");
  add_units_and_vehicles_options(*cmd, *o);
  cmd->add_option("--out", o->out_dir, "Write posterior.json, posterior_corner.svg and posterior_trace.svg into this directory");
  add_json_flag(*cmd, o->json);
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_posterior(*o, out, err); }};
}

}  // namespace crashfit::app

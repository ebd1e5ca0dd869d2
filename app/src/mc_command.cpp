// crashfit mc SCENARIO [--trials N] [--threads T] [--corridor paper|none|FILE] [--json] [--out DIR]
//                      [--shard K/N] [--time-budget S] [--units us|si] [--cuts] [--weight none|likelihood]
// crashfit merge PART... [--json] [--out DIR] [--units us|si]

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "report/cuts_report.h"
#include "report/mc_histogram.h"
#include "report/mc_json.h"
#include "report/mc_report.h"
#include "uncertainty/mc_shard.h"
#include "uncertainty/monte_carlo.h"

namespace crashfit::app {

namespace {

struct McOptions : ScenarioOptions {
  std::uint64_t trials = 0;  // 0: the scenario's, else mc_defaults()
  unsigned threads = 0;
  std::string corridor;
  std::string shard;
  double time_budget_s = 0.0;  // 0: none
  bool cuts = false;            // apply the selection cuts of `crashfit cuts`
  std::string weight = "none";  // "likelihood": weight each trial by its rest residual instead
};

struct MergeOptions {
  std::vector<std::string> parts;
  std::string units;
  std::string out_dir;
  bool json = false;
};

// "K/N" with 0 <= K < N.
uncertainty::Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  uncertainty::Shard s;
  auto parse = [](std::string_view part, std::uint64_t& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && r.ec == std::errc() && r.ptr == part.data() + part.size();
  };
  if (slash == std::string::npos || !parse(std::string_view(text).substr(0, slash), s.index) ||
      !parse(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.index >= s.count) {
    throw InputError({"", 0, "--shard"},
                     "expected K/N with 0 <= K < N (shard K of N, counted from 0), got \"" + text + "\"");
  }
  return s;
}

std::vector<scenario::CorridorSpec> corridors_for(const scenario::Scenario& s, const std::string& flag) {
  if (flag == "none") return {scenario::CorridorSpec{}};
  if (flag == "paper") return {scenario::paper_corridor()};
  if (!flag.empty()) return {scenario::load_corridor_file(flag)};
  // Without --corridor: the readings as recorded (Tables 5 and 7), and the scenario's corridor, or
  // the paper's when the scenario names none (Figures 21 and 22).
  return {scenario::CorridorSpec{}, uncertainty::default_corridor(s)};
}

// A progress line on stderr, only when it is a terminal.
std::function<void(std::uint64_t, std::uint64_t)> progress_for(std::ostream& err) {
  if (!shows_progress(err)) return {};
  return [&err](std::uint64_t done, std::uint64_t total) {
    err << "\rcrashfit mc: " << (total > 0 ? 100 * done / total : 100) << " % (" << done << " of " << total
        << " trials)" << (done >= total ? "\n" : "") << std::flush;
  };
}

int write_outputs(const uncertainty::McResult& r, units::DisplaySystem display, bool json, const std::string& out_dir,
                  std::ostream& out, std::ostream& err, const uncertainty::CutsResult* cuts = nullptr) {
  if (json) {
    nlohmann::json j = report::mc_json(r, kVersion);
    if (cuts) {
      j["cuts"] = report::cuts_json(*cuts, kVersion);
      j["cut_acceptance"] = report::mc_cut_acceptance_json(r);
    }
    out << j.dump(2) << "\n";
  } else {
    if (cuts) out << report::mc_cut_summary(r, display);
    out << report::mc_table(r, display, kVersion);
  }
  if (!out_dir.empty()) {
    make_output_dir(out_dir);
    const auto pictures = report::mc_histograms(r, display, report::histogram_svg_defaults());
    for (const auto& [name, svg] : pictures) write_file(std::filesystem::path(out_dir) / name, svg);
    if (!json)
      out << "\nWrote " << pictures.size() << " SVG histograms (mc_<vehicle>_<edr>_<quantity>_corridor-<model>.svg) to "
          << out_dir << "\n";
  }
  if (r.stopped_by_time_budget) {
    err << "crashfit: warning: the time budget ran out after " << (r.end - r.begin) << " of " << r.total_trials
        << " trials; the result is that of --trials " << (r.end - r.begin) << "\n";
  }
  int code = kExitOk;
  for (const auto& run : r.runs) {
    if (run.corridor == 0 && run.best.status == uncertainty::TrialStatus::Singular) {
      err << "crashfit: error: EDR \"" << run.edr_id << "\" of \"" << run.vehicle_id
          << "\": R is singular at the best inputs (run `crashfit correct` for the geometry)\n";
      code = kExitBadInput;
    }
  }
  return code;
}

// --weight likelihood: every trial simulated to rest and weighted by its residual (uncertainty/cuts.h).
int run_weighted_mc(const McOptions& o, const scenario::Scenario& s, std::ostream& out) {
  if (o.cuts || !o.shard.empty() || !o.out_dir.empty() || o.time_budget_s > 0.0) {
    throw InputError({"", 0, "--weight"}, "--weight likelihood replaces the hard cuts and runs in one piece: it "
                                          "cannot be combined with --cuts, --shard, --out or --time-budget");
  }
  uncertainty::McConfig cfg;
  cfg.trials = o.trials > 0 ? o.trials : uncertainty::cuts_defaults().weighted_trials;
  cfg.threads = o.threads;
  cfg.corridors = corridors_for(s, o.corridor);
  const uncertainty::WeightedResult r = uncertainty::run_weighted(s, cfg);
  if (o.json) {
    out << report::weighted_json(r, kVersion).dump(2) << "\n";
  } else {
    out << report::weighted_table(r, display_system(s, o.units), kVersion);
  }
  return kExitOk;
}

int run_mc(const McOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  if (o.weight == "likelihood") return run_weighted_mc(o, s, out);
  uncertainty::McConfig cfg;
  cfg.trials = o.trials > 0                               ? o.trials
               : (s.uncertainty && s.uncertainty->trials) ? *s.uncertainty->trials
                                                          : uncertainty::mc_defaults().trials;
  if (cfg.trials > scenario::kMaxTrials) {
    throw InputError({"", 0, "--trials"}, "at most " + std::to_string(scenario::kMaxTrials) +
                                              " trials in one study (sharded or not), got " +
                                              std::to_string(cfg.trials));
  }
  cfg.threads = o.threads;
  if (o.time_budget_s > 0.0) cfg.time_budget_s = o.time_budget_s;
  cfg.corridors = corridors_for(s, o.corridor);
  const bool sharded = !o.shard.empty();
  if (sharded) {
    cfg.shard = parse_shard(o.shard);
    if (o.json || !o.out_dir.empty()) {
      throw InputError({"", 0, "--shard"},
                       "a shard writes its partial result (JSON) on standard output; make the "
                       "tables, --json and --out pictures with `crashfit merge PART...`");
    }
  }
  cfg.progress = progress_for(err);
  std::optional<uncertainty::CutsResult> cuts;
  if (o.cuts) {
    cuts = uncertainty::run_cuts(s, cuts_config(s, 0, o.threads));
    if (!cuts->cut) {
      err << "crashfit: computation failed: --cuts: no sample's rest lies within the tolerances of "
             "[uncertainty.cuts] (run `crashfit cuts` for the details)\n";
      return kExitComputation;
    }
    cfg.cut = *cuts->cut;
  }
  if (uncertainty::monte_carlo_inputs(s).empty()) {
    err << "crashfit: warning: the scenario has no [[uncertainty.inputs]]: only the Δv corridor varies\n";
  }
  const uncertainty::McResult r = uncertainty::run_monte_carlo(s, cfg);
  if (sharded) {
    out << uncertainty::mc_partial_json(r, kVersion).dump() << "\n";
    if (r.stopped_by_time_budget) {
      err << "crashfit: warning: the time budget ran out after " << (r.end - r.begin) << " of this shard's trials; "
          << "`crashfit merge` will refuse this part\n";
    }
    return kExitOk;
  }
  return write_outputs(r, display_system(s, o.units), o.json, o.out_dir, out, err, cuts ? &*cuts : nullptr);
}

int run_merge(const MergeOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<uncertainty::McResult> parts;
  for (const std::string& path : o.parts) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError({path, 0, ""}, "cannot open the partial result");
    std::stringstream ss;
    ss << f.rdbuf();
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(ss.str());
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError({path, 0, ""},
                       std::string("not JSON (expected a partial result of `crashfit mc --shard`): ") + e.what());
    }
    parts.push_back(uncertainty::mc_from_partial_json(j, path, kVersion));
  }
  const uncertainty::McResult r = uncertainty::merge_shards(parts, o.parts);
  const units::DisplaySystem display =
      o.units.empty() ? r.display : (o.units == "si" ? units::DisplaySystem::SI : units::DisplaySystem::US);
  return write_outputs(r, display, o.json, o.out_dir, out, err);
}

}  // namespace

Command add_mc_command(CLI::App& parent) {
  auto o = std::make_shared<McOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "mc",
      "Monte Carlo of the EDR correction over the scenario's [uncertainty] (the paper's Tables 3, 5 and 7), with "
      "and without the Δv corridor");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--trials", o->trials, "Number of trials (default: [uncertainty] trials, else 100000; at most 1e9)")
      ->check(CLI::Range(std::uint64_t{1}, scenario::kMaxTrials));
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores); the result does not depend on it")
      ->check(CLI::Range(1u, 4096u));
  cmd->add_option("--corridor", o->corridor,
                  "EDR error model: paper, none, or a TOML file with the keys of [uncertainty.corridor] (default: both "
                  "none and the scenario's corridor, or the paper's)");
  cmd->add_option("--shard", o->shard, "Run only shard K of N (K from 0) and write its partial result on stdout");
  cmd->add_option("--time-budget", o->time_budget_s, "Stop after about this many seconds; report how many trials ran")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", o->out_dir, "Write an SVG histogram per EDR, quantity and corridor into this directory");
  add_units_and_vehicles_options(*cmd, *o);
  add_json_flag(*cmd, o->json, "the tables");
  cmd->add_flag("--cuts", o->cuts,
                "Apply the selection cuts of `crashfit cuts` (bounds on |Δv1|, |Δω1|, |Δω2| from post-impact "
                "simulation, [uncertainty.cuts]) and report the acceptance (Figures 24-25)");
  cmd->add_option("--weight", o->weight,
                  "likelihood: instead of a hard cut, simulate every trial to rest and weight it by the Gaussian "
                  "likelihood of its rest residual; reports the closing speed's posterior (default trials 2000)")
      ->check(CLI::IsMember({"none", "likelihood"}));
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_mc(*o, out, err); }};
}

Command add_merge_command(CLI::App& parent) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "merge", "Combine the partial results of `crashfit mc --shard K/N` into exactly the result of the single run");
  cmd->add_option("parts", o->parts, "Partial results (JSON), one per shard, in any order")->required();
  cmd->add_option("--out", o->out_dir, "Write an SVG histogram per EDR, quantity and corridor into this directory");
  add_units_option(*cmd, o->units);
  add_json_flag(*cmd, o->json, "the tables");
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_merge(*o, out, err); }};
}

}  // namespace crashfit::app

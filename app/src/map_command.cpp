// crashfit map SCENARIO [--truth ACCELEROMETER] [--units us|si] [--json] [--out DIR]
#include <memory>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "edr/position_map.h"
#include "report/map_report.h"

namespace crashfit::app {

namespace {

struct MapOptions : ScenarioOptions {
  std::string truth;
};

int run_map(const MapOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  const edr::MapTruth truth = edr::map_truth(s, o.truth);
  const edr::PositionMapDef def = edr::position_map_defaults();
  const std::vector<edr::MapFigure> figs = edr::paper_figures(s, truth, def);
  const units::DisplaySystem display = display_system(s, o.units);
  if (o.json) {
    // Compact: the grids hold some 13 000 values per map.
    out << report::map_json(s, truth, figs, def, kVersion).dump() << "\n";
  } else {
    out << report::map_table(s, truth, figs, display);
  }
  if (!o.out_dir.empty()) {
    make_output_dir(o.out_dir);
    for (const auto& f : figs) {
      write_file(std::filesystem::path(o.out_dir) / (f.id + ".svg"),
                 report::map_svg(s, truth, f, display, report::map_view_defaults()));
    }
    if (!o.json) out << "\nWrote " << figs.size() << " pictures <figure>.svg into " << o.out_dir << "\n";
  }
  return kExitOk;
}

}  // namespace

Command add_map_command(CLI::App& parent) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "map", "Where in the vehicle an EDR can be trusted: the paper's Figures 27-32 (R0 line, zero corridors, zero box)");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--truth", o->truth,
                  "Id of the accelerometer at the CG whose Δv is the truth (default: the first \"global\" one at the CG, "
                  "else the first \"local\" one)");
  add_units_and_vehicles_options(*cmd, *o);
  cmd->add_option("--out", o->out_dir, "Write one SVG per figure (fig27.svg ... fig32d.svg) into this directory");
  add_json_flag(*cmd, o->json, "the table (with the grid values)");
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_map(*o, out, err); }};
}

}  // namespace crashfit::app

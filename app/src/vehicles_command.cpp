// crashfit vehicles [TEXT...] [--body-type T] [--units us|si] [--json] [--vehicles FILE]
// crashfit vehicles --inertia-accuracy [--json] [--vehicles FILE]
#include <memory>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "report/vehicles_report.h"
#include "specs/spec_table.h"
#include "vehicle/inertia_accuracy.h"

namespace crashfit::app {

namespace {

struct VehiclesOptions {
  std::vector<std::string> words;
  std::string body_type;
  std::string units;
  std::string vehicles;
  bool json = false;
  bool inertia_accuracy = false;
};

int run_vehicles(const VehiclesOptions& o, std::ostream& out) {
  const specs::SpecTable user = o.vehicles.empty() ? specs::SpecTable{} : specs::load_spec_table(o.vehicles);
  const specs::SpecTable& table = o.vehicles.empty() ? specs::nhtsa_table() : user;
  if (o.inertia_accuracy) {
    const vehicle::InertiaAccuracy a = vehicle::inertia_accuracy(table, vehicle::inertia_accuracy_defaults());
    if (o.json) {
      out << report::inertia_accuracy_json(a, kVersion).dump(2) << "\n";
    } else {
      out << report::inertia_accuracy_table(a);
    }
    return kExitOk;
  }
  std::string text;
  for (const auto& w : o.words) text += (text.empty() ? "" : " ") + w;
  const std::vector<const specs::SpecEntry*> found = specs::search(table, text, o.body_type);
  if (o.json) {
    out << report::vehicles_json(table, found, kVersion).dump(2) << "\n";
  } else {
    out << report::vehicles_table(table, found, o.units == "si" ? units::DisplaySystem::SI : units::DisplaySystem::US);
  }
  return kExitOk;
}

}  // namespace

Command add_vehicles_command(CLI::App& parent) {
  auto o = std::make_shared<VehiclesOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "vehicles", "List the measured vehicle specifications (the bundled NHTSA inertia database, or --vehicles FILE) "
                  "whose year, make, model or id match TEXT; `spec = \"<id>\"` in [[vehicles]] uses one");
  auto* words = cmd->add_option("text", o->words, "Words that every listed entry's year, make, model or id contains");
  auto* body = cmd->add_option("--body-type", o->body_type, "Only this body type (4S, 2S, 2C, 3H, 5H, SW, PU, VN, MP)");
  cmd->add_option("--units", o->units, "Display units (default: us)")->check(CLI::IsMember({"us", "si"}));
  add_vehicles_option(*cmd, o->vehicles);
  add_json_flag(*cmd, o->json);
  cmd->add_flag("--inertia-accuracy", o->inertia_accuracy,
                "Instead of a listing: the error of yaw_inertia = \"estimate\" (MacInnis et al.) against the table's "
                "measured yaw inertias, and refitted estimates (docs/validation.md)")
      ->excludes(words)
      ->excludes(body);
  return {cmd, [o](std::ostream& out, std::ostream&) { return run_vehicles(*o, out); }};
}

}  // namespace crashfit::app

#pragma once
// A scenario file (TOML, docs/scenario-format.md) read into plain data, in SI, in the frames of
// CONVENTIONS.md. Loading validates everything it reads: unknown keys, missing keys, bad units,
// non-finite or non-physical values are InputErrors naming file:line:key and what was expected.
// Nothing physical gets a default; optional data stays std::nullopt and the stage that needs it
// says so.
//
// This is the umbrella of the schema: one header per section (vehicles.h, impact.h, evidence.h,
// road.h, trajectory_settings.h, uncertainty.h with cuts.h, fit.h with fit_targets.h), the
// whole scenario and its loader here.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/choices.h"
#include "scenario/cuts.h"
#include "scenario/evidence.h"
#include "scenario/fit.h"
#include "scenario/impact.h"
#include "scenario/road.h"
#include "scenario/trajectory_settings.h"
#include "scenario/uncertainty.h"
#include "scenario/vehicles.h"
#include "units/input_error.h"
#include "units/units.h"

namespace crashfit::scenario {

// Something plausible but unusual in the input, which the reports show beside their results
// (vehicle::validate_scenario finds them; the CLI prints each as "crashfit: warning: ...").
struct InputWarning {
  InputLocation where;
  std::string message;
};

struct Scenario {
  std::string file;  // as given to the loader, used in messages
  std::string text;  // the file's bytes, for the provenance hash
  std::string name;
  std::string description;  // free text from [scenario], may be empty
  units::DisplaySystem display = units::DisplaySystem::US;
  std::uint64_t seed = 0;
  std::vector<VehicleSpec> vehicles;
  std::optional<ImpactSpec> impact;
  std::optional<RoadSpec> road;
  TrajectorySettings trajectory;
  Evidence evidence;
  std::optional<UncertaintySpec> uncertainty;
  std::optional<FitSpec> fit;
  std::vector<InputWarning> warnings;  // filled by vehicle::validate_scenario
};

// Reads and validates a scenario file. Throws InputError (file:line:key and what was expected).
// `spec_table` (the command line's --vehicles) is the spec table that `spec` keys name, in place
// of [scenario] vehicles (a path relative to the scenario file) and the bundled NHTSA table.
Scenario load_scenario_file(const std::filesystem::path& path, const std::string& spec_table = {});

// The same from text; `file` names the source in messages (and its directory is where a relative
// [scenario] vehicles path starts).
Scenario parse_scenario(std::string_view text, const std::string& file, const std::string& spec_table = {});

// A value as the file writes it, for messages that quote it: `"15 mph"`, `["-7.80 ft", "-1.50 ft"]`.
struct WrittenValue {
  std::string text;  // the value in TOML syntax, strings quoted
  std::string unit;  // the unit of the value (of its first element, for an array), "" if none
  int line = 0;      // the value's line
};
// Every value of the scenario's text by its dotted key as in InputLocation::key
// ("vehicles[0].edrs[1].position"), and every element of an array of values by its index
// ("evidence.crush[0].depths[2]"). Empty for a scenario without text (one built in code).
std::map<std::string, WrittenValue> written_values(const Scenario& s);

// The vehicle with this id, or nullptr.
const VehicleSpec* find_vehicle(const Scenario& s, std::string_view id);

}  // namespace crashfit::scenario

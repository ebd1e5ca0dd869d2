#pragma once
// Output of `crashfit vehicles`: spec table entries as a table in display units and as SI JSON,
// the error table of the yaw-inertia estimate (`--inertia-accuracy`), and, for the reports that
// show a scenario's vehicles, where a vehicle's values came from (`spec`, docs/scenario-format.md).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "specs/spec_table.h"
#include "units/units.h"
#include "vehicle/inertia_accuracy.h"

namespace crashfit::report {

// The entries, one row each with its load (occupants, ballast) and comment; "-" where not measured.
std::string vehicles_table(const specs::SpecTable& table, const std::vector<const specs::SpecEntry*>& entries,
                           units::DisplaySystem display);

// The same in SI JSON, every column of the table (ballast as written and as a mass, ballast_kg).
nlohmann::json vehicles_json(const specs::SpecTable& table, const std::vector<const specs::SpecEntry*>& entries,
                             const std::string& version);

// The error of the MacInnis estimate overall and by body type, and the fitted estimates' errors on
// the held-out half (percentages).
std::string inertia_accuracy_table(const vehicle::InertiaAccuracy& a);
nlohmann::json inertia_accuracy_json(const vehicle::InertiaAccuracy& a, const std::string& version);

// Where a vehicle's values came from: "spec V162 (1988 Ford Taurus, 4S, no occupants) of <source>,
// <table file>: mass, length, ... from the entry; yaw_inertia from the file in place of the
// entry's". Empty for a vehicle that names no entry.
std::string spec_provenance_text(const scenario::VehicleSpec& v);

// The same as JSON ({id, entry, source, table, from_entry, from_file}); null without `spec`.
nlohmann::json spec_provenance_json(const scenario::VehicleSpec& v);

}  // namespace crashfit::report

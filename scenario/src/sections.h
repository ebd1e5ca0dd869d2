#pragma once
// The reader of each section of a scenario file (internal to scenario/; one source file each), in
// the terms of toml_reader.h. scenario.cpp reads the document in this order: [scenario],
// [[vehicles]], [impact], [road], [trajectory], [evidence], the references between them, then
// [uncertainty] and [fit], which refer to all of these.
#include <optional>
#include <string>
#include <string_view>

#include "scenario/scenario.h"
#include "specs/spec_table.h"
#include "toml_reader.h"

namespace crashfit::scenario::detail {

// Input limits (docs/scenario-format.md, "Limits"; docs/errors.md). Each is far above any real
// case; they stop a typo or a generated file from exhausting memory or running for hours, with a
// message that names the limit, instead of a silent slowdown. (The points of one polygon:
// toml_reader.cpp.)
constexpr std::size_t kMaxVehicles = 64;            // [[vehicles]]
constexpr std::size_t kMaxEdrsPerVehicle = 64;      // [[vehicles.edrs]] of one vehicle
constexpr std::size_t kMaxEvidencePerKind = 1000;   // entries of each [[evidence.<kind>]]
constexpr std::size_t kMaxCrushStations = 100;      // depths C1..Cn of one crush profile
constexpr std::size_t kMaxRoadPolygons = 1000;      // [[road.zones]], and [[road.obstacles]]
constexpr double kMaxTrajectoryTime_s = 3600.0;     // [trajectory] max_time
constexpr double kMinOutputInterval_s = 1e-4;       // [trajectory] output_interval

// vehicles.cpp: [[vehicles]] with [[vehicles.edrs]] and [vehicles.wheels].
// `spec = "<id>"`: the entry's values enter the vehicle's own table `node` (the document's, so that
// the file's values keep their lines) under the keys the file leaves out (vehicle_spec.h).
std::optional<SpecProvenance> fill_from_spec(const Table& t, toml::table& node, const specs::SpecTable& table);
VehicleSpec read_vehicle(const Table& t);
// The id of one of the scenario's vehicles, else an InputError that lists them.
std::string req_vehicle_ref(const Table& t, std::string_view key, const Scenario& s);

// impact.cpp: [impact] with [impact.object], [impact.motion_1], [impact.motion_2].
ImpactSpec read_impact(const Table& t, const Scenario& s);
// A crush reference must name a crush profile of its own vehicle (once [evidence] is read).
void check_crush_reference(const std::optional<CrushReference>& ref, const std::string& vehicle, const Scenario& s);

// evidence.cpp: [evidence] and its arrays of tables, into s.evidence.
void read_evidence(const Table& t, Scenario& s);

// road.cpp: [road] with [[road.zones]] and [[road.obstacles]].
RoadSpec read_road(const Table& t);

// trajectory_settings.cpp: [trajectory].
TrajectorySettings read_trajectory(const Table& t);

// uncertainty.cpp: [uncertainty] with [[uncertainty.inputs]] and [uncertainty.corridor]; the
// corridor's keys are also a corridor file's top level.
UncertaintySpec read_uncertainty(const Table& t, const Scenario& s);
CorridorSpec read_corridor(const Table& t);

// cuts.cpp: [uncertainty.cuts].
CutsSpec read_cuts(const Table& t);

// fit.cpp: [fit] with its parameters, targets and variants.
FitSpec read_fit(const Table& t, const Scenario& s);

}  // namespace crashfit::scenario::detail

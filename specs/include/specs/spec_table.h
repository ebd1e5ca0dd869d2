#pragma once
// Tables of measured vehicle specifications, read from CSV into plain data in SI: the bundled NHTSA
// Light Vehicle Inertial Parameter Database (data/nhtsa-inertia.csv; Heydinger et al., "Measured
// Vehicle Inertial Parameters - NHTSA's Data Through November 1998", SAE 1999-01-1336), or a user's
// own table with the same columns (docs/scenario-format.md, "Vehicle specifications"). Every bad
// field is an InputError that names the file, the line, the column, the value and the expected
// unit. The scenario loader fills a vehicle from an entry (`spec = "<id>"`); `crashfit vehicles`
// lists and searches a table.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "units/input_error.h"

namespace crashfit::specs {

// One measured entry: one vehicle at one load (occupants, ballast) and fitting. Rows of the same
// vehicle at other loads are other entries. An empty optional was not measured (an empty field).
struct SpecEntry {
  // How a scenario names the entry (`spec = "<id>"`): the vehicle number, or "row-N" (the N-th
  // entry of the table, from 1) where the table gives none ("N/A" or empty).
  std::string id;
  std::string vehicle_no;  // as written
  int model_year = 0;
  std::string vehicle;    // make and model, e.g. "Ford Taurus"
  std::string body_type;  // as written, e.g. "4S" (the bundled table's codes: data/nhtsa-inertia.csv)
  std::string ipmd_version;
  std::string drive_axle;
  std::string vin;
  std::string test_date;
  std::string comment;
  std::optional<int> occupants;     // persons aboard; nullopt: "N/A" or empty
  std::string ballast;              // as written: "0", "1300", "GVWR", "GVWR+", "Lt Ld", "N/A", ""
  std::optional<double> ballast_N;  // when the field is a number of newtons
  std::optional<double> wheelbase_m;
  std::optional<double> track_front_m;
  std::optional<double> track_rear_m;
  std::optional<double> roof_height_m;
  std::optional<double> weight_N;
  std::optional<double> mass_kg;  // mass_kg, or weight_n through standard gravity
  std::optional<double> length_m;  // overall length
  std::optional<double> cg_to_front_axle_m;  // CG behind the front axle (cg_from_front_axle_m)
  std::optional<double> cg_height_m;
  std::optional<double> pitch_inertia_kgm2;  // about the CG
  std::optional<double> roll_inertia_kgm2;
  std::optional<double> yaw_inertia_kgm2;
  InputLocation where;  // the table file and the entry's line
};

struct SpecTable {
  std::string file;    // as given, or "data/nhtsa-inertia.csv (bundled)"
  std::string source;  // the text of the first "# source: ..." comment line; else the file name
  std::vector<SpecEntry> entries;  // in file order
};

// The columns of a spec table, in the bundled table's order. A user's table may give them in any
// order and leave out any but the first four of kRequiredColumns.
inline constexpr std::size_t kColumns = 23;
extern const std::string_view kColumnNames[kColumns];
inline constexpr std::string_view kRequiredColumns[] = {"model_year", "vehicle", "vehicle_no", "body_type"};

// The input limit on entries (docs/scenario-format.md, "Limits"): far above any real table.
inline constexpr std::size_t kMaxEntries = 100000;

// Parses a table from its text; `file` names it in messages. Lines starting with '#' are comments
// and blank lines are skipped; the first other line names the columns; fields are separated by
// commas, and a field in double quotes may hold commas and doubled quotes (""). Throws InputError.
SpecTable parse_spec_table(std::string_view text, const std::string& file);

// Reads and parses a table file. Throws InputError, also when the file cannot be read.
SpecTable load_spec_table(const std::string& path);

// The bundled NHTSA table (data/nhtsa-inertia.csv, compiled in), parsed on first use.
const SpecTable& nhtsa_table();
// The bundled file's text, byte for byte.
std::string_view nhtsa_table_text();

// The entry with this id, or nullptr.
const SpecEntry* find_entry(const SpecTable& table, std::string_view id);

// The entries whose "<model year> <vehicle> <id> <body type>" contains every word of `text` (ASCII
// case-insensitive; all entries for an empty text) and, when `body_type` is not empty, whose body
// type is `body_type` (ASCII case-insensitive), in table order.
std::vector<const SpecEntry*> search(const SpecTable& table, std::string_view text, std::string_view body_type);

// The load as the table gives it: "no occupants", "1 occupant", "7 occupants, ballast 1300 N",
// "occupants n/a, ballast GVWR" (the ballast labels are spelt out: "to GVWR", "above GVWR",
// "light load").
std::string load_text(const SpecEntry& e);

// "1988 Ford Taurus".
std::string entry_name(const SpecEntry& e);

// A value an entry gives a scenario's [[vehicles]] table: the key, the value as a scenario file
// writes it ("1419.8 kg", "2.685 m", "2687 kg*m^2", the number the shortest text that reads back
// as the table's value), and the keys that, when the file gives them, take its place.
struct SpecValue {
  std::string key;
  std::string text;
  std::vector<std::string> overridden_by;
};

// The entry's name, mass, length, wheelbase, cg_to_front_axle, cg_height, track_front, track_rear
// and yaw_inertia, each when measured. The mass gives way to any of weight, mass and the axle
// weights; the CG position to cg_to_front_axle and the axle weights; every other value to its own
// key.
std::vector<SpecValue> scenario_values(const SpecEntry& e);

}  // namespace crashfit::specs

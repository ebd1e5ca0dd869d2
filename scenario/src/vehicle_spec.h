#pragma once
// `spec = "<id>"` in [[vehicles]]: a measured entry of a spec table (specs/spec_table.h) gives the
// vehicle the values its [[vehicles]] table leaves out (docs/scenario-format.md, "Vehicle
// specifications"). The loader (vehicles.cpp) writes them into the vehicle's table before reading
// it, so every check of a value written in the file (units, signs, the wheelbase within the
// length, the CG within the wheelbase) applies to the entry's values too; any key the file gives
// itself takes the entry's value's place.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenario/vehicles.h"
#include "specs/spec_table.h"

namespace crashfit::scenario {

// The user's spec table that `spec` keys name in place of the bundled NHTSA table
// (specs::nhtsa_table()): `command_line` (--vehicles) when not empty, else [scenario] vehicles
// (`scenario_key`, written at `key_where`), a path relative to the directory of `scenario_file`;
// nullopt when neither is given. Throws InputError (a file that cannot be read names the key that
// gave it).
std::optional<specs::SpecTable> user_spec_table(const std::string& command_line,
                                                const std::optional<std::string>& scenario_key,
                                                const InputLocation& key_where, const std::string& scenario_file);

struct SpecFill {
  std::vector<std::pair<std::string, std::string>> values;  // (key, value as the file would write it)
  SpecProvenance provenance;
};

// What the entry `id` of `table` gives a vehicle whose [[vehicles]] table has the keys for which
// `file_has` is true. Throws InputError at `where` (the `spec` key) for an id the table does not
// have, and for an entry that lacks a value the vehicle needs (mass, length, wheelbase, CG
// position, yaw inertia) that the file does not give either.
SpecFill spec_fill(const specs::SpecTable& table, const std::string& id,
                   const std::function<bool(std::string_view)>& file_has, const InputLocation& where);

}  // namespace crashfit::scenario

#include "vehicle_spec.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace crashfit::scenario {

namespace {

// "a", "a and b", "a, b and c".
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " and " : ", ";
    out += items[i];
  }
  return out;
}

}  // namespace

std::optional<specs::SpecTable> user_spec_table(const std::string& command_line,
                                                const std::optional<std::string>& scenario_key,
                                                const InputLocation& key_where, const std::string& scenario_file) {
  if (!command_line.empty()) return specs::load_spec_table(command_line);
  if (!scenario_key) return std::nullopt;
  std::filesystem::path path(*scenario_key);
  if (path.is_relative()) path = std::filesystem::path(scenario_file).parent_path() / path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(key_where, "cannot read the spec table \"" + *scenario_key + "\" (" + path.string() +
                                    "): no such file; expected a CSV file with the columns of data/nhtsa-inertia.csv, "
                                    "its path relative to the scenario file");
  }
  return specs::load_spec_table(path.string());
}

SpecFill spec_fill(const specs::SpecTable& table, const std::string& id,
                   const std::function<bool(std::string_view)>& file_has, const InputLocation& where) {
  const specs::SpecEntry* e = specs::find_entry(table, id);
  if (e == nullptr) {
    throw InputError(where, "no entry \"" + id + "\" in the spec table " + table.file + " (" + table.source +
                                "): expected an entry's id, its vehicle number such as \"V162\"; `crashfit vehicles "
                                "TEXT` lists the entries whose year, make or model match TEXT");
  }
  SpecFill fill;
  SpecProvenance& p = fill.provenance;
  p.id = e->id;
  p.entry = specs::entry_name(*e) + ", " + e->body_type + ", " + specs::load_text(*e) +
            (e->comment.empty() ? "" : " (" + e->comment + ")");
  p.source = table.source;
  p.table = table.file;
  p.where = where;
  for (const specs::SpecValue& v : specs::scenario_values(*e)) {
    if (std::any_of(v.overridden_by.begin(), v.overridden_by.end(), file_has)) {
      p.from_file.push_back(v.key);
    } else {
      fill.values.emplace_back(v.key, v.text);
      p.from_entry.push_back(v.key);
    }
  }

  // What the vehicle needs and neither the entry nor the file gives (the tilt-table rows of the
  // NHTSA table have no length, CG height or inertias).
  std::vector<std::string> missing, give;
  auto any = [&](std::initializer_list<std::string_view> keys) { return std::any_of(keys.begin(), keys.end(), file_has); };
  if (!e->mass_kg && !any({"weight", "mass", "front_axle_weight", "rear_axle_weight"})) {
    missing.push_back("mass");
    give.push_back("weight (such as \"2832 lbf\") or mass");
  }
  if (!e->length_m && !file_has("length")) {
    missing.push_back("length");
    give.push_back("length (such as \"190 in\")");
  }
  if (!e->wheelbase_m && !file_has("wheelbase")) {
    missing.push_back("wheelbase");
    give.push_back("wheelbase (such as \"107 in\")");
  }
  if (!e->cg_to_front_axle_m && !any({"cg_to_front_axle", "front_axle_weight", "rear_axle_weight"})) {
    missing.push_back("CG position");
    give.push_back("cg_to_front_axle (such as \"38.76 in\") or both axle weights");
  }
  if (!e->yaw_inertia_kgm2 && !file_has("yaw_inertia")) {
    missing.push_back("yaw inertia");
    give.push_back("yaw_inertia (such as \"1836.7 slug*ft^2\", or \"estimate\" for I = 0.1478*m*OL*WB)");
  }
  if (!missing.empty()) {
    std::string hint;
    for (const auto& g : give) hint += (hint.empty() ? "" : "; ") + g;
    throw InputError(where, "entry \"" + e->id + "\" (" + p.entry + ") of " + table.source + " has no measured " +
                                joined(missing) + ": give it in the vehicle's [[vehicles]] table: " + hint);
  }
  return fill;
}

}  // namespace crashfit::scenario

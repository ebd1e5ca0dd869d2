// The loader (scenario/scenario.h): the document's sections in order (sections.h), the references
// between them, and the values of a scenario's text as written, for the reports.
#include <cstdint>
#include <utility>

#include "sections.h"
#include "vehicle_spec.h"

namespace crashfit::scenario {
namespace {

using namespace detail;

constexpr std::array<std::string_view, 8> kTopKeys = {"scenario", "vehicles",  "impact",     "road",
                                                     "trajectory", "evidence", "uncertainty", "fit"};
constexpr std::array<std::string_view, 5> kScenarioKeys = {"name", "units", "seed", "description", "vehicles"};

void read_header(const Table& root, Scenario& s) {
  auto t = opt_table(root, "scenario", "[scenario]");
  if (!t) fail_missing(root, "scenario", "a [scenario] table with name, units and seed");
  check_keys(*t, kScenarioKeys);
  s.name = req_text(*t, "name", "IPTM 2018 Crash Test 3");
  s.display =
      req_choice(*t, "units", {"us", "si"}) == "us" ? units::DisplaySystem::US : units::DisplaySystem::SI;
  const toml::node* seed = t->node->get("seed");
  if (seed == nullptr) {
    fail_missing(*t, "seed", "a non-negative integer such as 20180521 (the Monte Carlo seed)");
  }
  if (!seed->is_integer() || seed->as_integer()->get() < 0) {
    fail(key_location(*t, "seed"),
         "expected a non-negative integer such as 20180521 (the Monte Carlo seed), got " + describe(*seed));
  }
  s.seed = static_cast<std::uint64_t>(seed->as_integer()->get());
  s.description =
      opt_string(*t, "description", "Buick into the right rear of a stationary Chevy").value_or("");
}

Scenario read_document(toml::table& doc, std::string_view text, const std::string& file, const std::string& spec_table) {
  Scenario s;
  s.file = file;
  s.text = std::string(text);
  const Table root{&doc, "", "the top level", &s.file};
  check_keys(root, kTopKeys);
  read_header(root, s);

  const std::vector<Table> vehicles = array_of_tables(root, "vehicles", "[[vehicles]]", kMaxVehicles);
  if (vehicles.empty()) {
    fail(key_location(root, "vehicles"), "no vehicles: expected at least one [[vehicles]] table");
  }
  // The spec table that `spec` keys name (src/vehicle_spec.h).
  const Table header = *opt_table(root, "scenario", "[scenario]");
  const std::optional<specs::SpecTable> user_specs = user_spec_table(
      spec_table, opt_string(header, "vehicles", "our-fleet.csv"), key_location(header, "vehicles"), file);
  toml::array& vehicle_nodes = *doc.get("vehicles")->as_array();
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const Table& vt = vehicles[i];
    std::optional<SpecProvenance> spec =
        fill_from_spec(vt, *vehicle_nodes[i].as_table(), user_specs ? *user_specs : specs::nhtsa_table());
    VehicleSpec v = read_vehicle(vt);
    v.spec = std::move(spec);
    if (const VehicleSpec* other = find_vehicle(s, v.id)) {
      fail(key_location(vt, "id"), "duplicate vehicle id " + quote(v.id) +
                                       ": already used by the vehicle at line " +
                                       std::to_string(other->where.line) + "; vehicle ids must be unique");
    }
    s.vehicles.push_back(std::move(v));
  }
  if (auto t = opt_table(root, "impact", "[impact]")) s.impact = read_impact(*t, s);
  if (auto t = opt_table(root, "road", "[road]")) s.road = read_road(*t);
  if (auto t = opt_table(root, "trajectory", "[trajectory]")) s.trajectory = read_trajectory(*t);
  if (auto t = opt_table(root, "evidence", "[evidence]")) read_evidence(*t, s);
  if (s.impact && s.impact->object && !s.impact->object->obstacle.empty()) {
    FixedObjectSpec& o = *s.impact->object;
    std::vector<std::string> names;
    for (const auto& ob : s.road ? s.road->obstacles : std::vector<ObstacleSpec>{}) {
      if (ob.name == o.obstacle) o.polygon_W_m = ob.polygon_W_m;
      names.push_back(ob.name);
    }
    if (o.polygon_W_m.empty()) {
      fail(InputLocation{s.file, o.where.line, o.where.key + ".obstacle"},
           "unknown obstacle " + quote(o.obstacle) + ": expected the name of a [[road.obstacles]] entry" +
               (names.empty() ? std::string(", and the scenario has none") : ", one of " + join_quoted(names)));
    }
  }
  if (s.impact) {
    check_crush_reference(s.impact->centroid_1_crush, s.impact->vehicle_1, s);
    check_crush_reference(s.impact->centroid_2_crush, s.impact->vehicle_2, s);
  }
  if (auto t = opt_table(root, "uncertainty", "[uncertainty]")) s.uncertainty = read_uncertainty(*t, s);
  if (auto t = opt_table(root, "fit", "[fit]")) s.fit = read_fit(*t, s);
  return s;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& file, const std::string& spec_table) {
  toml::table doc = parse_toml(text, file);
  return read_document(doc, text, file, spec_table);
}

Scenario load_scenario_file(const std::filesystem::path& path, const std::string& spec_table) {
  return parse_scenario(read_input_file(path, "scenario file"), path.string(), spec_table);
}

namespace {

using namespace detail;

// A node in TOML syntax, for a message; `unit` receives the unit of the first quantity found.
std::string toml_text(const toml::node& n, std::string& unit) {
  if (const toml::array* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i > 0 ? ", " : "") + toml_text((*a)[i], unit);
    return out + "]";
  }
  if (n.is_string()) {
    const std::string& text = n.as_string()->get();
    if (unit.empty() && units::parse_quantity(text).ok()) {
      const std::size_t end = text.find_last_not_of(" \t");
      const std::size_t space = text.find_last_of(" \t", end);
      if (space != std::string::npos) unit = text.substr(space + 1, end - space);
    }
    return quote(text);
  }
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_number()) return number_text(n.value<double>().value_or(0.0));
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  return describe(n);
}

}  // namespace

namespace {

void flatten(const toml::node& n, const std::string& key, std::map<std::string, WrittenValue>& out) {
  auto join = [&](std::string_view k) { return key.empty() ? std::string(k) : key + "." + std::string(k); };
  if (const toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) flatten(v, join(k.str()), out);
    return;
  }
  const toml::array* a = n.as_array();
  const bool of_tables = a != nullptr && !a->empty() && a->is_array_of_tables();
  if (!of_tables) {
    WrittenValue w;
    w.text = toml_text(n, w.unit);
    w.line = line_of(n);
    out.emplace(key, std::move(w));
  }
  if (a != nullptr) {
    for (std::size_t i = 0; i < a->size(); ++i) flatten((*a)[i], key + "[" + std::to_string(i) + "]", out);
  }
}

}  // namespace

std::map<std::string, WrittenValue> written_values(const Scenario& s) {
  std::map<std::string, WrittenValue> out;
  if (s.text.empty()) return out;
  try {
    flatten(toml::parse(s.text, s.file), "", out);
  } catch (const toml::parse_error&) {
    out.clear();  // a file the loader read always parses; text changed since has no values to quote
  }
  return out;
}

const VehicleSpec* find_vehicle(const Scenario& s, std::string_view id) {
  for (const VehicleSpec& v : s.vehicles) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

}  // namespace crashfit::scenario

// The scenario loader: TOML (docs/scenario-format.md) into plain data in SI. Every value is
// checked where it is read, and every failure is an InputError that names the file, the line, the
// dotted key, the offending value and what was expected, so that a reconstructionist can correct
// the file without reading this code. Nothing physical gets a default.
#include "scenario/scenario.h"

#include "units/suggest.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <system_error>

#include "scenario/vehicle_spec.h"
#include "geom/frames.h"

namespace crashfit::scenario {
namespace {

using units::Dimension;

// ---------------------------------------------------------------------------------------------
// Text helpers for messages

// Shortest round-trip spelling, so that the number in a message is the one in the file.
std::string number_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

std::string percent_text(double fraction) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.2f %%", 100.0 * fraction);
  return buf.data();
}

// A user's string, quoted for a message. Control characters are escaped and very long values are
// cut, because a garbage file must still give a readable one-line message.
std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 80;
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      std::array<char, 8> buf{};
      std::snprintf(buf.data(), buf.size(), "\\x%02x", c);
      out += buf.data();
    } else {
      out += static_cast<char>(c);
    }
  }
  if (s.size() > kMax) out += "...";
  out += '"';
  return out;
}

std::string join_quoted(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ", ";
    out += quote(items[i]);
  }
  return out;
}

// The "did you mean" of every message (units/suggest.h).
std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  return units::closest_spelling(word, candidates);
}

std::string describe(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "the string " + quote(n.as_string()->get());
    case toml::node_type::integer: return "the bare number " + std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point:
      return "the bare number " + number_text(n.as_floating_point()->get());
    case toml::node_type::boolean: return n.as_boolean()->get() ? "the boolean true" : "the boolean false";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    case toml::node_type::none: break;
  }
  return "an empty value";
}

// The unit an example of each dimension is written in, and a typical number for it.
struct DimensionExample {
  std::string_view unit;
  std::string_view number;
};

DimensionExample example_of(Dimension d) {
  switch (d) {
    case Dimension::Length: return {"in", "190"};
    case Dimension::Speed: return {"mph", "27"};
    case Dimension::Force: return {"lbf", "2832"};
    case Dimension::Mass: return {"kg", "1284.6"};
    case Dimension::YawInertia: return {"slug*ft^2", "1836.7"};
    case Dimension::Angle: return {"deg", "-90"};
    case Dimension::AngularRate: return {"deg/s", "204.5"};
    case Dimension::Acceleration: return {"m/s^2", "9.81"};
    case Dimension::Time: return {"s", "0.1"};
    case Dimension::Impulse: return {"N*s", "8000"};
    case Dimension::Energy: return {"J", "19000"};
    case Dimension::Dimensionless: break;
  }
  return {"", "0.15"};
}

std::string a_or_an(std::string_view word) {
  const bool vowel = !word.empty() && std::string_view("aeiou").find(word[0]) != std::string_view::npos;
  return std::string(vowel ? "an " : "a ") + std::string(word);
}

// 'a length such as "190 in" (accepted units: m, cm, mm, km, in, ft)'.
std::string expected_quantity(Dimension d, std::string_view number = {}) {
  const DimensionExample ex = example_of(d);
  const std::string example = std::string(number.empty() ? ex.number : number) + " " + std::string(ex.unit);
  return a_or_an(units::dimension_name(d)) + " such as " + quote(example) +
         " (accepted units: " + units::accepted_units(d) + ")";
}

// ---------------------------------------------------------------------------------------------
// Locations

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

[[noreturn]] void fail(InputLocation where, const std::string& message) {
  throw InputError(std::move(where), message);
}

// A TOML table being read, with the dotted path that names it in messages and the header the user
// wrote it under ("[[vehicles]]").
struct Table {
  const toml::table* node = nullptr;
  std::string path;    // "vehicles[0]"; empty for the document root
  std::string header;  // "[[vehicles]]"; "the top level" for the root
  const std::string* file = nullptr;
};

std::string key_path(const Table& t, std::string_view key) {
  return t.path.empty() ? std::string(key) : t.path + "." + std::string(key);
}

InputLocation table_location(const Table& t) { return InputLocation{*t.file, line_of(*t.node), t.path}; }

// The value's own line when it is present, the table's line when it is missing (or when it came
// from a spec table entry, which has no line).
InputLocation key_location(const Table& t, std::string_view key) {
  const toml::node* n = t.node->get(key);
  return InputLocation{*t.file, n != nullptr && line_of(*n) > 0 ? line_of(*n) : line_of(*t.node), key_path(t, key)};
}

InputLocation element_location(const Table& t, const toml::node& n, std::string_view key, std::size_t i) {
  return InputLocation{*t.file, line_of(n), key_path(t, key) + "[" + std::to_string(i) + "]"};
}

// Unknown keys are reported before anything else, so that a misspelt key is named as a typo and
// not as the required key that then seems to be missing.
void check_keys(const Table& t, std::span<const std::string_view> allowed) {
  for (auto&& [k, v] : *t.node) {
    const std::string_view name = k.str();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::vector<std::string> names(allowed.begin(), allowed.end());
    std::string message = "unknown key " + quote(name) + " in " + t.header;
    const std::string suggestion = closest(name, names);
    if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
    message += suggestion.empty() ? ". Allowed keys: " : " Allowed keys: ";
    for (std::size_t i = 0; i < names.size(); ++i) message += (i > 0 ? ", " : "") + names[i];
    int line = static_cast<int>(k.source().begin.line);
    if (line == 0) line = line_of(v);
    fail(InputLocation{*t.file, line, key_path(t, name)}, message);
  }
}

[[noreturn]] void fail_missing(const Table& t, std::string_view key, const std::string& expected) {
  fail(key_location(t, key),
       "missing required key " + quote(key) + " in " + t.header + ": expected " + expected);
}

// ---------------------------------------------------------------------------------------------
// Scalars

std::optional<std::string> opt_string(const Table& t, std::string_view key, std::string_view example) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_string()) {
    fail(key_location(t, key), "wrong type: expected a string in double quotes such as " + quote(example) +
                                   ", got " + describe(*n));
  }
  return n->as_string()->get();
}

std::string req_string(const Table& t, std::string_view key, std::string_view example) {
  auto s = opt_string(t, key, example);
  if (!s) fail_missing(t, key, "a string such as " + quote(example));
  return *s;
}

// Names, labels and evidence sources: a blank one would make a report unreadable.
std::string req_text(const Table& t, std::string_view key, std::string_view example) {
  std::string s = req_string(t, key, example);
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) {
    fail(key_location(t, key), "empty text: expected a non-blank string such as " + quote(example));
  }
  return s;
}

// Ids are used to refer to things elsewhere in the file and on the command line, so they are kept
// to characters that need no quoting anywhere.
std::string req_id(const Table& t, std::string_view key, std::string_view example) {
  std::string s = req_string(t, key, example);
  const bool ok = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!ok) {
    fail(key_location(t, key),
         "invalid id " + quote(s) +
             ": expected one or more of the characters A-Z, a-z, 0-9, _ and -, such as " + quote(example));
  }
  return s;
}

// One of a fixed set of words.
std::string req_choice(const Table& t, std::string_view key, const std::vector<std::string>& choices) {
  const std::string s = req_string(t, key, choices.front());
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    const std::string suggestion = closest(s, choices);
    fail(key_location(t, key), "invalid value " + quote(s) + ": expected one of " + join_quoted(choices) +
                                   (suggestion.empty() ? "" : "; did you mean " + quote(suggestion) + "?"));
  }
  return s;
}

// A quantity read from its TOML node, in SI, with the text it was written as (for messages that
// compare two values as the user wrote them).
struct Quantity {
  double si = 0.0;
  std::string text;
  InputLocation where;
};

// The dimension of every quantity key, by the header of its table, for one hint: a value of the
// wrong dimension that a sibling key takes most likely belongs under that key (`mass = "3300
// lbf"` is a weight). A key listed here must be read with this dimension: quantity_from() asserts
// it in builds with assertions (the tests' builds define NDEBUG, so a drift would only mislead a
// hint, never change what a value means).
struct KeyDimension {
  std::string_view header;
  std::string_view key;
  Dimension dimension;
};
constexpr KeyDimension kKeyDimensions[] = {
    {"[[vehicles]]", "weight", Dimension::Force},
    {"[[vehicles]]", "mass", Dimension::Mass},
    {"[[vehicles]]", "front_axle_weight", Dimension::Force},
    {"[[vehicles]]", "rear_axle_weight", Dimension::Force},
    {"[[vehicles]]", "cg_to_front_axle", Dimension::Length},
    {"[[vehicles]]", "yaw_inertia", Dimension::YawInertia},
    {"[[vehicles.edrs]]", "position", Dimension::Length},
    {"[[vehicles.edrs]]", "mounting_yaw", Dimension::Angle},
    {"[[vehicles.edrs]]", "dv", Dimension::Speed},
    {"[impact]", "centroid_1", Dimension::Length},
    {"[impact]", "heading_2_in_1", Dimension::Angle},
    {"[impact.motion_1]", "position", Dimension::Length},
    {"[impact.motion_1]", "heading", Dimension::Angle},
    {"[impact.motion_1]", "speed", Dimension::Speed},
    {"[impact.motion_1]", "yaw_rate", Dimension::AngularRate},
    {"[impact.motion_2]", "position", Dimension::Length},
    {"[impact.motion_2]", "heading", Dimension::Angle},
    {"[impact.motion_2]", "speed", Dimension::Speed},
    {"[impact.motion_2]", "yaw_rate", Dimension::AngularRate},
    {"[[evidence.rest]]", "position", Dimension::Length},
    {"[[evidence.rest]]", "heading", Dimension::Angle},
    {"[[evidence.rest]]", "cg_displacement", Dimension::Length},
    {"[[evidence.rest]]", "rotation", Dimension::Angle},
    {"[[evidence.accelerometer]]", "position", Dimension::Length},
    {"[[evidence.accelerometer]]", "dv", Dimension::Speed},
    {"[[evidence.yaw_rate]]", "peak", Dimension::AngularRate},
    {"[[evidence.yaw_rate]]", "total_rotation", Dimension::Angle},
    {"[trajectory]", "alpha_max", Dimension::Angle},
    {"[trajectory]", "slip_speed_scale", Dimension::Speed},
    {"[trajectory]", "max_time", Dimension::Time},
    {"[uncertainty.cuts]", "dv1", Dimension::Speed},
    {"[uncertainty.cuts]", "dv1_direction", Dimension::Angle},
    {"[uncertainty.cuts]", "domega2", Dimension::AngularRate},
    {"[uncertainty.cuts]", "tolerance_displacement", Dimension::Length},
    {"[uncertainty.cuts]", "tolerance_rotation", Dimension::Angle},
    {"[[fit.targets]]", "tolerance_position", Dimension::Length},
    {"[[fit.targets]]", "tolerance_heading", Dimension::Angle},
    {"[[fit.targets]]", "dv", Dimension::Speed},
    {"[[fit.targets]]", "domega", Dimension::AngularRate},
};
// Keys of the same dimension as one listed above are left out (the length keys of a vehicle
// beside cg_to_front_axle, centroid_2 beside centroid_1): one key per dimension and table is
// enough for the hint, which names the key whose meaning the mistaken unit suggests.

// 'weight = "3300 lbf"' when the value `text` of `key` in `header` has the dimension `found` of
// another key of the table, else "".
std::string sibling_key_hint(const std::string& header, std::string_view key, Dimension found,
                             const std::string& text) {
  for (const KeyDimension& k : kKeyDimensions) {
    if (k.header == header && k.dimension == found && k.key != key) {
      return "; did you mean " + std::string(k.key) + " = " + quote(text) + "? (" + std::string(k.key) + " takes " +
             a_or_an(units::dimension_name(found)) + ")";
    }
  }
  return "";
}

// The last key of a dotted path, without its index: "position" of "impact.motion_1.position[0]".
std::string_view last_key(const std::string& path) {
  const std::string_view key = std::string_view(path).substr(path.rfind('.') + 1);
  return key.substr(0, key.find('['));
}

// `in` is the table a scalar quantity is read from, for sibling_key_hint; nullptr for the elements
// of arrays, whose wrong dimension is a wrong unit rather than a value under the wrong key.
Quantity quantity_from(const toml::node& n, InputLocation where, Dimension d, const Table* in = nullptr) {
#ifndef NDEBUG
  if (in != nullptr) {
    for (const KeyDimension& k : kKeyDimensions) {
      assert(!(k.header == in->header && k.key == last_key(where.key)) || k.dimension == d);
    }
  }
#endif
  if (n.is_number()) {
    const double x = n.value<double>().value_or(0.0);
    if (!std::isfinite(x)) {
      fail(std::move(where),
           "not a finite number: got " + describe(n) + "; expected " + expected_quantity(d));
    }
    const std::string number = n.is_integer() ? std::to_string(n.as_integer()->get()) : number_text(x);
    fail(std::move(where), "missing unit: expected " + expected_quantity(d, number) + ", got " + describe(n) +
                               " (a dimensional value is a string \"<number> <unit>\")");
  }
  if (!n.is_string()) {
    fail(std::move(where),
         "wrong type: expected " + expected_quantity(d) + " as a string, got " + describe(n));
  }
  const std::string& text = n.as_string()->get();
  const units::ParseResult r = units::parse_as(text, d);
  if (!r.ok()) {
    // The units module's message names the value, the accepted units and hints such as "write
    // lbf for a weight in pounds"; the label in front says which kind of mistake it is.
    std::string label;
    switch (r.failure) {
      case units::ParseFailure::NoUnit: label = "missing unit: "; break;
      case units::ParseFailure::NoNumber: label = "no number: "; break;
      case units::ParseFailure::NotFinite: label = "not finite: "; break;
      case units::ParseFailure::WrongDimension: label = "wrong dimension: "; break;
      case units::ParseFailure::Empty:
      case units::ParseFailure::UnknownUnit:
      case units::ParseFailure::None: break;
    }
    const DimensionExample ex = example_of(d);
    std::string hint;
    if (r.failure == units::ParseFailure::WrongDimension && in != nullptr) {
      hint = sibling_key_hint(in->header, last_key(where.key), r.found, text);
    }
    fail(std::move(where),
         label + r.message + ", such as \"" + std::string(ex.number) + " " + std::string(ex.unit) + "\"" + hint);
  }
  // A finite number times a finite factor can still overflow ("1e308 km").
  if (!std::isfinite(r.quantity.value_si)) {
    fail(std::move(where),
         quote(text) + " is out of range: expected a finite " + std::string(units::dimension_name(d)));
  }
  return Quantity{r.quantity.value_si, text, std::move(where)};
}

std::optional<Quantity> opt_quantity(const Table& t, std::string_view key, Dimension d) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr) return std::nullopt;
  return quantity_from(*n, key_location(t, key), d, &t);
}

Quantity req_quantity(const Table& t, std::string_view key, Dimension d) {
  auto q = opt_quantity(t, key, d);
  if (!q) fail_missing(t, key, expected_quantity(d));
  return *q;
}

void require_positive(const Quantity& q, std::string_view what) {
  if (!(q.si > 0.0)) fail(q.where, std::string(what) + " must be positive, got " + quote(q.text));
}

void require_non_negative(const Quantity& q, std::string_view what) {
  if (!(q.si >= 0.0)) fail(q.where, std::string(what) + " must be zero or positive, got " + quote(q.text));
}

Quantity positive_quantity(const Table& t, std::string_view key, Dimension d, std::string_view what) {
  Quantity q = req_quantity(t, key, d);
  require_positive(q, what);
  return q;
}

std::optional<Quantity> opt_positive_quantity(const Table& t, std::string_view key, Dimension d,
                                              std::string_view what) {
  auto q = opt_quantity(t, key, d);
  if (q) require_positive(*q, what);
  return q;
}

// A 2-vector [x, y] of quantities.
std::string expected_vec2(Dimension d) {
  std::string example;
  if (d == Dimension::Length) {
    example = "[\"-7.8 ft\", \"-1.5 ft\"]";
  } else if (d == Dimension::Speed) {
    example = "[\"5.09 mph\", \"-24.19 mph\"]";
  } else {
    const DimensionExample ex = example_of(d);
    const std::string e = "\"" + std::string(ex.number) + " " + std::string(ex.unit) + "\"";
    example = "[" + e + ", " + e + "]";
  }
  return "an array of two " + std::string(units::dimension_name(d)) + "s [x, y] such as " + example +
         " (accepted units: " + units::accepted_units(d) + ")";
}

std::optional<Vec2> opt_vec2(const Table& t, std::string_view key, Dimension d) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  if (a == nullptr) {
    fail(key_location(t, key), "wrong type: expected " + expected_vec2(d) + ", got " + describe(*n));
  }
  if (a->size() != 2) {
    fail(key_location(t, key), "wrong number of entries: expected " + expected_vec2(d) +
                                   ", got an array of " + std::to_string(a->size()) +
                                   (a->size() == 1 ? " entry" : " entries"));
  }
  Vec2 v;
  for (std::size_t i = 0; i < 2; ++i) {
    v[static_cast<Eigen::Index>(i)] = quantity_from((*a)[i], element_location(t, (*a)[i], key, i), d).si;
  }
  return v;
}

Vec2 req_vec2(const Table& t, std::string_view key, Dimension d) {
  auto v = opt_vec2(t, key, d);
  if (!v) fail_missing(t, key, expected_vec2(d));
  return *v;
}

// A dimensionless value: a bare TOML number, never a string.
double req_number(const Table& t, std::string_view key, std::string_view example) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr) {
    fail_missing(t, key, "a bare number (no quotes, no unit) such as " + std::string(example));
  }
  if (n->is_string()) {
    const std::string& text = n->as_string()->get();
    const units::ParseResult r = units::parse_quantity(text);
    if (r.failure != units::ParseFailure::NoUnit && r.failure != units::ParseFailure::NoNumber &&
        r.failure != units::ParseFailure::Empty && r.failure != units::ParseFailure::NotFinite) {
      fail(key_location(t, key), "a unit on a dimensionless value: " + std::string(key) +
                                     " is a bare number (no quotes, no unit) such as " +
                                     std::string(example) + ", got " + quote(text));
    }
    fail(key_location(t, key), "wrong type: " + std::string(key) +
                                   " is a bare number (no quotes, no unit) such as " + std::string(example) +
                                   ", got " + describe(*n));
  }
  if (!n->is_number()) {
    fail(key_location(t, key),
         "wrong type: expected a bare number such as " + std::string(example) + ", got " + describe(*n));
  }
  const double x = n->value<double>().value_or(0.0);
  if (!std::isfinite(x)) {
    fail(key_location(t, key), "not a finite number: got " + describe(*n) +
                                   "; expected a bare number such as " + std::string(example));
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
// Input limits (docs/scenario-format.md, "Limits"; docs/errors.md). Each is far above any real
// case; they stop a typo or a generated file from exhausting memory or running for hours, with a
// message that names the limit, instead of a silent slowdown.
constexpr std::size_t kMaxVehicles = 64;            // [[vehicles]]
constexpr std::size_t kMaxEdrsPerVehicle = 64;      // [[vehicles.edrs]] of one vehicle
constexpr std::size_t kMaxEvidencePerKind = 1000;   // entries of each [[evidence.<kind>]]
constexpr std::size_t kMaxCrushStations = 100;      // depths C1..Cn of one crush profile
constexpr std::size_t kMaxRoadPolygons = 1000;      // [[road.zones]], and [[road.obstacles]]
constexpr std::size_t kMaxPolygonVertices = 1000;   // points of one zone or obstacle polygon
constexpr double kMaxTrajectoryTime_s = 3600.0;     // [trajectory] max_time
constexpr double kMinOutputInterval_s = 1e-4;       // [trajectory] output_interval

// ---------------------------------------------------------------------------------------------
// Tables and arrays of tables

std::optional<Table> opt_table(const Table& parent, std::string_view key, const std::string& header) {
  const toml::node* n = parent.node->get(key);
  if (n == nullptr) return std::nullopt;
  const toml::table* t = n->as_table();
  if (t == nullptr) {
    fail(key_location(parent, key), "wrong type: expected a table " + header + ", got " + describe(*n));
  }
  return Table{t, key_path(parent, key), header, parent.file};
}

// [[name]] arrays. An empty list is returned for a missing key; the caller decides whether one is
// required. More than max_count tables is refused at the first one over the limit.
std::vector<Table> array_of_tables(const Table& parent, std::string_view key, const std::string& header,
                                   std::size_t max_count = std::numeric_limits<std::size_t>::max()) {
  std::vector<Table> out;
  const toml::node* n = parent.node->get(key);
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  if (a == nullptr) {
    fail(key_location(parent, key),
         "wrong type: expected an array of tables, each written under " + header + ", got " + describe(*n));
  }
  if (a->size() > max_count) {
    fail(element_location(parent, (*a)[max_count], key, max_count),
         "too many " + header + " tables: " + std::to_string(a->size()) + " given, at most " +
             std::to_string(max_count) + " allowed (the input limit, docs/scenario-format.md)");
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = (*a)[i].as_table();
    if (t == nullptr) {
      fail(element_location(parent, (*a)[i], key, i),
           "wrong type: expected a table written under " + header + ", got " + describe((*a)[i]));
    }
    out.push_back(Table{t, key_path(parent, key) + "[" + std::to_string(i) + "]", header, parent.file});
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// [scenario]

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

// ---------------------------------------------------------------------------------------------
// [[vehicles]] and [[vehicles.edrs]]

constexpr std::array<std::string_view, 20> kVehicleKeys = {
    "id",         "name",           "weight",           "mass",        "front_axle_weight",
    "rear_axle_weight", "cg_to_front_axle", "length",   "width",       "wheelbase",
    "front_overhang",   "front_bumper_to_cg", "track_front", "track_rear", "cg_height",
    "yaw_inertia",      "edrs",           "wheels",      "outline",     "spec"};
constexpr std::array<std::string_view, 4> kWheelKeys = {"mode", "brake", "steer", "drag"};

// One wheel: "free", "locked", "gone", or { mode = "...", brake = 0.3, steer = "5 deg", drag = 0.1 }.
WheelDef read_wheel(const Table& wheels, std::string_view name) {
  const toml::node* n = wheels.node->get(name);
  if (n == nullptr) {
    fail_missing(wheels, name, "a wheel state: \"free\", \"locked\", \"gone\", or { mode = \"braked\", brake = 0.3 }");
  }
  WheelDef w;
  w.where = key_location(wheels, name);
  auto mode_of = [&](const std::string& m, const InputLocation& where) {
    if (m == "free") return WheelMode::FreeRolling;
    if (m == "braked") return WheelMode::Braked;
    if (m == "locked") return WheelMode::Locked;
    if (m == "gone") return WheelMode::Gone;
    fail(where, "invalid wheel mode " + quote(m) + ": expected one of \"free\", \"braked\", \"locked\", \"gone\"");
  };
  if (n->is_string()) {
    w.mode = mode_of(n->as_string()->get(), w.where);
    if (w.mode == WheelMode::Braked) {
      fail(w.where, "a braked wheel needs its brake fraction: write { mode = \"braked\", brake = 0.3 }");
    }
    return w;
  }
  if (!n->is_table()) {
    fail(w.where, "wrong type: expected a wheel state such as \"free\" or { mode = \"braked\", brake = 0.3 }, got " +
                      describe(*n));
  }
  const Table t{n->as_table(), key_path(wheels, name), std::string(name) + " = { ... }", wheels.file};
  check_keys(t, kWheelKeys);
  w.mode = mode_of(req_string(t, "mode", "braked"), key_location(t, "mode"));
  if (t.node->get("brake") != nullptr) {
    if (w.mode != WheelMode::Braked) fail(key_location(t, "brake"), "brake is only read with mode = \"braked\"");
    w.brake_fraction = req_number(t, "brake", "0.3");
    if (!(w.brake_fraction > 0.0 && w.brake_fraction <= 1.0)) {
      fail(key_location(t, "brake"), "brake must lie in (0, 1] (a fraction of the available friction), got " +
                                         number_text(w.brake_fraction));
    }
  } else if (w.mode == WheelMode::Braked) {
    fail_missing(t, "brake", "a bare number in (0, 1] such as 0.3 (a fraction of the available friction)");
  }
  if (auto q = opt_quantity(t, "steer", Dimension::Angle)) {
    if (std::abs(q->si) >= std::numbers::pi / 2) fail(q->where, "steer must lie within ±90 deg, got " + quote(q->text));
    w.steer_rad = q->si;
  }
  if (t.node->get("drag") != nullptr) {
    w.extra_drag = req_number(t, "drag", "0.2");
    if (w.extra_drag < 0.0) fail(key_location(t, "drag"), "drag must be >= 0, got " + number_text(w.extra_drag));
  }
  return w;
}
constexpr std::array<std::string_view, 6> kEdrKeys = {"id", "position", "axes", "mounting_yaw", "dv", "remark"};

EdrDef read_edr(const Table& t) {
  check_keys(t, kEdrKeys);
  EdrDef e;
  e.where = table_location(t);
  e.id = req_id(t, "id", "A");
  e.r_BA_m = req_vec2(t, "position", Dimension::Length);
  e.axes = req_choice(t, "axes", {"vehicle", "module"}) == "vehicle" ? EdrAxes::Vehicle : EdrAxes::Module;
  const toml::node* yaw = t.node->get("mounting_yaw");
  if (e.axes == EdrAxes::Module) {
    if (yaw == nullptr) {
      fail(key_location(t, "mounting_yaw"),
           "missing required key \"mounting_yaw\": axes = \"module\" needs the module's mounting yaw (its "
           "x axis measured from the vehicle's x axis towards its y axis), expected " +
               expected_quantity(Dimension::Angle));
    }
    e.mounting_yaw_rad = req_quantity(t, "mounting_yaw", Dimension::Angle).si;
    e.mounting_known = true;
  } else if (yaw != nullptr) {
    // A reading already in vehicle axes is not rotated; the module's orientation still matters to
    // an EDR error model and position uncertainty that act along the module's own axes.
    e.mounting_yaw_rad = req_quantity(t, "mounting_yaw", Dimension::Angle).si;
    e.mounting_known = true;
  }
  if (t.node->get("dv") == nullptr) {
    fail(key_location(t, "dv"), "missing EDR reading: EDR " + quote(e.id) + " needs dv, the recorded Δv, " +
                                    expected_vec2(Dimension::Speed));
  }
  e.dv_reading_mps = req_vec2(t, "dv", Dimension::Speed);
  e.remark = opt_string(t, "remark", "In trunk near impulse").value_or("");
  // x_B = cos·x_m − sin·y_m, y_B = sin·x_m + cos·y_m: the module's axes are B's axes yawed by
  // mounting_yaw; a reading in vehicle axes is taken as it is.
  const double yaw_reading = e.axes == EdrAxes::Module ? e.mounting_yaw_rad : 0.0;
  e.dv_A_B_mps = geom::rotate(geom::rot(yaw_reading), e.dv_reading_mps);
  return e;
}

// Mass, axle weights and the CG position, which constrain each other.
void read_mass_and_cg(const Table& t, VehicleDef& v, const Quantity& wheelbase) {
  const auto weight = opt_positive_quantity(t, "weight", Dimension::Force, "weight");
  const auto mass = opt_positive_quantity(t, "mass", Dimension::Mass, "mass");
  if (weight && mass) {
    fail(mass->where, "both weight " + quote(weight->text) + " and mass " + quote(mass->text) +
                          " given: give exactly one of them");
  }
  const auto front = opt_positive_quantity(t, "front_axle_weight", Dimension::Force, "front_axle_weight");
  const auto rear = opt_positive_quantity(t, "rear_axle_weight", Dimension::Force, "rear_axle_weight");
  const auto cg = opt_quantity(t, "cg_to_front_axle", Dimension::Length);
  if (front.has_value() != rear.has_value()) {
    const Quantity& given = front ? *front : *rear;
    const std::string missing = front ? "rear_axle_weight" : "front_axle_weight";
    fail(given.where, "axle weights come in pairs: " + given.where.key + " = " + quote(given.text) +
                          " is given but " + missing + " is missing (or give cg_to_front_axle instead)");
  }
  const bool axles = front.has_value();
  if (!weight && !mass && !axles) {
    fail(table_location(t), "missing mass in " + t.header +
                                ": give weight (such as \"2832 lbf\") or mass (such as "
                                "\"1284.6 kg\"), or both axle weights");
  }
  if (axles && cg) {
    fail(cg->where, "both the axle weights and cg_to_front_axle = " + quote(cg->text) +
                        " given: the CG position comes from exactly one of them");
  }
  if (!axles && !cg) {
    fail(table_location(t),
         "missing CG position in " + t.header +
             ": give front_axle_weight and rear_axle_weight (such as \"1806 lbf\" and \"1026 "
             "lbf\"), or cg_to_front_axle (such as \"38.76 in\")");
  }

  if (weight) {
    v.mass_kg = weight->si / geom::kStandardGravity_mps2;
  } else if (mass) {
    v.mass_kg = mass->si;
  } else {
    v.mass_kg = (front->si + rear->si) / geom::kStandardGravity_mps2;
  }

  if (axles) {
    const double sum_N = front->si + rear->si;
    const double mass_from_axles = sum_N / geom::kStandardGravity_mps2;
    if ((weight || mass) && std::abs(mass_from_axles - v.mass_kg) > 0.01 * v.mass_kg) {
      const Quantity& total = weight ? *weight : *mass;
      fail(front->where, "inconsistent axle weights: front_axle_weight " + quote(front->text) +
                             " + rear_axle_weight " + quote(rear->text) + " differ from " +
                             (weight ? "weight " : "mass ") + quote(total.text) + " by " +
                             percent_text(std::abs(mass_from_axles - v.mass_kg) / v.mass_kg) +
                             "; they must agree within 1 %");
    }
    v.front_axle_weight_N = front->si;
    v.rear_axle_weight_N = rear->si;
    v.cg_to_front_axle_m = wheelbase.si * rear->si / sum_N;  // a = WB·W_rear/W
  } else {
    if (!(cg->si >= 0.0 && cg->si <= wheelbase.si)) {
      fail(cg->where, "CG outside the wheelbase: cg_to_front_axle " + quote(cg->text) +
                          " must lie between 0 and the wheelbase " + quote(wheelbase.text));
    }
    v.cg_to_front_axle_m = cg->si;
  }
}

std::vector<Vec2> req_polygon(const Table& t, std::string_view key);

// `spec = "<id>"`: the entry's values enter the vehicle's own table `node` (the document's, so that
// the file's values keep their lines) under the keys the file leaves out (scenario/vehicle_spec.h).
std::optional<SpecProvenance> fill_from_spec(const Table& t, toml::table& node, const specs::SpecTable& table) {
  if (t.node->get("spec") == nullptr) return std::nullopt;
  check_keys(t, kVehicleKeys);
  const std::string id = req_id(t, "spec", "V162");
  SpecFill fill = spec_fill(table, id, [&](std::string_view k) { return t.node->get(k) != nullptr; }, key_location(t, "spec"));
  for (const auto& [key, text] : fill.values) node.insert(key, text);
  return std::move(fill.provenance);
}

VehicleDef read_vehicle(const Table& t) {
  check_keys(t, kVehicleKeys);
  VehicleDef v;
  v.where = table_location(t);
  v.id = req_id(t, "id", "chevy");
  v.name = req_text(t, "name", "1998 Chevrolet Malibu LS");

  const Quantity length = positive_quantity(t, "length", Dimension::Length, "length");
  const Quantity wheelbase = positive_quantity(t, "wheelbase", Dimension::Length, "wheelbase");
  if (!(wheelbase.si < length.si)) {
    fail(wheelbase.where,
         "wheelbase " + quote(wheelbase.text) + " must be shorter than the length " + quote(length.text));
  }
  v.length_m = length.si;
  v.wheelbase_m = wheelbase.si;
  read_mass_and_cg(t, v, wheelbase);

  const auto overhang = opt_positive_quantity(t, "front_overhang", Dimension::Length, "front_overhang");
  const auto fb = opt_positive_quantity(t, "front_bumper_to_cg", Dimension::Length, "front_bumper_to_cg");
  if (overhang && fb) {
    fail(fb->where, "both front_overhang " + quote(overhang->text) + " and front_bumper_to_cg " +
                        quote(fb->text) + " given: give at most one of them");
  }
  if (overhang || fb) {
    const Quantity& given = overhang ? *overhang : *fb;
    const double fb_m = overhang ? overhang->si + v.cg_to_front_axle_m : fb->si;
    if (!(fb_m < length.si)) {
      fail(given.where, "the front bumper is not within the vehicle: front bumper to CG (from " +
                            given.where.key + " " + quote(given.text) + ") must be less than the length " +
                            quote(length.text));
    }
    // The axles lie between the bumpers: a front bumper behind the front axle, or a rear bumper
    // ahead of the rear axle, is a typing error in one of the lengths.
    if (!(fb_m > v.cg_to_front_axle_m)) {
      fail(given.where,
           "front_bumper_to_cg " + quote(given.text) +
               " puts the front bumper behind the front axle: it must exceed the CG-to-front-axle "
               "distance");
    }
    if (!(length.si - fb_m > wheelbase.si - v.cg_to_front_axle_m)) {
      fail(given.where, given.where.key + " " + quote(given.text) + " with length " + quote(length.text) +
                            " puts the rear bumper ahead of the rear axle");
    }
    v.front_bumper_to_cg_m = fb_m;
  }

  const auto width = opt_positive_quantity(t, "width", Dimension::Length, "width");
  if (width) v.width_m = width->si;
  for (const std::string_view key : {"track_front", "track_rear"}) {
    const auto track = opt_positive_quantity(t, key, Dimension::Length, key);
    if (!track) continue;
    if (width && track->si > width->si) {
      fail(track->where,
           std::string(key) + " " + quote(track->text) + " must not exceed the width " + quote(width->text));
    }
    (key == "track_front" ? v.track_front_m : v.track_rear_m) = track->si;
  }
  const auto h = opt_positive_quantity(t, "cg_height", Dimension::Length, "cg_height");
  if (h) v.cg_height_m = h->si;
  if (t.node->get("outline") != nullptr) {
    v.outline_B_m = req_polygon(t, "outline");
    v.outline_where = key_location(t, "outline");
  }

  const toml::node* inertia = t.node->get("yaw_inertia");
  if (inertia == nullptr) {
    fail_missing(t, "yaw_inertia",
                 expected_quantity(Dimension::YawInertia) +
                     ", or the string \"estimate\" to use I = 0.1478·m·OL·WB (MacInnis et al.)");
  }
  if (!(inertia->is_string() && inertia->as_string()->get() == "estimate")) {
    v.yaw_inertia_kgm2 = positive_quantity(t, "yaw_inertia", Dimension::YawInertia, "yaw_inertia").si;
  }

  for (const Table& et : array_of_tables(t, "edrs", "[[vehicles.edrs]]", kMaxEdrsPerVehicle)) {
    EdrDef e = read_edr(et);
    for (const EdrDef& other : v.edrs) {
      if (other.id == e.id) {
        fail(key_location(et, "id"), "duplicate EDR id " + quote(e.id) + " in vehicle " + quote(v.id) +
                                         ": already used at line " + std::to_string(other.where.line) +
                                         "; EDR ids must be unique within a vehicle");
      }
    }
    v.edrs.push_back(std::move(e));
  }
  if (auto wt = opt_table(t, "wheels", "[vehicles.wheels]")) {
    check_keys(*wt, kWheelNames);
    std::array<WheelDef, 4> wheels;
    for (std::size_t i = 0; i < 4; ++i) wheels[i] = read_wheel(*wt, kWheelNames[i]);
    v.wheels = wheels;
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// References to vehicles

std::string req_vehicle_ref(const Table& t, std::string_view key, const Scenario& s) {
  const std::string id = req_string(t, key, s.vehicles.front().id);
  if (find_vehicle(s, id) != nullptr) return id;
  std::vector<std::string> ids;
  for (const VehicleDef& v : s.vehicles) ids.push_back(v.id);
  std::string message = "unknown vehicle " + quote(id) +
                        ": expected the id of a [[vehicles]] entry, one of " + join_quoted(ids);
  const std::string suggestion = closest(id, ids);
  if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
  fail(key_location(t, key), message);
}

// ---------------------------------------------------------------------------------------------
// [impact]

constexpr std::array<std::string_view, 16> kImpactKeys = {
    "vehicle_1",   "vehicle_2",   "centroid_1",  "centroid_2", "heading_2_in_1", "restitution",
    "at_rest",     "departure_1", "departure_2", "model",      "impulse_ratio",  "friction",
    "normal",      "motion_1",    "motion_2",    "object"};
constexpr std::array<std::string_view, 7> kObjectKeys = {"name", "kind", "line", "center", "diameter", "polygon",
                                                         "obstacle"};
constexpr std::array<std::string_view, 5> kMotionKeys = {"position", "heading", "speed", "velocity", "yaw_rate"};
constexpr std::array<std::string_view, 2> kCrushRefKeys = {"crush", "point"};

// An impulse centroid: a vehicle-frame 2-vector, or { crush = "<label>", point = "max_crush" |
// "centroid" } naming one of the vehicle's crush profiles (checked once the evidence is read).
void read_centroid(const Table& t, std::string_view key, Vec2& r_P, std::optional<CrushReference>& ref) {
  const toml::node* n = t.node->get(key);
  if (n != nullptr && n->is_table()) {
    const Table rt{n->as_table(), key_path(t, key), std::string(key) + " = { crush = ..., point = ... }", t.file};
    check_keys(rt, kCrushRefKeys);
    CrushReference c;
    c.where = key_location(t, key);
    c.label = req_text(rt, "crush", "contact damage only");
    const std::string point = req_choice(rt, "point", {"max_crush", "centroid"});
    c.point = point == "max_crush" ? CrushPoint::MaxCrush : CrushPoint::Centroid;
    ref = c;
    return;
  }
  if (n != nullptr && !n->is_array()) {
    fail(key_location(t, key), "wrong type: expected " + expected_vec2(Dimension::Length) +
                                   " or a crush reference { crush = \"<label>\", point = \"max_crush\" }, got " +
                                   describe(*n));
  }
  r_P = req_vec2(t, key, Dimension::Length);
}

MotionDef read_motion(const Table& t, bool position_required) {
  check_keys(t, kMotionKeys);
  MotionDef m;
  m.where = table_location(t);
  m.position_W_m = position_required ? req_vec2(t, "position", Dimension::Length)
                                     : opt_vec2(t, "position", Dimension::Length);
  m.heading_rad = req_quantity(t, "heading", Dimension::Angle).si;
  const auto speed = opt_quantity(t, "speed", Dimension::Speed);
  const auto velocity = opt_vec2(t, "velocity", Dimension::Speed);
  if (speed && velocity) {
    fail(key_location(t, "velocity"), "both speed and velocity are given: expected one of them (speed along the "
                                      "heading, or velocity = [X, Y] in the earth frame)");
  }
  if (!speed && !velocity) {
    fail_missing(t, "speed", "a speed along the heading such as \"27 mph\", or velocity = [\"X\", \"Y\"]");
  }
  if (speed) {
    require_non_negative(*speed, "speed");
    m.v_W_mps = speed->si * geom::direction(m.heading_rad);
  } else {
    m.v_W_mps = *velocity;
  }
  m.yaw_rate_radps = req_quantity(t, "yaw_rate", Dimension::AngularRate).si;
  return m;
}

std::vector<Vec2> req_polygon(const Table& t, std::string_view key);

// The impulse model's keys, the same for two vehicles and for a fixed object: restitution, model,
// impulse_ratio, friction, normal.
void read_impulse_model(const Table& t, ImpactDef& im) {
  im.restitution = req_number(t, "restitution", "0.15");
  if (!(im.restitution >= 0.0 && im.restitution <= 1.0)) {
    fail(key_location(t, "restitution"),
         "restitution must lie in [0, 1], got " + number_text(im.restitution));
  }
  if (t.node->get("model") != nullptr) {
    const std::string m = req_choice(t, "model", {"full", "ratio", "isotropic"});
    im.model = m == "full" ? ImpactModel::FullImpact
               : m == "ratio" ? ImpactModel::GivenRatio
                              : ImpactModel::Isotropic;
  }
  if (t.node->get("impulse_ratio") != nullptr) {
    if (im.model != ImpactModel::GivenRatio) {
      fail(key_location(t, "impulse_ratio"), "impulse_ratio is only read with model = \"ratio\"");
    }
    im.impulse_ratio = req_number(t, "impulse_ratio", "0.3");
  } else if (im.model == ImpactModel::GivenRatio) {
    fail_missing(t, "impulse_ratio", "a bare number P_t/P_n such as 0.3 (model = \"ratio\")");
  }
  if (const toml::node* f = t.node->get("friction")) {
    if (f->is_string() && f->as_string()->get() == "none") {
      im.friction_cap = std::numeric_limits<double>::infinity();
    } else if (f->is_string()) {
      fail(key_location(t, "friction"), "invalid value " + quote(f->as_string()->get()) +
                                            ": expected a bare number >= 0 such as 0.6, or \"none\" for no cap");
    } else {
      const double mu = req_number(t, "friction", "0.6");
      if (mu < 0.0) fail(key_location(t, "friction"), "friction must be >= 0, got " + number_text(mu));
      im.friction_cap = mu;
    }
  }
  if (auto q = opt_quantity(t, "normal", Dimension::Angle)) im.normal_in_1_rad = q->si;
}

// [impact.object]: a wall (two points of its face line), a pole (centre and diameter) or a convex
// polygon (given, or the name of a [[road.obstacles]] entry, resolved once [road] is read).
FixedObjectDef read_object(const Table& t) {
  check_keys(t, kObjectKeys);
  FixedObjectDef o;
  o.where = table_location(t);
  o.name = req_text(t, "name", "rigid barrier");
  const std::string kind = req_choice(t, "kind", {"wall", "pole", "polygon"});
  o.kind = kind == "wall" ? FixedObjectKind::Wall : kind == "pole" ? FixedObjectKind::Pole : FixedObjectKind::Polygon;
  // Each kind reads its own keys; another kind's key is a mistake to point out, not to ignore.
  const std::array<std::pair<std::string_view, FixedObjectKind>, 5> own = {
      {{"line", FixedObjectKind::Wall},
       {"center", FixedObjectKind::Pole},
       {"diameter", FixedObjectKind::Pole},
       {"polygon", FixedObjectKind::Polygon},
       {"obstacle", FixedObjectKind::Polygon}}};
  for (const auto& [k, of] : own) {
    if (t.node->get(k) != nullptr && of != o.kind) {
      fail(key_location(t, k), std::string(k) + " is not read for kind = " + quote(kind) +
                                   ": a wall takes line, a pole center and diameter, a polygon polygon or obstacle");
    }
  }
  switch (o.kind) {
    case FixedObjectKind::Wall: {
      const toml::node* n = t.node->get("line");
      if (n == nullptr) fail_missing(t, "line", "two [x, y] points of the wall's face such as [[\"0 m\", \"0 m\"], [\"0 m\", \"10 m\"]]");
      const toml::array* a = n->as_array();
      if (a == nullptr || a->size() != 2) {
        fail(key_location(t, "line"), "expected two [x, y] points of the wall's face, got " +
                                          (a == nullptr ? describe(*n) : "an array of " + std::to_string(a->size())));
      }
      Vec2 p[2];
      for (std::size_t i = 0; i < 2; ++i) {
        const toml::array* pt = (*a)[i].as_array();
        const InputLocation where = element_location(t, (*a)[i], "line", i);
        if (pt == nullptr || pt->size() != 2) fail(where, "expected a point [\"x\", \"y\"] of two lengths, got " + describe((*a)[i]));
        for (std::size_t k = 0; k < 2; ++k) {
          InputLocation w = where;
          w.key += "[" + std::to_string(k) + "]";
          p[i][static_cast<Eigen::Index>(k)] = quantity_from((*pt)[k], w, Dimension::Length).si;
        }
      }
      if ((p[1] - p[0]).norm() < 1e-3) {
        fail(key_location(t, "line"), "the two points of the wall's line are " + number_text((p[1] - p[0]).norm()) +
                                          " m apart: expected two distinct points (at least 1 mm apart)");
      }
      o.a_W_m = p[0];
      o.b_W_m = p[1];
      break;
    }
    case FixedObjectKind::Pole: {
      o.center_W_m = req_vec2(t, "center", Dimension::Length);
      const Quantity d = req_quantity(t, "diameter", Dimension::Length);
      require_positive(d, "diameter");
      o.diameter_m = d.si;
      break;
    }
    case FixedObjectKind::Polygon: {
      const bool given = t.node->get("polygon") != nullptr, named = t.node->get("obstacle") != nullptr;
      if (given == named) {
        fail(key_location(t, given ? "obstacle" : "polygon"),
             given ? "both polygon and obstacle are given: expected one of them"
                   : "missing key: a polygon object needs polygon = [[x, y], ...] (earth frame) or obstacle = \"<name of a "
                     "[[road.obstacles]] entry>\"");
      }
      if (given) o.polygon_W_m = req_polygon(t, "polygon");
      if (named) o.obstacle = req_text(t, "obstacle", "bridge pier");
      break;
    }
  }
  return o;
}

// The keys that name the second vehicle's side of the impact; none of them is read with an object.
constexpr std::array<std::string_view, 7> kSecondVehicleKeys = {"vehicle_2",   "centroid_2",  "heading_2_in_1", "motion_2",
                                                                "departure_1", "departure_2", "at_rest"};

ImpactDef read_impact(const Table& t, const Scenario& s) {
  check_keys(t, kImpactKeys);
  ImpactDef im;
  im.where = table_location(t);
  im.vehicle_1 = req_vehicle_ref(t, "vehicle_1", s);
  if (auto ot = opt_table(t, "object", "[impact.object]")) {
    for (std::string_view k : kSecondVehicleKeys) {
      if (t.node->get(k) != nullptr) {
        fail(key_location(t, k), std::string(k) +
                                     " is not read with [impact.object]: an impact with a fixed object has one vehicle "
                                     "(vehicle_1, centroid_1, motion_1) and the object");
      }
    }
    im.object = read_object(*ot);
    im.centroid_1_given = t.node->get("centroid_1") != nullptr;
    if (im.centroid_1_given) read_centroid(t, "centroid_1", im.r_1P_m, im.centroid_1_crush);
    im.centroids_resolved = !im.centroid_1_crush;
    read_impulse_model(t, im);
    if (auto mt = opt_table(t, "motion_1", "[impact.motion_1]")) im.motion_1 = read_motion(*mt, true);
    return im;
  }
  im.vehicle_2 = req_vehicle_ref(t, "vehicle_2", s);
  if (im.vehicle_1 == im.vehicle_2) {
    fail(key_location(t, "vehicle_2"),
         "vehicle_2 " + quote(im.vehicle_2) +
             " is the same as vehicle_1: an impact needs two different vehicles");
  }
  read_centroid(t, "centroid_1", im.r_1P_m, im.centroid_1_crush);
  read_centroid(t, "centroid_2", im.r_2P_m, im.centroid_2_crush);
  im.centroids_resolved = !im.centroid_1_crush && !im.centroid_2_crush;
  read_impulse_model(t, im);
  if (t.node->get("at_rest") != nullptr) {
    const std::string id = req_vehicle_ref(t, "at_rest", s);
    if (id != im.vehicle_1 && id != im.vehicle_2) {
      fail(key_location(t, "at_rest"), "at_rest " + quote(id) + " is not in the impact: expected vehicle_1 " +
                                           quote(im.vehicle_1) + " or vehicle_2 " + quote(im.vehicle_2));
    }
    im.at_rest = id;
  }
  if (auto q = opt_quantity(t, "departure_1", Dimension::Angle)) im.departure_1_rad = q->si;
  if (auto q = opt_quantity(t, "departure_2", Dimension::Angle)) im.departure_2_rad = q->si;

  if (auto mt = opt_table(t, "motion_1", "[impact.motion_1]")) im.motion_1 = read_motion(*mt, true);
  if (auto mt = opt_table(t, "motion_2", "[impact.motion_2]")) im.motion_2 = read_motion(*mt, false);

  // The relative heading: given, from the two motions, or both (then they must agree).
  const auto given = opt_quantity(t, "heading_2_in_1", Dimension::Angle);
  if (im.motion_1 && im.motion_2) {
    const double derived = im.motion_2->heading_rad - im.motion_1->heading_rad;
    if (given && std::abs(std::remainder(given->si - derived, 2.0 * std::numbers::pi)) > 0.5 * std::numbers::pi / 180.0) {
      fail(key_location(t, "heading_2_in_1"),
           "heading_2_in_1 " + quote(given->text) + " disagrees with the motions' headings (motion_2.heading - "
           "motion_1.heading = " + number_text(derived * 180.0 / std::numbers::pi) + " deg) by more than 0.5 deg");
    }
    im.heading_2_in_1_rad = given ? given->si : derived;
  } else if (given) {
    im.heading_2_in_1_rad = given->si;
  } else {
    fail_missing(t, "heading_2_in_1",
                 expected_quantity(Dimension::Angle) + " (or both [impact.motion_1] and [impact.motion_2] with headings)");
  }
  return im;
}

// A crush reference must name a crush profile of its own vehicle.
void check_crush_reference(const std::optional<CrushReference>& ref, const std::string& vehicle, const Scenario& s) {
  if (!ref) return;
  std::vector<std::string> labels;
  for (const auto& c : s.evidence.crush_profiles) {
    if (c.vehicle != vehicle) continue;
    if (c.label == ref->label) return;
    labels.push_back(c.label);
  }
  fail(ref->where, "no crush profile labelled " + quote(ref->label) + " on vehicle " + quote(vehicle) +
                       (labels.empty() ? std::string(": it has no [[evidence.crush]] entries")
                                       : ": expected one of " + join_quoted(labels)));
}

// ---------------------------------------------------------------------------------------------
// [evidence]

constexpr std::array<std::string_view, 5> kEvidenceKeys = {"impact_speed", "rest", "accelerometer",
                                                           "yaw_rate", "crush"};
constexpr std::array<std::string_view, 3> kImpactSpeedKeys = {"vehicle", "speed", "source"};
constexpr std::array<std::string_view, 6> kRestKeys = {"vehicle", "source",   "position",
                                                       "heading", "rotation", "cg_displacement"};
constexpr std::array<std::string_view, 7> kAccelKeys = {"id", "vehicle",     "position", "frame",
                                                        "dv", "uncertainty", "source"};
constexpr std::array<std::string_view, 5> kYawRateKeys = {"vehicle", "source", "peak", "pulse_rotation",
                                                          "total_rotation"};
constexpr std::array<std::string_view, 7> kCrushKeys = {"vehicle", "label",  "side",  "length",
                                                        "offset",  "depths", "source"};

constexpr std::string_view kSourceExample = "VBox Sport, 20 Hz GPS";

void read_evidence(const Table& t, Scenario& s) {
  check_keys(t, kEvidenceKeys);
  Evidence& ev = s.evidence;

  for (const Table& et : array_of_tables(t, "impact_speed", "[[evidence.impact_speed]]", kMaxEvidencePerKind)) {
    check_keys(et, kImpactSpeedKeys);
    ImpactSpeedEvidence e;
    e.where = table_location(et);
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    const Quantity q = req_quantity(et, "speed", Dimension::Speed);
    require_non_negative(q, "an impact speed");
    e.speed_mps = q.si;
    e.source = req_text(et, "source", kSourceExample);
    ev.impact_speeds.push_back(std::move(e));
  }

  for (const Table& et : array_of_tables(t, "rest", "[[evidence.rest]]", kMaxEvidencePerKind)) {
    check_keys(et, kRestKeys);
    RestEvidence e;
    e.where = table_location(et);
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    e.position_W_m = opt_vec2(et, "position", Dimension::Length);
    if (auto q = opt_quantity(et, "heading", Dimension::Angle)) e.heading_rad = q->si;
    if (auto q = opt_quantity(et, "cg_displacement", Dimension::Length)) {
      require_non_negative(*q, "cg_displacement");
      e.cg_displacement_m = q->si;
    }
    if (auto q = opt_quantity(et, "rotation", Dimension::Angle)) e.rotation_rad = q->si;
    if (!e.position_W_m && !e.heading_rad && !e.cg_displacement_m && !e.rotation_rad) {
      fail(table_location(et),
           "a rest position says nothing: give at least one of position (earth frame [X, Y]), "
           "heading, cg_displacement, rotation");
    }
    e.source = req_text(et, "source", "total station survey");
    ev.rests.push_back(std::move(e));
  }

  for (const Table& et : array_of_tables(t, "accelerometer", "[[evidence.accelerometer]]", kMaxEvidencePerKind)) {
    check_keys(et, kAccelKeys);
    AccelerometerEvidence e;
    e.where = table_location(et);
    e.id = req_id(et, "id", "cg");
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    for (const AccelerometerEvidence& other : ev.accelerometers) {
      if (other.vehicle == e.vehicle && other.id == e.id) {
        fail(key_location(et, "id"), "duplicate accelerometer id " + quote(e.id) + " in vehicle " +
                                         quote(e.vehicle) + ": already used at line " +
                                         std::to_string(other.where.line));
      }
    }
    e.r_BA_m = req_vec2(et, "position", Dimension::Length);
    e.frame =
        req_choice(et, "frame", {"local", "global"}) == "local" ? AccelFrame::Local : AccelFrame::Global;
    e.dv_mps = req_vec2(et, "dv", Dimension::Speed);
    if (auto u = opt_vec2(et, "uncertainty", Dimension::Speed)) {
      for (Eigen::Index i = 0; i < 2; ++i) {
        if (!((*u)[i] >= 0.0)) {
          const toml::node& n = (*et.node->get("uncertainty")->as_array())[static_cast<std::size_t>(i)];
          fail(element_location(et, n, "uncertainty", static_cast<std::size_t>(i)),
               "an uncertainty (±) must be zero or positive, got " + describe(n));
        }
      }
      e.dv_uncertainty_mps = *u;
    }
    e.source = req_text(et, "source", "laboratory accelerometer at the CG");
    ev.accelerometers.push_back(std::move(e));
  }

  for (const Table& et : array_of_tables(t, "yaw_rate", "[[evidence.yaw_rate]]", kMaxEvidencePerKind)) {
    check_keys(et, kYawRateKeys);
    YawRateEvidence e;
    e.where = table_location(et);
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    if (auto q = opt_quantity(et, "peak", Dimension::AngularRate)) e.peak_radps = q->si;
    if (auto q = opt_quantity(et, "pulse_rotation", Dimension::Angle)) e.pulse_rotation_rad = q->si;
    if (auto q = opt_quantity(et, "total_rotation", Dimension::Angle)) e.total_rotation_rad = q->si;
    if (!e.peak_radps && !e.pulse_rotation_rad && !e.total_rotation_rad) {
      fail(table_location(et),
           "a yaw-rate record says nothing: give at least one of peak (such as \"204.5 deg/s\"), "
           "pulse_rotation, total_rotation (such as \"12.3 deg\")");
    }
    e.source = req_text(et, "source", "rate gyro");
    ev.yaw_rates.push_back(std::move(e));
  }

  for (const Table& et : array_of_tables(t, "crush", "[[evidence.crush]]", kMaxEvidencePerKind)) {
    check_keys(et, kCrushKeys);
    CrushProfileEvidence e;
    e.where = table_location(et);
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    e.label = req_text(et, "label", "contact damage only");
    const std::string side = req_choice(et, "side", {"front", "rear", "left", "right"});
    e.side = side == "front"  ? Side::Front
             : side == "rear" ? Side::Rear
             : side == "left" ? Side::Left
                              : Side::Right;
    e.length_m = positive_quantity(et, "length", Dimension::Length, "the crush length L").si;
    e.offset_m = req_quantity(et, "offset", Dimension::Length).si;
    const toml::node* dn = et.node->get("depths");
    const std::string expected_depths =
        "an array of n >= 2 crush depths [C1, ..., Cn] such as [\"13.0 in\", \"16.5 in\", \"8.0 in\"] "
        "(accepted units: " +
        units::accepted_units(Dimension::Length) + ")";
    if (dn == nullptr) fail_missing(et, "depths", expected_depths);
    const toml::array* da = dn->as_array();
    if (da == nullptr) {
      fail(key_location(et, "depths"), "wrong type: expected " + expected_depths + ", got " + describe(*dn));
    }
    if (da->size() < 2) {
      fail(key_location(et, "depths"),
           "too few depths: expected " + expected_depths + ", got " + std::to_string(da->size()));
    }
    if (da->size() > kMaxCrushStations) {
      fail(key_location(et, "depths"), "too many depths: " + std::to_string(da->size()) + " given, at most " +
                                           std::to_string(kMaxCrushStations) +
                                           " stations allowed (the input limit, docs/scenario-format.md)");
    }
    for (std::size_t i = 0; i < da->size(); ++i) {
      const Quantity c =
          quantity_from((*da)[i], element_location(et, (*da)[i], "depths", i), Dimension::Length);
      require_non_negative(c, "a crush depth");
      e.depths_m.push_back(c.si);
    }
    e.source = req_text(et, "source", "hand measurements");
    ev.crush_profiles.push_back(std::move(e));
  }
}

// ---------------------------------------------------------------------------------------------
// [road] and [trajectory]

constexpr std::array<std::string_view, 3> kRoadKeys = {"friction", "zones", "obstacles"};
constexpr std::array<std::string_view, 3> kZoneKeys = {"name", "friction", "polygon"};
constexpr std::array<std::string_view, 2> kObstacleKeys = {"name", "polygon"};
constexpr std::array<std::string_view, 10> kTrajectoryKeys = {
    "tire_model", "load_transfer", "alpha_max", "cornering_stiffness", "rolling_resistance",
    "slip_speed_scale", "rtol", "atol", "max_time", "output_interval"};

double friction_value(const Table& t, std::string_view key) {
  const double mu = req_number(t, key, "0.75");
  if (!(mu > 0.0 && mu <= 2.0)) {
    fail(key_location(t, key), std::string(key) + " must lie in (0, 2] (a tire-road friction coefficient), got " +
                                   number_text(mu));
  }
  return mu;
}

// A polygon: an array of at least 3 [x, y] points, lengths (earth frame for zones and obstacles,
// vehicle frame for a vehicle's outline).
std::vector<Vec2> req_polygon(const Table& t, std::string_view key) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr) fail_missing(t, key, "an array of [x, y] points such as [[\"0 m\", \"0 m\"], [\"10 m\", \"0 m\"], [\"10 m\", \"5 m\"]]");
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() < 3) {
    fail(key_location(t, key), "expected a polygon of at least 3 [x, y] points, got " +
                                   (a == nullptr ? describe(*n) : "an array of " + std::to_string(a->size())));
  }
  if (a->size() > kMaxPolygonVertices) {
    fail(key_location(t, key), "too many polygon points: " + std::to_string(a->size()) + " given, at most " +
                                   std::to_string(kMaxPolygonVertices) +
                                   " allowed (the input limit, docs/scenario-format.md)");
  }
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::array* pt = (*a)[i].as_array();
    const InputLocation where = element_location(t, (*a)[i], key, i);
    if (pt == nullptr || pt->size() != 2) {
      fail(where, "expected a point [\"x\", \"y\"] of two lengths, got " + describe((*a)[i]));
    }
    Vec2 v;
    for (std::size_t k = 0; k < 2; ++k) {
      InputLocation w = where;
      w.key += "[" + std::to_string(k) + "]";
      v[static_cast<Eigen::Index>(k)] = quantity_from((*pt)[k], w, Dimension::Length).si;
    }
    out.push_back(v);
  }
  return out;
}

RoadDef read_road(const Table& t) {
  check_keys(t, kRoadKeys);
  RoadDef r;
  r.where = table_location(t);
  r.friction = friction_value(t, "friction");
  for (const Table& zt : array_of_tables(t, "zones", "[[road.zones]]", kMaxRoadPolygons)) {
    check_keys(zt, kZoneKeys);
    FrictionZoneDef z;
    z.where = table_location(zt);
    z.name = req_text(zt, "name", "grass verge");
    z.friction = friction_value(zt, "friction");
    z.polygon_W_m = req_polygon(zt, "polygon");
    r.zones.push_back(std::move(z));
  }
  for (const Table& ot : array_of_tables(t, "obstacles", "[[road.obstacles]]", kMaxRoadPolygons)) {
    check_keys(ot, kObstacleKeys);
    ObstacleDef o;
    o.where = table_location(ot);
    o.name = req_text(ot, "name", "utility pole");
    o.polygon_W_m = req_polygon(ot, "polygon");
    r.obstacles.push_back(std::move(o));
  }
  return r;
}

TrajectorySettings read_trajectory(const Table& t) {
  check_keys(t, kTrajectoryKeys);
  TrajectorySettings ts;
  ts.where = table_location(t);
  if (t.node->get("tire_model") != nullptr) {
    ts.tire_model = req_choice(t, "tire_model", {"linear", "brush"}) == "linear" ? TireModel::LinearSaturating
                                                                               : TireModel::Brush;
  }
  if (const toml::node* n = t.node->get("load_transfer")) {
    if (!n->is_boolean()) fail(key_location(t, "load_transfer"), "wrong type: expected true or false, got " + describe(*n));
    ts.load_transfer = n->as_boolean()->get();
  }
  auto positive_number = [&](std::string_view key, std::string_view example, std::optional<double>& out) {
    if (t.node->get(key) == nullptr) return;
    const double x = req_number(t, key, example);
    if (!(x > 0.0)) fail(key_location(t, key), std::string(key) + " must be > 0, got " + number_text(x));
    out = x;
  };
  positive_number("cornering_stiffness", "17", ts.cornering_stiffness_per_load);
  positive_number("rtol", "1e-6", ts.rtol);
  positive_number("atol", "1e-8", ts.atol);
  if (t.node->get("rolling_resistance") != nullptr) {
    const double fr = req_number(t, "rolling_resistance", "0.01");
    if (!(fr >= 0.0 && fr < 0.5)) fail(key_location(t, "rolling_resistance"), "rolling_resistance must lie in [0, 0.5), got " + number_text(fr));
    ts.rolling_resistance = fr;
  }
  if (auto q = opt_positive_quantity(t, "alpha_max", Dimension::Angle, "alpha_max")) ts.alpha_max_rad = q->si;
  if (auto q = opt_positive_quantity(t, "slip_speed_scale", Dimension::Speed, "slip_speed_scale")) ts.slip_speed_scale_mps = q->si;
  if (auto q = opt_positive_quantity(t, "max_time", Dimension::Time, "max_time")) {
    if (q->si > kMaxTrajectoryTime_s) {
      fail(q->where, "max_time must be at most 3600 s (the input limit; a vehicle comes to rest within seconds), got " +
                         quote(q->text));
    }
    ts.max_time_s = q->si;
  }
  if (auto q = opt_positive_quantity(t, "output_interval", Dimension::Time, "output_interval")) {
    if (q->si < kMinOutputInterval_s) {
      fail(q->where, "output_interval must be at least 0.1 ms (the input limit; the path is sampled for pictures "
                     "and video, not for the integrator), got " + quote(q->text));
    }
    ts.output_interval_s = q->si;
  }
  return ts;
}

// ---------------------------------------------------------------------------------------------
// [uncertainty]: the Monte Carlo inputs and the Δv corridor (docs/scenario-format.md)

constexpr std::array<std::string_view, 4> kUncertaintyKeys = {"trials", "inputs", "corridor", "cuts"};
constexpr std::array<std::string_view, 10> kUncertainInputKeys = {
    "target", "distribution", "plus_minus", "plus_minus_percent", "range",
    "sigma",  "sigma_percent", "truncate",  "axes",               "basis"};
constexpr std::array<std::string_view, 6> kCorridorKeys = {"model",         "threshold",     "offset",
                                                           "lower_percent", "upper_percent", "components"};
constexpr double kMinTruncateSigma = 1.0;
constexpr double kMaxTruncateSigma = 10.0;

// A dimensionless number from its node (the node-level form of req_number).
double bare_number_from(const toml::node& n, const InputLocation& where, std::string_view example) {
  if (n.is_string()) {
    fail(where, "wrong type: expected a bare number (no quotes, no unit) such as " + std::string(example) +
                    ", got " + describe(n));
  }
  if (!n.is_number()) {
    fail(where, "wrong type: expected a bare number such as " + std::string(example) + ", got " + describe(n));
  }
  const double x = n.value<double>().value_or(0.0);
  if (!std::isfinite(x)) {
    fail(where, "not a finite number: got " + describe(n) + "; expected a bare number such as " + std::string(example));
  }
  return x;
}

// What a target is: its kind, the vehicle and EDR it names, and the dimension of its offsets.
struct TargetInfo {
  UncertainTarget kind = UncertainTarget::Heading2In1;
  std::string vehicle;
  std::string edr;
  int components = 1;
  Dimension dimension = Dimension::Angle;
  const EdrDef* edr_def = nullptr;
};

std::vector<std::string> split_dots(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = s.find('.', start);
    parts.push_back(s.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

TargetInfo read_target(const Table& t, const Scenario& s, std::string& text) {
  text = req_string(t, "target", "impact.heading_2_in_1");
  const InputLocation where = key_location(t, "target");
  // Every target this scenario offers, for the message and the "did you mean".
  std::vector<std::string> valid;
  if (s.impact) {
    for (const char* k : {"impact.heading_2_in_1", "impact.restitution", "impact.centroid_1", "impact.centroid_2"}) {
      valid.push_back(k);
    }
    for (const VehicleDef& v : s.vehicles) {
      if (v.id != s.impact->vehicle_1 && v.id != s.impact->vehicle_2) continue;
      valid.push_back("vehicles." + v.id + ".yaw_inertia");
      valid.push_back("vehicles." + v.id + ".mass");
      for (const EdrDef& e : v.edrs) valid.push_back("vehicles." + v.id + ".edrs." + e.id + ".position");
    }
  }
  if (!s.impact) {
    fail(where, "target " + quote(text) +
                    ": the Monte Carlo perturbs the EDR correction, which needs an [impact] section; the "
                    "scenario has none");
  }
  if (s.impact->object) {
    fail(where, "target " + quote(text) + ": the Monte Carlo perturbs the paper's EDR correction, a model of two "
                    "vehicles, and this impact is with the fixed object " + s.impact->object->name);
  }
  const std::vector<std::string> parts = split_dots(text);
  TargetInfo info;
  auto unknown = [&]() {
    std::string message = "unknown target " + quote(text);
    const std::string suggestion = closest(text, valid);
    if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
    return message + (suggestion.empty() ? ". Targets of this scenario: " : " Targets of this scenario: ") + join_quoted(valid);
  };
  if (parts.size() == 2 && parts[0] == "impact") {
    if (parts[1] == "heading_2_in_1") {
      info.kind = UncertainTarget::Heading2In1;
      info.dimension = Dimension::Angle;
    } else if (parts[1] == "restitution") {
      info.kind = UncertainTarget::Restitution;
      info.dimension = Dimension::Dimensionless;
    } else if (parts[1] == "centroid_1" || parts[1] == "centroid_2") {
      info.kind = parts[1] == "centroid_1" ? UncertainTarget::Centroid1 : UncertainTarget::Centroid2;
      info.dimension = Dimension::Length;
      info.components = 2;
    } else {
      fail(where, unknown());
    }
    return info;
  }
  if (parts.size() < 3 || parts[0] != "vehicles") fail(where, unknown());
  const VehicleDef* v = find_vehicle(s, parts[1]);
  if (v == nullptr) {
    std::vector<std::string> ids;
    for (const VehicleDef& x : s.vehicles) ids.push_back(x.id);
    std::string message = "target " + quote(text) + " names an unknown vehicle " + quote(parts[1]) +
                          ": expected the id of a [[vehicles]] entry, one of " + join_quoted(ids);
    const std::string suggestion = closest(parts[1], ids);
    if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
    fail(where, message);
  }
  if (v->id != s.impact->vehicle_1 && v->id != s.impact->vehicle_2) {
    fail(where, "target " + quote(text) + ": vehicle " + quote(v->id) + " is not in the impact (impact.vehicle_1 = " +
                    quote(s.impact->vehicle_1) + ", impact.vehicle_2 = " + quote(s.impact->vehicle_2) +
                    "), so the correction does not use it");
  }
  info.vehicle = v->id;
  if (parts.size() == 3 && (parts[2] == "yaw_inertia" || parts[2] == "mass")) {
    info.kind = parts[2] == "mass" ? UncertainTarget::Mass : UncertainTarget::YawInertia;
    info.dimension = parts[2] == "mass" ? Dimension::Mass : Dimension::YawInertia;
    return info;
  }
  if (parts.size() == 5 && parts[2] == "edrs" && parts[4] == "position") {
    for (const EdrDef& e : v->edrs) {
      if (e.id == parts[3]) info.edr_def = &e;
    }
    if (info.edr_def == nullptr) {
      std::vector<std::string> ids;
      for (const EdrDef& e : v->edrs) ids.push_back(e.id);
      std::string message = "target " + quote(text) + ": vehicle " + quote(v->id) + " has no EDR " + quote(parts[3]);
      message += ids.empty() ? std::string(" (it has no [[vehicles.edrs]])") : "; its EDRs are " + join_quoted(ids);
      const std::string suggestion = closest(parts[3], ids);
      if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
      fail(where, message);
    }
    info.kind = UncertainTarget::EdrPosition;
    info.edr = parts[3];
    info.dimension = Dimension::Length;
    info.components = 2;
    return info;
  }
  fail(where, unknown());
}

std::string offset_example(const TargetInfo& info) {
  switch (info.dimension) {
    case Dimension::Angle: return "\"5 deg\"";
    case Dimension::Dimensionless: return "0.1";
    case Dimension::YawInertia: return "\"88 slug*ft^2\"";
    case Dimension::Mass: return "\"50 kg\"";
    default: break;
  }
  return "[\"4 in\", \"2 in\"]";
}

// A value as the user wrote it, for messages about ranges.
std::string raw_text(const toml::node& n) {
  if (n.is_string()) return quote(n.as_string()->get());
  if (n.is_number()) return number_text(n.value<double>().value_or(0.0));
  return describe(n);
}

// One offset of the target's dimension: a quantity, or a bare number for restitution.
double offset_from(const toml::node& n, const InputLocation& where, Dimension d) {
  if (d == Dimension::Dimensionless) return bare_number_from(n, where, "0.1");
  return quantity_from(n, where, d).si;
}

// The values of a per-component key: a single value for a scalar target, an array [x, y] of
// values for a 2-vector. `each` reads one value.
template <class Each>
std::array<double, 2> per_component(const Table& t, std::string_view key, const TargetInfo& info,
                                    const std::string& target, const std::string& shape, Each each) {
  const toml::node* n = t.node->get(key);
  std::array<double, 2> out{0.0, 0.0};
  if (info.components == 1) {
    if (n->is_array()) {
      fail(key_location(t, key), "wrong type: target " + quote(target) + " is a scalar, so " + std::string(key) +
                                     " is one value such as " + shape + ", got an array");
    }
    out[0] = each(*n, key_location(t, key));
    return out;
  }
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 2) {
    fail(key_location(t, key), "wrong type: target " + quote(target) + " is a 2-vector, so " + std::string(key) +
                                   " gives one entry per component [x, y] such as " + shape + ", got " +
                                   (a == nullptr ? describe(*n) : "an array of " + std::to_string(a->size())));
  }
  for (std::size_t i = 0; i < 2; ++i) out[i] = each((*a)[i], element_location(t, (*a)[i], key, i));
  return out;
}

UncertainInput read_uncertain_input(const Table& t, const Scenario& s) {
  check_keys(t, kUncertainInputKeys);
  UncertainInput u;
  u.where = table_location(t);
  const TargetInfo info = read_target(t, s, u.target);
  u.kind = info.kind;
  u.vehicle = info.vehicle;
  u.edr = info.edr;
  u.components = info.components;
  const std::string dist = req_choice(t, "distribution", {"uniform", "normal", "triangular"});
  u.distribution = dist == "uniform" ? DistributionKind::Uniform
                   : dist == "normal" ? DistributionKind::Normal
                                      : DistributionKind::Triangular;
  const bool percent_ok = info.kind == UncertainTarget::YawInertia || info.kind == UncertainTarget::Mass;
  auto present = [&](std::string_view key) { return t.node->get(key) != nullptr; };
  auto refuse = [&](std::string_view key, const std::string& why) {
    if (present(key)) fail(key_location(t, key), std::string(key) + " " + why);
  };
  auto non_negative = [&](double x, const InputLocation& where, const toml::node& n, std::string_view what) {
    if (!(x >= 0.0)) fail(where, std::string(what) + " must be zero or positive (a width), got " + describe(n));
    return x;
  };
  auto percent = [&](std::string_view key) {
    if (!percent_ok) {
      fail(key_location(t, key),
           std::string(key) + " is only read for a yaw inertia or a mass (a relative uncertainty); target " +
               quote(u.target) + " takes " + (key == "sigma_percent" ? "sigma" : "plus_minus") + " = " +
               offset_example(info) +
               (info.kind == UncertainTarget::Restitution ? " (an absolute ± on ε: 15 % ± 10 % is 0.15 with plus_minus = 0.10)"
                                                          : ""));
    }
    const double p = bare_number_from(*t.node->get(key), key_location(t, key), "4.8");
    if (!(p >= 0.0 && p < 100.0)) {
      fail(key_location(t, key), std::string(key) + " must lie in [0, 100), got " + number_text(p));
    }
    return p / 100.0;
  };

  if (u.distribution == DistributionKind::Normal) {
    refuse("plus_minus", "is not read with distribution = \"normal\": give sigma (or sigma_percent)");
    refuse("plus_minus_percent", "is not read with distribution = \"normal\": give sigma_percent");
    refuse("range", "is not read with distribution = \"normal\": give sigma (or sigma_percent)");
    if (present("sigma") == present("sigma_percent")) {
      fail(present("sigma") ? key_location(t, "sigma_percent") : table_location(t),
           std::string(present("sigma") ? "both sigma and sigma_percent given" : "missing width") +
               ": a normal distribution needs exactly one of sigma (such as " + offset_example(info) +
               ") and sigma_percent (yaw inertia or mass only)");
    }
    if (present("sigma")) {
      u.sigma = per_component(t, "sigma", info, u.target, offset_example(info), [&](const toml::node& n, const InputLocation& w) {
        return non_negative(offset_from(n, w, info.dimension), w, n, "sigma");
      });
    } else {
      u.sigma[0] = percent("sigma_percent");
      u.relative = true;
    }
    u.truncate_sigma = kDefaultTruncateSigma;
    if (present("truncate")) {
      u.truncate_sigma = bare_number_from(*t.node->get("truncate"), key_location(t, "truncate"), "4");
      if (!(u.truncate_sigma >= kMinTruncateSigma && u.truncate_sigma <= kMaxTruncateSigma)) {
        fail(key_location(t, "truncate"), "truncate (in standard deviations) must lie in [1, 10], got " +
                                              number_text(u.truncate_sigma));
      }
    }
    for (int c = 0; c < u.components; ++c) {
      u.lo[static_cast<std::size_t>(c)] = -u.truncate_sigma * u.sigma[static_cast<std::size_t>(c)];
      u.hi[static_cast<std::size_t>(c)] = u.truncate_sigma * u.sigma[static_cast<std::size_t>(c)];
    }
  } else {
    const std::string d = "distribution = " + quote(dist);
    refuse("sigma", "is only read with distribution = \"normal\"; " + d + " takes plus_minus, plus_minus_percent or range");
    refuse("sigma_percent", "is only read with distribution = \"normal\"; " + d + " takes plus_minus_percent");
    refuse("truncate", "is only read with distribution = \"normal\"");
    const int given = int(present("plus_minus")) + int(present("plus_minus_percent")) + int(present("range"));
    if (given != 1) {
      fail(given == 0 ? table_location(t) : key_location(t, present("range") ? "range" : "plus_minus_percent"),
           std::string(given == 0 ? "missing width" : "more than one width given") + ": " + d +
               " needs exactly one of plus_minus (such as " + offset_example(info) +
               "), plus_minus_percent (yaw inertia or mass only) and range (offsets [low, high] from the best value)");
    }
    if (present("plus_minus")) {
      const auto pm = per_component(t, "plus_minus", info, u.target, offset_example(info),
                                    [&](const toml::node& n, const InputLocation& w) {
                                      return non_negative(offset_from(n, w, info.dimension), w, n, "plus_minus");
                                    });
      for (std::size_t c = 0; c < 2; ++c) {
        u.lo[c] = -pm[c];
        u.hi[c] = pm[c];
      }
    } else if (present("plus_minus_percent")) {
      const double p = percent("plus_minus_percent");
      u.lo[0] = -p;
      u.hi[0] = p;
      u.relative = true;
    } else {
      const std::string range_shape = info.components == 1
                                          ? (info.dimension == Dimension::Dimensionless ? "[-0.1, 0.05]" : "[\"-1 ft\", \"0 ft\"]")
                                          : "[[\"-1 ft\", \"0 ft\"], [\"0 ft\", \"0 ft\"]]";
      auto read_pair = [&](const toml::node& n, const InputLocation& w, std::size_t c) {
        const toml::array* a = n.as_array();
        if (a == nullptr || a->size() != 2) {
          fail(w, "wrong type: expected a range of offsets [low, high] from the best value (such as " + range_shape +
                      "), got " + (a == nullptr ? describe(n) : "an array of " + std::to_string(a->size())));
        }
        InputLocation w0 = w, w1 = w;
        w0.key += "[0]";
        w1.key += "[1]";
        w0.line = line_of((*a)[0]);
        w1.line = line_of((*a)[1]);
        u.lo[c] = offset_from((*a)[0], w0, info.dimension);
        u.hi[c] = offset_from((*a)[1], w1, info.dimension);
        if (!(u.lo[c] <= u.hi[c])) {
          fail(w, "range [" + raw_text((*a)[0]) + ", " + raw_text((*a)[1]) + "] runs backwards: expected [low, high] with low <= high");
        }
        if (!(u.lo[c] <= 0.0 && u.hi[c] >= 0.0)) {
          fail(w, "range [" + raw_text((*a)[0]) + ", " + raw_text((*a)[1]) +
                      "] does not contain the best value: the offsets are from the scenario's value, so low <= 0 <= high");
        }
      };
      const toml::node& rn = *t.node->get("range");
      if (info.components == 1) {
        read_pair(rn, key_location(t, "range"), 0);
      } else {
        const toml::array* a = rn.as_array();
        if (a == nullptr || a->size() != 2 || !(*a)[0].is_array()) {
          fail(key_location(t, "range"), "wrong type: target " + quote(u.target) +
                                             " is a 2-vector, so range gives one [low, high] per component, such as " +
                                             range_shape + ", got " + describe(rn));
        }
        for (std::size_t c = 0; c < 2; ++c) read_pair((*a)[c], element_location(t, (*a)[c], "range", c), c);
      }
    }
  }

  if (info.kind == UncertainTarget::EdrPosition) {
    const std::string axes = req_choice(t, "axes", {"vehicle", "module"});
    u.axes = axes == "vehicle" ? EdrAxes::Vehicle : EdrAxes::Module;
    if (u.axes == EdrAxes::Module && !info.edr_def->mounting_known) {
      fail(key_location(t, "axes"), "axes = \"module\" needs the module's orientation, but EDR " + quote(info.edr) +
                                        " of vehicle " + quote(info.vehicle) +
                                        " has no mounting_yaw: give it in its [[vehicles.edrs]] table (line " +
                                        std::to_string(info.edr_def->where.line) + ") or use axes = \"vehicle\"");
    }
  } else {
    refuse("axes", "is only read for an EDR position target (vehicles.<id>.edrs.<edr id>.position)");
  }
  u.basis = opt_string(t, "basis", "Table 3: video analysis").value_or("");
  return u;
}

CorridorDef read_corridor(const Table& t) {
  check_keys(t, kCorridorKeys);
  CorridorDef c;
  const std::string model = req_choice(t, "model", {"none", "paper", "custom"});
  auto present = [&](std::string_view key) { return t.node->get(key) != nullptr; };
  const std::array<std::string_view, 4> params = {"threshold", "offset", "lower_percent", "upper_percent"};
  if (model == "none") {
    for (std::string_view k : {"threshold", "offset", "lower_percent", "upper_percent", "components"}) {
      if (present(k)) fail(key_location(t, k), std::string(k) + " is not read with model = \"none\" (no EDR error model)");
    }
    c.model = CorridorModel::None;
  } else if (model == "paper") {
    for (std::string_view k : params) {
      if (present(k)) {
        fail(key_location(t, k), std::string(k) +
                                     " is fixed by model = \"paper\" (threshold 4.4 kph, offset 2.9 kph, lower_percent 10, "
                                     "upper_percent 17); use model = \"custom\" to give your own");
      }
    }
    c = paper_corridor();
  } else {
    c.model = CorridorModel::Custom;
    const Quantity th = req_quantity(t, "threshold", Dimension::Speed);
    require_non_negative(th, "threshold");
    const Quantity off = req_quantity(t, "offset", Dimension::Speed);
    require_non_negative(off, "offset");
    c.threshold_mps = th.si;
    c.offset_mps = off.si;
    const double lower = req_number(t, "lower_percent", "10");
    if (!(lower >= 0.0 && lower < 100.0)) {
      fail(key_location(t, "lower_percent"), "lower_percent must lie in [0, 100), got " + number_text(lower));
    }
    const double upper = req_number(t, "upper_percent", "17");
    if (!(upper >= 0.0 && upper <= 1000.0)) {
      fail(key_location(t, "upper_percent"), "upper_percent must lie in [0, 1000], got " + number_text(upper));
    }
    c.lower_fraction = lower / 100.0;
    c.upper_fraction = upper / 100.0;
  }
  if (model != "none" && present("components")) {
    c.components = req_choice(t, "components", {"both", "longitudinal"}) == "both" ? CorridorComponents::Both
                                                                                    : CorridorComponents::Longitudinal;
  }
  c.where = table_location(t);
  return c;
}

// [uncertainty.cuts] (scenario/cuts_def.h)
constexpr std::array<std::string_view, 8> kCutsKeys = {
    "samples",           "dv1",           "dv1_direction",        "domega2", "tolerance_displacement",
    "tolerance_rotation", "tolerance_position", "tolerance_heading"};

// A range [lo, hi] of two quantities with lo < hi.
std::array<double, 2> read_range(const Table& t, std::string_view key, Dimension d, std::string_view example) {
  const toml::node* n = t.node->get(key);
  const std::string expected = "an array of two " + std::string(units::dimension_name(d)) + "s [lo, hi] with lo < hi, such as " +
                               std::string(example) + " (accepted units: " + units::accepted_units(d) + ")";
  if (n == nullptr) fail_missing(t, key, expected);
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 2) {
    fail(key_location(t, key), "wrong type: expected " + expected + ", got " + describe(*n));
  }
  const Quantity lo = quantity_from((*a)[0], element_location(t, (*a)[0], key, 0), d);
  const Quantity hi = quantity_from((*a)[1], element_location(t, (*a)[1], key, 1), d);
  if (!(lo.si < hi.si)) {
    fail(key_location(t, key), "an empty range [" + quote(lo.text) + ", " + quote(hi.text) + "]: expected " + expected);
  }
  return {lo.si, hi.si};
}

CutsScenarioDef read_cuts(const Table& t) {
  check_keys(t, kCutsKeys);
  CutsScenarioDef c;
  c.where = table_location(t);
  if (const toml::node* n = t.node->get("samples")) {
    const std::string limit = std::to_string(kMaxCutSamples);
    if (!n->is_integer()) {
      fail(key_location(t, "samples"), "wrong type: expected a whole number of samples from 1 to " + limit +
                                           " such as 10000, got " + describe(*n));
    }
    const std::int64_t v = n->as_integer()->get();
    if (v < 1 || static_cast<std::uint64_t>(v) > kMaxCutSamples) {
      fail(key_location(t, "samples"), "samples must lie from 1 to " + limit + ", got " + std::to_string(v));
    }
    c.samples = static_cast<std::uint64_t>(v);
  }
  c.dv1_mps = read_range(t, "dv1", Dimension::Speed, "[\"2 mph\", \"12 mph\"]");
  if (c.dv1_mps[0] < 0.0) {
    fail(key_location(t, "dv1"), "|dv1| is a magnitude: the range must start at zero or above");
  }
  c.dv1_direction_rad = read_range(t, "dv1_direction", Dimension::Angle, "[\"-110 deg\", \"-50 deg\"]");
  if (c.dv1_direction_rad[1] - c.dv1_direction_rad[0] > 2.0 * std::numbers::pi + 1e-12) {
    fail(key_location(t, "dv1_direction"), "the range of directions spans more than a full turn (360 deg)");
  }
  if (t.node->get("domega2") != nullptr) {
    c.domega2_radps = read_range(t, "domega2", Dimension::AngularRate, "[\"-100 deg/s\", \"100 deg/s\"]");
  }
  auto tolerance = [&](std::string_view key, Dimension d) -> std::optional<double> {
    if (auto q = opt_positive_quantity(t, key, d, key)) return q->si;
    return std::nullopt;
  };
  c.tolerance_displacement_m = tolerance("tolerance_displacement", Dimension::Length);
  c.tolerance_rotation_rad = tolerance("tolerance_rotation", Dimension::Angle);
  c.tolerance_position_m = tolerance("tolerance_position", Dimension::Length);
  c.tolerance_heading_rad = tolerance("tolerance_heading", Dimension::Angle);
  return c;
}

UncertaintyDef read_uncertainty(const Table& t, const Scenario& s) {
  check_keys(t, kUncertaintyKeys);
  UncertaintyDef u;
  u.where = table_location(t);
  if (const toml::node* n = t.node->get("trials")) {
    const std::string limit = std::to_string(kMaxTrials);
    if (!n->is_integer()) {
      fail(key_location(t, "trials"), "wrong type: expected an integer number of trials from 1 to " + limit +
                                          " (no quotes, no decimal point, no exponent) such as 100000, got " + describe(*n));
    }
    const std::int64_t v = n->as_integer()->get();
    if (v < 1 || static_cast<std::uint64_t>(v) > kMaxTrials) {
      fail(key_location(t, "trials"), "trials must lie from 1 to " + limit + " (the limit of one study, sharded or "
                                          "not), got " + std::to_string(v));
    }
    u.trials = static_cast<std::uint64_t>(v);
  }
  for (const Table& it : array_of_tables(t, "inputs", "[[uncertainty.inputs]]")) {
    UncertainInput in = read_uncertain_input(it, s);
    for (const UncertainInput& other : u.inputs) {
      if (other.kind == in.kind && other.vehicle == in.vehicle && other.edr == in.edr) {
        fail(key_location(it, "target"), "duplicate target " + quote(in.target) + ": already given at line " +
                                             std::to_string(other.where.line) +
                                             "; each input takes one distribution");
      }
    }
    u.inputs.push_back(std::move(in));
  }
  if (auto ct = opt_table(t, "corridor", "[uncertainty.corridor]")) u.corridor = read_corridor(*ct);
  if (auto ct = opt_table(t, "cuts", "[uncertainty.cuts]")) u.cuts = read_cuts(*ct);
  return u;
}

// ---------------------------------------------------------------------------------------------
// [fit] (scenario/fit_def.h; optimizer::make_fit_problem checks the combinations)

constexpr std::array<std::string_view, 12> kFitKeys = {
    "description", "global", "local", "max_evaluations", "time_budget", "global_share", "multistart", "profile",
    "profile_evaluations", "parameters", "targets", "variants"};
constexpr std::array<std::string_view, 3> kFitVariantKeys = {"description", "parameters", "targets"};
constexpr std::array<std::string_view, 11> kFitParameterKeys = {
    "parameter", "vehicle", "wheel", "crush", "initial", "bounds", "prior", "prior_mean", "prior_sd", "prior_mode",
    "prior_source"};
constexpr std::array<std::string_view, 22> kFitTargetKeys = {
    "target", "vehicle", "tolerance_position", "tolerance_heading", "tolerance_displacement", "tolerance_rotation",
    "point", "crush", "dv", "domega", "quantity", "lower", "upper", "tolerance", "source", "speed", "edr", "sigma",
    "sigma_position", "sigma_heading", "sigma_displacement", "sigma_rotation"};

int positive_integer(const Table& t, std::string_view key, std::string_view example, long long max) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr || !n->is_integer()) {
    fail(key_location(t, key), "expected a whole number such as " + std::string(example) + (n ? ", got " + describe(*n) : ""));
  }
  const long long v = n->as_integer()->get();
  if (v < 1 || v > max) {
    fail(key_location(t, key), std::string(key) + " must lie in [1, " + std::to_string(max) + "], got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

// A fit value: a quantity of `d`, or a bare number for a dimensionless parameter.
double fit_value(const toml::node& n, const InputLocation& where, Dimension d, std::string_view example) {
  if (d == Dimension::Dimensionless) {
    if (!n.is_number()) fail(where, "expected a bare number such as " + std::string(example) + ", got " + describe(n));
    const double x = n.value<double>().value_or(0.0);
    if (!std::isfinite(x)) fail(where, "not a finite number: got " + describe(n));
    return x;
  }
  return quantity_from(n, where, d).si;
}

// A parameter's prior (scenario/fit_def.h FitPriorDef): uniform over the bounds unless `prior`
// says normal (prior_mean, prior_sd) or triangular (prior_mode); either of those cites its source.
FitPriorDef read_fit_prior(const Table& t, Dimension d, std::string_view example, double lower, double upper) {
  FitPriorDef pr;
  const auto value = [&](std::string_view key) -> std::optional<double> {
    const toml::node* n = t.node->get(key);
    if (n == nullptr) return std::nullopt;
    return fit_value(*n, key_location(t, key), d, example);
  };
  const std::optional<double> mean = value("prior_mean"), sd = value("prior_sd"), mode = value("prior_mode");
  const std::string kind = t.node->get("prior") != nullptr ? req_choice(t, "prior", {"uniform", "normal", "triangular"}) : "uniform";
  const auto unexpected = [&](std::string_view key, bool present) {
    if (present) fail(key_location(t, key), std::string(key) + " does not belong to a " + kind + " prior");
  };
  if (kind == "uniform") {
    unexpected("prior_mean", mean.has_value());
    unexpected("prior_sd", sd.has_value());
    unexpected("prior_mode", mode.has_value());
    if (t.node->get("prior_source") != nullptr) pr.source = req_text(t, "prior_source", "the bounds' reason");
    return pr;
  }
  if (t.node->get("prior_source") == nullptr) {
    fail_missing(t, "prior_source", "where the " + kind + " prior comes from (a measurement, a published range)");
  }
  pr.source = req_text(t, "prior_source", "skid tests on the site, 0.72 +- 0.04 (report p. 3)");
  if (kind == "normal") {
    pr.kind = FitPriorKind::Normal;
    unexpected("prior_mode", mode.has_value());
    if (!mean) fail_missing(t, "prior_mean", "the normal prior's mean, such as " + std::string(example));
    if (!sd) fail_missing(t, "prior_sd", "the normal prior's standard deviation (> 0)");
    if (!(*sd > 0.0)) fail(key_location(t, "prior_sd"), "prior_sd must be > 0");
    pr.mean = *mean;
    pr.sd = *sd;
    return pr;
  }
  pr.kind = FitPriorKind::Triangular;
  unexpected("prior_mean", mean.has_value());
  unexpected("prior_sd", sd.has_value());
  if (!mode) fail_missing(t, "prior_mode", "the triangular prior's mode, within the bounds");
  if (!(*mode >= lower && *mode <= upper)) fail(key_location(t, "prior_mode"), "prior_mode must lie within the bounds");
  pr.mode = *mode;
  return pr;
}

FitParameterDef read_fit_parameter(const Table& t, const Scenario& s) {
  check_keys(t, kFitParameterKeys);
  FitParameterDef p;
  p.where = table_location(t);
  struct Kind {
    const char* name;
    FitParameterKind kind;
    Dimension d;
    const char* example;
  };
  static const Kind kinds[] = {
      {"speed", FitParameterKind::Speed, Dimension::Speed, "\"20 mph\""},
      {"heading", FitParameterKind::Heading, Dimension::Angle, "\"-90 deg\""},
      {"impact_offset", FitParameterKind::ImpactOffset, Dimension::Length, "\"0 in\""},
      {"contact_angle", FitParameterKind::ContactAngle, Dimension::Angle, "\"-90 deg\""},
      {"restitution", FitParameterKind::Restitution, Dimension::Dimensionless, "0.15"},
      {"friction", FitParameterKind::Friction, Dimension::Dimensionless, "0.6"},
      {"road_friction", FitParameterKind::RoadFriction, Dimension::Dimensionless, "0.75"},
      {"brake", FitParameterKind::Brake, Dimension::Dimensionless, "0.5"},
      {"steer", FitParameterKind::Steer, Dimension::Angle, "\"0 deg\""},
      {"yaw_inertia", FitParameterKind::YawInertia, Dimension::YawInertia, "\"2500 kg*m^2\""}};
  std::vector<std::string> names;
  for (const Kind& k : kinds) names.emplace_back(k.name);
  const std::string name = req_choice(t, "parameter", names);
  const Kind* kind = nullptr;
  for (const Kind& k : kinds)
    if (name == k.name) kind = &k;
  p.kind = kind->kind;
  if (t.node->get("vehicle") != nullptr) p.vehicle = req_vehicle_ref(t, "vehicle", s);
  if (t.node->get("wheel") != nullptr) {
    std::vector<std::string> wheels(kWheelNames.begin(), kWheelNames.end());
    wheels.emplace_back("front");
    const std::string w = req_choice(t, "wheel", wheels);
    p.wheel = w == "front" ? kFitFrontWheels
                           : static_cast<int>(std::find(kWheelNames.begin(), kWheelNames.end(), w) - kWheelNames.begin());
  }
  if (auto c = opt_string(t, "crush", "contact damage only")) p.crush = *c;
  const toml::node* init = t.node->get("initial");
  if (init == nullptr) fail_missing(t, "initial", "the starting value, such as " + std::string(kind->example));
  p.initial = fit_value(*init, key_location(t, "initial"), kind->d, kind->example);
  const toml::node* b = t.node->get("bounds");
  if (b == nullptr) {
    fail_missing(t, "bounds", "[lower, upper], such as [" + std::string(kind->example) + ", " + std::string(kind->example) + "]");
  }
  const toml::array* a = b->as_array();
  if (a == nullptr || a->size() != 2) {
    fail(key_location(t, "bounds"), "expected [lower, upper] with two entries, got " + describe(*b));
  }
  p.lower = fit_value((*a)[0], element_location(t, (*a)[0], "bounds", 0), kind->d, kind->example);
  p.upper = fit_value((*a)[1], element_location(t, (*a)[1], "bounds", 1), kind->d, kind->example);
  p.prior = read_fit_prior(t, kind->d, kind->example, p.lower, p.upper);
  return p;
}

FitTargetDef read_fit_target(const Table& t, const Scenario& s) {
  check_keys(t, kFitTargetKeys);
  FitTargetDef g;
  g.where = table_location(t);
  const std::string kind =
      req_choice(t, "target", {"rest", "path_point", "impact_point", "dv", "domega", "bound", "speed", "edr_dv"});
  g.kind = kind == "rest"           ? FitTargetKind::Rest
           : kind == "path_point"   ? FitTargetKind::PathPoint
           : kind == "impact_point" ? FitTargetKind::ImpactPoint
           : kind == "dv"           ? FitTargetKind::Dv
           : kind == "domega"       ? FitTargetKind::Domega
           : kind == "speed"        ? FitTargetKind::Speed
           : kind == "edr_dv"       ? FitTargetKind::EdrDv
                                    : FitTargetKind::Bound;
  g.vehicle = req_vehicle_ref(t, "vehicle", s);
  auto tol = [&](std::string_view key, Dimension d) -> std::optional<double> {
    if (auto q = opt_quantity(t, key, d)) {
      if (!(q->si > 0.0)) fail(q->where, std::string(key) + " must be > 0, got " + quote(q->text));
      return q->si;
    }
    return std::nullopt;
  };
  g.tolerance_position_m = tol("tolerance_position", Dimension::Length);
  g.tolerance_heading_rad = tol("tolerance_heading", Dimension::Angle);
  g.tolerance_displacement_m = tol("tolerance_displacement", Dimension::Length);
  g.tolerance_rotation_rad = tol("tolerance_rotation", Dimension::Angle);
  g.sigma_position_m = tol("sigma_position", Dimension::Length);
  g.sigma_heading_rad = tol("sigma_heading", Dimension::Angle);
  g.sigma_displacement_m = tol("sigma_displacement", Dimension::Length);
  g.sigma_rotation_rad = tol("sigma_rotation", Dimension::Angle);
  if (auto q = opt_quantity(t, "speed", Dimension::Speed)) {
    if (!(q->si >= 0.0)) fail(q->where, "speed must be >= 0, got " + quote(q->text));
    g.speed_mps = q->si;
  }
  if (t.node->get("edr") != nullptr) g.edr = req_text(t, "edr", "A");
  if (t.node->get("point") != nullptr) {
    if (g.kind == FitTargetKind::ImpactPoint) {
      g.point = req_choice(t, "point", {"centroid", "max_crush"}) == "centroid" ? CrushPoint::Centroid : CrushPoint::MaxCrush;
    } else {
      g.point_W_m = req_vec2(t, "point", Dimension::Length);
    }
  }
  if (auto c = opt_string(t, "crush", "contact damage only")) g.crush = *c;
  g.dv_B_mps = opt_vec2(t, "dv", Dimension::Speed);
  if (auto q = opt_quantity(t, "domega", Dimension::AngularRate)) g.domega_radps = q->si;
  Dimension bound_d = Dimension::Speed;
  if (t.node->get("quantity") != nullptr) {
    const std::string q = req_choice(t, "quantity", {"impact_speed", "dv", "domega", "time_to_rest", "path_length"});
    g.quantity = q == "impact_speed"   ? FitBoundQuantity::ImpactSpeed
                 : q == "dv"           ? FitBoundQuantity::Dv
                 : q == "domega"       ? FitBoundQuantity::Domega
                 : q == "time_to_rest" ? FitBoundQuantity::TimeToRest
                                       : FitBoundQuantity::PathLength;
    bound_d = q == "domega" ? Dimension::AngularRate : q == "time_to_rest" ? Dimension::Time : q == "path_length" ? Dimension::Length : Dimension::Speed;
  }
  // The unit of `tolerance` follows the target: a length for points, a speed for Δv, an angular
  // rate for Δω, the bound quantity's for a bound.
  const Dimension tol_d = g.kind == FitTargetKind::Dv || g.kind == FitTargetKind::Speed || g.kind == FitTargetKind::EdrDv
                              ? Dimension::Speed
                          : g.kind == FitTargetKind::Domega ? Dimension::AngularRate
                          : g.kind == FitTargetKind::Bound  ? bound_d
                                                            : Dimension::Length;
  if (auto q = opt_quantity(t, "lower", bound_d)) g.lower = q->si;
  if (auto q = opt_quantity(t, "upper", bound_d)) g.upper = q->si;
  g.tolerance = tol("tolerance", tol_d);
  g.sigma = tol("sigma", tol_d);
  if (t.node->get("source") != nullptr) g.source = req_text(t, "source", "rate gyro at the CG (laboratory)");
  return g;
}

// [fit.variants.NAME]: each a table with a description and more parameters and/or targets.
std::vector<FitVariantDef> read_fit_variants(const Table& fit, const Scenario& s) {
  std::vector<FitVariantDef> out;
  const auto variants = opt_table(fit, "variants", "[fit.variants]");
  if (!variants) return out;
  for (auto&& [k, v] : *variants->node) {
    const std::string name(k.str());
    const toml::table* vt = v.as_table();
    const InputLocation at{*fit.file, line_of(v), key_path(*variants, name)};
    if (vt == nullptr) fail(at, "wrong type: expected a table [fit.variants." + name + "], got " + describe(v));
    const bool id_ok = std::all_of(name.begin(), name.end(), [](char c) {
      return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
    if (!id_ok) fail(at, "invalid variant name " + quote(name) + ": expected the characters A-Z, a-z, 0-9, _ and -, such as \"laboratory\"");
    const Table t{vt, key_path(*variants, name), "[fit.variants." + name + "]", fit.file};
    check_keys(t, kFitVariantKeys);
    FitVariantDef d;
    d.name = name;
    d.where = table_location(t);
    d.description = req_text(t, "description", "with laboratory instrumentation: the rate gyro's peak yaw rate");
    for (const Table& pt : array_of_tables(t, "parameters", "[[fit.variants." + name + ".parameters]]")) {
      d.parameters.push_back(read_fit_parameter(pt, s));
    }
    for (const Table& tt : array_of_tables(t, "targets", "[[fit.variants." + name + ".targets]]")) {
      d.targets.push_back(read_fit_target(tt, s));
    }
    if (d.parameters.empty() && d.targets.empty()) {
      fail(d.where, "the variant adds nothing: expected [[fit.variants." + name + ".parameters]] or [[fit.variants." + name +
                        ".targets]] entries");
    }
    out.push_back(std::move(d));
  }
  return out;
}

FitDef read_fit(const Table& t, const Scenario& s) {
  check_keys(t, kFitKeys);
  FitDef f;
  f.where = table_location(t);
  if (t.node->get("description") != nullptr) f.description = req_text(t, "description", "the Chevy's documented rest and the impact point");
  if (t.node->get("global") != nullptr) {
    const std::string g = req_choice(t, "global", {"GN_DIRECT_L", "GN_CRS2_LM", "MLSL", "none"});
    f.global = g == "GN_DIRECT_L" ? FitGlobalAlgorithm::DirectL
               : g == "GN_CRS2_LM" ? FitGlobalAlgorithm::Crs2Lm
               : g == "MLSL"       ? FitGlobalAlgorithm::Mlsl
                                   : FitGlobalAlgorithm::None;
  }
  if (t.node->get("local") != nullptr) {
    f.local = req_choice(t, "local", {"LN_BOBYQA", "LN_SBPLX"}) == "LN_BOBYQA" ? FitLocalAlgorithm::Bobyqa : FitLocalAlgorithm::Sbplx;
  }
  if (t.node->get("max_evaluations") != nullptr) f.max_evaluations = positive_integer(t, "max_evaluations", "2000", 1000000);
  if (auto q = opt_positive_quantity(t, "time_budget", Dimension::Time, "time_budget")) f.time_budget_s = q->si;
  if (t.node->get("global_share") != nullptr) {
    const double x = req_number(t, "global_share", "0.5");
    if (!(x > 0.0 && x <= 1.0)) fail(key_location(t, "global_share"), "global_share must lie in (0, 1], got " + number_text(x));
    f.global_share = x;
  }
  if (t.node->get("multistart") != nullptr) f.multistart = positive_integer(t, "multistart", "16", 10000);
  if (t.node->get("profile") != nullptr) {
    const std::string p = req_choice(t, "profile", {"reoptimize", "fixed", "none"});
    f.profile = p == "reoptimize" ? FitProfileMode::Reoptimize : p == "fixed" ? FitProfileMode::Fixed : FitProfileMode::None;
  }
  if (t.node->get("profile_evaluations") != nullptr) f.profile_evaluations = positive_integer(t, "profile_evaluations", "60", 100000);
  for (const Table& pt : array_of_tables(t, "parameters", "[[fit.parameters]]")) f.parameters.push_back(read_fit_parameter(pt, s));
  for (const Table& tt : array_of_tables(t, "targets", "[[fit.targets]]")) f.targets.push_back(read_fit_target(tt, s));
  f.variants = read_fit_variants(t, s);
  return f;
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
  // The spec table that `spec` keys name (scenario/vehicle_spec.h).
  const Table header = *opt_table(root, "scenario", "[scenario]");
  const std::optional<specs::SpecTable> user_specs = user_spec_table(
      spec_table, opt_string(header, "vehicles", "our-fleet.csv"), key_location(header, "vehicles"), file);
  toml::array& vehicle_nodes = *doc.get("vehicles")->as_array();
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const Table& vt = vehicles[i];
    std::optional<SpecProvenance> spec =
        fill_from_spec(vt, *vehicle_nodes[i].as_table(), user_specs ? *user_specs : specs::nhtsa_table());
    VehicleDef v = read_vehicle(vt);
    v.spec = std::move(spec);
    if (const VehicleDef* other = find_vehicle(s, v.id)) {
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
    FixedObjectDef& o = *s.impact->object;
    std::vector<std::string> names;
    for (const auto& ob : s.road ? s.road->obstacles : std::vector<ObstacleDef>{}) {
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

// The TOML document of a file's text; a syntax error is an InputError at its line and column.
toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    fail(InputLocation{file, static_cast<int>(b.line), ""},
         "TOML syntax error at line " + std::to_string(b.line) + ", column " + std::to_string(b.column) +
             ": " + std::string(e.description()));
  }
}

// A whole input file's bytes; `what` names it in the messages ("scenario file"). stdio rather than
// a stream: fopen sets errno, so the message can give the OS's reason.
std::string read_input_file(const std::filesystem::path& path, const std::string& what) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    fail(InputLocation{file, 0, ""}, "cannot open " + what + " " + quote(file) + ": " +
                                         std::make_error_code(std::errc::is_a_directory).message());
  }
  errno = 0;
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Close> f(std::fopen(file.c_str(), "rb"));
  if (!f) {
    const int err = errno;
    fail(InputLocation{file, 0, ""}, "cannot open " + what + " " + quote(file) + ": " +
                                         (err != 0 ? std::generic_category().message(err) : "unknown reason"));
  }
  std::string text;
  std::array<char, 65536> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f.get())) > 0) text.append(buf.data(), n);
  if (std::ferror(f.get())) {
    const int err = errno;
    fail(InputLocation{file, 0, ""}, "cannot read " + what + " " + quote(file) + ": " +
                                         (err != 0 ? std::generic_category().message(err) : "read error"));
  }
  return text;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& file, const std::string& spec_table) {
  toml::table doc = parse_toml(text, file);
  return read_document(doc, text, file, spec_table);
}

Scenario load_scenario_file(const std::filesystem::path& path, const std::string& spec_table) {
  return parse_scenario(read_input_file(path, "scenario file"), path.string(), spec_table);
}

// The paper's corridor ("Uncertainty Due to EDR Inaccuracy and the Δv Corridor"): Δv_Threshold =
// 4.4 kph, Δv_Offset = 2.9 kph, the lower bound (1 − 10 %)·|Δv|, the upper bound (1 + 17 %)·|Δv| at
// high Δv.
CorridorDef paper_corridor() {
  CorridorDef c;
  c.model = CorridorModel::Paper;
  c.threshold_mps = units::to_si(4.4, "kph");
  c.offset_mps = units::to_si(2.9, "kph");
  c.lower_fraction = 0.10;
  c.upper_fraction = 0.17;
  return c;
}

CorridorDef load_corridor_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table doc = parse_toml(read_input_file(path, "corridor file"), file);
  const Table root{&doc, "", "the corridor file (the keys of [uncertainty.corridor])", &file};
  return read_corridor(root);
}

namespace {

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

const VehicleDef* find_vehicle(const Scenario& s, std::string_view id) {
  for (const VehicleDef& v : s.vehicles) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

std::string_view side_name(Side side) {
  switch (side) {
    case Side::Front: return "front";
    case Side::Rear: return "rear";
    case Side::Left: return "left";
    case Side::Right: return "right";
  }
  return "?";
}

}  // namespace crashfit::scenario

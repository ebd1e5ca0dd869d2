// Typed access to a TOML document (toml_reader.h).
#include "toml_reader.h"

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <memory>
#include <system_error>

namespace crashfit::scenario::detail {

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

// ---------------------------------------------------------------------------------------------
// Locations

[[noreturn]] void fail(InputLocation where, const std::string& message) {
  throw InputError(std::move(where), message);
}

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

namespace {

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

}  // namespace

// `in` is the table a scalar quantity is read from, for sibling_key_hint; nullptr for the elements
// of arrays, whose wrong dimension is a wrong unit rather than a value under the wrong key.
Quantity quantity_from(const toml::node& n, InputLocation where, Dimension d, const Table* in) {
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

// A value as the user wrote it, for messages about ranges.
std::string raw_text(const toml::node& n) {
  if (n.is_string()) return quote(n.as_string()->get());
  if (n.is_number()) return number_text(n.value<double>().value_or(0.0));
  return describe(n);
}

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
                                   std::size_t max_count) {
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

Vec2 req_point(const Table& t, const toml::node& n, std::string_view key, std::size_t i) {
  const toml::array* pt = n.as_array();
  const InputLocation where = element_location(t, n, key, i);
  if (pt == nullptr || pt->size() != 2) {
    fail(where, "expected a point [\"x\", \"y\"] of two lengths, got " + describe(n));
  }
  Vec2 v;
  for (std::size_t k = 0; k < 2; ++k) {
    InputLocation w = where;
    // Appended piece by piece: "[" + ... + "]" trips GCC 12's false -Wrestrict (GCC bug 105329).
    w.key += '[';
    w.key += std::to_string(k);
    w.key += ']';
    v[static_cast<Eigen::Index>(k)] = quantity_from((*pt)[k], w, Dimension::Length).si;
  }
  return v;
}

// The most points of one zone, obstacle or outline polygon (the input limit,
// docs/scenario-format.md "Limits").
constexpr std::size_t kMaxPolygonVertices = 1000;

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
    out.push_back(req_point(t, (*a)[i], key, i));
  }
  return out;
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

}  // namespace crashfit::scenario::detail

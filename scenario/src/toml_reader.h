#pragma once
// Typed access to a TOML document (internal to scenario/; the only header that includes toml++):
// each value is read with the type, dimension and range it must have, and every failure is an
// InputError naming the file, the line, the dotted key ("vehicles[0].edrs[1].position"), the value
// as written and what was expected (messages.h). Unknown keys are refused before anything else is
// read. The section readers (sections.h) are written in these terms.
#include <toml++/toml.h>

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geom/frames.h"
#include "messages.h"
#include "units/input_error.h"
#include "units/units.h"

namespace crashfit::scenario::detail {

using geom::Vec2;
using units::Dimension;

// A TOML table being read, with the dotted path that names it in messages and the header the user
// wrote it under ("[[vehicles]]").
struct Table {
  const toml::table* node = nullptr;
  std::string path;    // "vehicles[0]"; empty for the document root
  std::string header;  // "[[vehicles]]"; "the top level" for the root
  const std::string* file = nullptr;
};

// "the string \"x\"", "the bare number 3", "an array", ...: what a node is, for a message.
std::string describe(const toml::node& n);
// A value as the user wrote it, for messages about ranges.
std::string raw_text(const toml::node& n);

// ---------------------------------------------------------------------------------------------
// Locations

inline int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
[[noreturn]] void fail(InputLocation where, const std::string& message);

std::string key_path(const Table& t, std::string_view key);
InputLocation table_location(const Table& t);
// The value's own line when it is present, the table's line when it is missing (or when it came
// from a spec table entry, which has no line).
InputLocation key_location(const Table& t, std::string_view key);
InputLocation element_location(const Table& t, const toml::node& n, std::string_view key, std::size_t i);

// Unknown keys are reported before anything else, so that a misspelt key is named as a typo and
// not as the required key that then seems to be missing.
void check_keys(const Table& t, std::span<const std::string_view> allowed);
[[noreturn]] void fail_missing(const Table& t, std::string_view key, const std::string& expected);

// ---------------------------------------------------------------------------------------------
// Strings

std::optional<std::string> opt_string(const Table& t, std::string_view key, std::string_view example);
std::string req_string(const Table& t, std::string_view key, std::string_view example);
// Names, labels and evidence sources: a blank one would make a report unreadable.
std::string req_text(const Table& t, std::string_view key, std::string_view example);
// Ids are used to refer to things elsewhere in the file and on the command line, so they are kept
// to characters that need no quoting anywhere.
std::string req_id(const Table& t, std::string_view key, std::string_view example);
// One of a fixed set of words.
std::string req_choice(const Table& t, std::string_view key, const std::vector<std::string>& choices);

// One of the enumerators `choices`, by its spelling (scenario/names.h), offered in that order.
template <class E, std::size_t N>
E req_enum(const Table& t, std::string_view key, const std::array<E, N>& choices) {
  std::vector<std::string> names;
  for (E e : choices) names.emplace_back(name(e));
  const std::string s = req_choice(t, key, names);
  for (E e : choices) {
    if (name(e) == s) return e;
  }
  return choices.front();  // not reached: req_choice refused any other word
}

// ---------------------------------------------------------------------------------------------
// Quantities and numbers

// A quantity read from its TOML node, in SI, with the text it was written as (for messages that
// compare two values as the user wrote them).
struct Quantity {
  double si = 0.0;
  std::string text;
  InputLocation where;
};

// `in` is the table a scalar quantity is read from, for the hint that names the sibling key a
// value of the wrong dimension belongs to; nullptr for the elements of arrays, whose wrong
// dimension is a wrong unit rather than a value under the wrong key.
Quantity quantity_from(const toml::node& n, InputLocation where, Dimension d, const Table* in = nullptr);
std::optional<Quantity> opt_quantity(const Table& t, std::string_view key, Dimension d);
Quantity req_quantity(const Table& t, std::string_view key, Dimension d);
void require_positive(const Quantity& q, std::string_view what);
void require_non_negative(const Quantity& q, std::string_view what);
Quantity positive_quantity(const Table& t, std::string_view key, Dimension d, std::string_view what);
std::optional<Quantity> opt_positive_quantity(const Table& t, std::string_view key, Dimension d,
                                              std::string_view what);

// A 2-vector [x, y] of quantities.
std::optional<Vec2> opt_vec2(const Table& t, std::string_view key, Dimension d);
Vec2 req_vec2(const Table& t, std::string_view key, Dimension d);
// Element i of the array `key` of t, node n: a point [x, y] of two lengths.
Vec2 req_point(const Table& t, const toml::node& n, std::string_view key, std::size_t i);
// A polygon: an array of at least 3 [x, y] points, lengths (earth frame for zones and obstacles,
// vehicle frame for a vehicle's outline).
std::vector<Vec2> req_polygon(const Table& t, std::string_view key);

// A dimensionless value: a bare TOML number, never a string.
double req_number(const Table& t, std::string_view key, std::string_view example);
// A dimensionless number from its node (the node-level form of req_number).
double bare_number_from(const toml::node& n, const InputLocation& where, std::string_view example);

// ---------------------------------------------------------------------------------------------
// Tables, arrays of tables, documents

std::optional<Table> opt_table(const Table& parent, std::string_view key, const std::string& header);
// [[name]] arrays. An empty list is returned for a missing key; the caller decides whether one is
// required. More than max_count tables is refused at the first one over the limit.
std::vector<Table> array_of_tables(const Table& parent, std::string_view key, const std::string& header,
                                   std::size_t max_count = std::numeric_limits<std::size_t>::max());

// Each table of the [[key]] array of tables in t (at most max_count): its keys checked against
// `keys`, its location set, then `read(table, entry)`, and the entry appended to `out`.
template <class Entry, std::size_t N, class Read>
void read_each(const Table& t, std::string_view key, const std::string& header, std::size_t max_count,
               const std::array<std::string_view, N>& keys, std::vector<Entry>& out, Read read) {
  for (const Table& et : array_of_tables(t, key, header, max_count)) {
    check_keys(et, keys);
    Entry e;
    e.where = table_location(et);
    read(et, e);
    out.push_back(std::move(e));
  }
}

// The TOML document of a file's text; a syntax error is an InputError at its line and column.
toml::table parse_toml(std::string_view text, const std::string& file);
// A whole input file's bytes; `what` names it in the messages ("scenario file").
std::string read_input_file(const std::filesystem::path& path, const std::string& what);

}  // namespace crashfit::scenario::detail

#pragma once
// The text of the loader's messages (internal to scenario/): numbers as the file writes them,
// quoted values, "did you mean", and what a quantity of each dimension looks like. Every InputError
// of the loader names file:line:key (toml_reader.h), the offending value and what was expected, in
// these words, so that a reconstructionist can correct the file without reading the code.
#include <string>
#include <string_view>
#include <vector>

#include "units/units.h"

namespace crashfit::scenario::detail {

// Shortest round-trip spelling, so that the number in a message is the one in the file.
std::string number_text(double x);
// "12.34 %" of a fraction 0.1234.
std::string percent_text(double fraction);
// A user's string, quoted for a message. Control characters are escaped and very long values are
// cut, because a garbage file must still give a readable one-line message.
std::string quote(std::string_view s);
// "\"a\", \"b\"".
std::string join_quoted(const std::vector<std::string>& items);
// The "did you mean" of every message (units/suggest.h); "" when nothing is close.
std::string closest(std::string_view word, const std::vector<std::string>& candidates);
// "a length", "an angle".
std::string a_or_an(std::string_view word);

// The unit an example of each dimension is written in, and a typical number for it.
struct DimensionExample {
  std::string_view unit;
  std::string_view number;
};
DimensionExample example_of(units::Dimension d);

// 'a length such as "190 in" (accepted units: m, cm, mm, km, in, ft)'; `number` in place of the
// example's number when given.
std::string expected_quantity(units::Dimension d, std::string_view number = {});
// 'an array of two lengths [x, y] such as ["-7.8 ft", "-1.5 ft"] (accepted units: ...)'.
std::string expected_vec2(units::Dimension d);

}  // namespace crashfit::scenario::detail

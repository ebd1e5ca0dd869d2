// The text of the loader's messages (messages.h).
#include "messages.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "units/input_error.h"
#include "units/suggest.h"

namespace crashfit::scenario::detail {

using units::Dimension;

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
std::string quote(std::string_view s) { return quote_for_message(s, 80, true); }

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
std::string expected_quantity(Dimension d, std::string_view number) {
  const DimensionExample ex = example_of(d);
  const std::string example = std::string(number.empty() ? ex.number : number) + " " + std::string(ex.unit);
  return a_or_an(units::dimension_name(d)) + " such as " + quote(example) +
         " (accepted units: " + units::accepted_units(d) + ")";
}

// A 2-vector [x, y] of quantities.
std::string expected_vec2(Dimension d) {
  std::string out = "an array of two ";
  out += units::dimension_name(d);
  out += "s [x, y] such as ";
  if (d == Dimension::Length) {
    out += "[\"-7.8 ft\", \"-1.5 ft\"]";
  } else if (d == Dimension::Speed) {
    out += "[\"5.09 mph\", \"-24.19 mph\"]";
  } else {
    const DimensionExample ex = example_of(d);
    for (int i = 0; i < 2; ++i) {
      out += i == 0 ? "[\"" : ", \"";
      out += ex.number;
      out += ' ';
      out += ex.unit;
      out += '"';
    }
    out += ']';
  }
  // Appended piece by piece: joining temporaries with + here trips GCC 12's false -Wrestrict
  // (GCC bug 105329).
  out += " (accepted units: ";
  out += units::accepted_units(d);
  out += ')';
  return out;
}

}  // namespace crashfit::scenario::detail

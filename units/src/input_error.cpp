#include "units/input_error.h"

#include <array>
#include <cstdio>
#include <utility>

namespace crashfit {

std::string format_location(const InputLocation& where) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    out += ": ";
  } else if (where.line > 0) {
    // Text pasted on the command line or read from stdin still has a line worth pointing at.
    out += "line " + std::to_string(where.line) + ": ";
  }
  if (!where.key.empty()) out += where.key + ": ";
  return out;
}

// `where` is read for the what() text before it is moved into the member: the base class is
// initialised first.
InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(format_location(where) + message),
      where_(std::move(where)),
      message_(message) {}

std::string quote_for_message(std::string_view s, std::size_t max_chars, bool escape_quotes) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size() && i < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (escape_quotes && (c == '"' || c == '\\')) {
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
  if (s.size() > max_chars) out += "...";
  out += '"';
  return out;
}

}  // namespace crashfit

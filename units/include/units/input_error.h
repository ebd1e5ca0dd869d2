#pragma once
// The always-on error for bad user input (the first of the three error tiers in DEVELOPERS.md).
// Every message names where the bad value came from (file, line, key), the value and what was
// expected, so that a reconstructionist can fix the file without reading the source.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace crashfit {

struct InputLocation {
  std::string file;  // path as the user gave it; empty when the text did not come from a file
  int line = 0;      // 1-based; 0 when unknown
  std::string key;   // dotted TOML key, e.g. "vehicles[0].edrs[1].position"
};

// The prefix of InputError::what(), which is "FILE:LINE: KEY: MESSAGE". Unknown parts are left
// out: no file gives "line 12: KEY: " (or just "KEY: " without a line), no line gives "FILE: KEY: ",
// no key drops "KEY: ", and nothing known gives "". A line <= 0 counts as unknown.
std::string format_location(const InputLocation& where);

class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& message);
  const InputLocation& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

 private:
  InputLocation where_;
  std::string message_;
};

// A user's value quoted for a message: control characters escaped (\xNN), and the quote and the
// backslash too when escape_quotes is set; cut to max_chars with "..." after, because a garbage
// file must still give a readable one-line message.
std::string quote_for_message(std::string_view s, std::size_t max_chars, bool escape_quotes);

// A computation that could not be carried out on valid input (singular matrix, solver failure).
// The CLI maps it to exit code 1; library code that can fail numerically returns a status instead
// and only the edge turns it into this exception.
class ComputationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace crashfit

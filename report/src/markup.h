#pragma once
// Text inside XML and HTML (the SVG pictures and the case report): the five characters with a
// meaning in markup written as entities, so a scenario's names and sources show as typed.
#include <string>
#include <string_view>
#include <vector>

namespace crashfit::report {

std::string xml_escape(std::string_view text);

// Words (split at spaces) folded into lines of at most `max_chars` characters, counted as UTF-8
// code points, so that a caption stays inside a drawing's width; a longer word has a line alone.
std::vector<std::string> wrap_words(const std::string& text, std::size_t max_chars);

}  // namespace crashfit::report

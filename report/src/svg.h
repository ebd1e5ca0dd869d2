#pragma once
// The SVG pictures' common markup, written once: every picture opens with its root element (its
// size in px, sans-serif text) and a white background, so that it reads the same on a dark page.
#include <string>

namespace crashfit::report {

// "<svg xmlns=... width="W" height="H"[ viewBox="V"] font-family="sans-serif" font-size="F">" and
// the white background rect, each on its own line. The numbers come formatted by the caller (the
// pictures keep their own precision); `view_box` is left out when empty.
std::string svg_open(const std::string& width, const std::string& height, const std::string& font_size,
                     const std::string& view_box = "");

}  // namespace crashfit::report

#include "svg.h"

namespace crashfit::report {

std::string svg_open(const std::string& width, const std::string& height, const std::string& font_size,
                     const std::string& view_box) {
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  out += width;
  out += "\" height=\"";
  out += height;
  if (!view_box.empty()) {
    out += "\" viewBox=\"";
    out += view_box;
  }
  out += "\" font-family=\"sans-serif\" font-size=\"";
  out += font_size;
  out += "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  return out;
}

}  // namespace crashfit::report

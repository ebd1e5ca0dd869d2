#include "html_parts.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "markup.h"

namespace crashfit::report::html {

std::string html_table(const Table& t, const std::string& caption) {
  auto right = [&](std::size_t col) { return col < t.right_align.size() && t.right_align[col]; };
  std::string out = "<table>";
  if (!caption.empty()) out += "<caption>" + xml_escape(caption) + "</caption>";
  out += "<thead><tr>";
  for (std::size_t i = 0; i < t.header.size(); ++i) out += std::string(right(i) ? "<th class=\"num\">" : "<th>") + xml_escape(t.header[i]) + "</th>";
  out += "</tr></thead><tbody>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) out += std::string(right(i) ? "<td class=\"num\">" : "<td>") + xml_escape(row[i]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string as_printed(const std::string& command, const std::string& text) {
  return "<details><summary>The full output of <code>" + xml_escape(command) + "</code></summary><pre>" + xml_escape(text) +
         "</pre></details>\n";
}

std::pair<double, double> svg_size(const std::string& svg) {
  const std::string tag = svg.substr(0, svg.find('>'));
  auto attribute = [&](const char* name) {
    const std::size_t at = tag.find(std::string(" ") + name + "=\"");
    return at == std::string::npos ? 0.0 : std::atof(tag.c_str() + at + std::strlen(name) + 3);
  };
  return {attribute("width"), attribute("height")};
}

std::string scalable(const std::string& svg, double width_px, double height_px) {
  if (svg.rfind("<svg ", 0) != 0 || svg.find(" viewBox=") < svg.find('>')) return svg;
  char box[64];
  std::snprintf(box, sizeof box, "<svg viewBox=\"0 0 %.2f %.2f\" ", width_px, height_px);
  return box + svg.substr(5);
}

std::string scalable(const std::string& svg) {
  const auto [w, h] = svg_size(svg);
  return w > 0.0 && h > 0.0 ? scalable(svg, w, h) : svg;
}

std::vector<ShownEvent> shown_events(const CaseResults& c) {
  std::vector<ShownEvent> out;
  if (c.fit && c.fit->event && c.fit->scenario) {
    out.push_back({"fitted", "the reconstruction: the fitted event at the best point", c.fit->scenario.get(), &*c.fit->event});
    out.push_back({"file", "the file's motion ([impact.motion_k], where the fit starts)", c.scenario, &c.event});
  } else {
    out.push_back({"file", c.fit ? "the file's motion ([impact.motion_k]; the fit found no point to show)" : "the file's motion",
                   c.scenario, &c.event});
  }
  return out;
}

}  // namespace crashfit::report::html

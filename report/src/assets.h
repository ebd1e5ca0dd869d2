#pragma once
// The case report's style sheet (report/assets/report.css) and script (report/assets/report.js),
// compiled in at build time (cmake/embed.cmake), so that the page is written whole wherever crashfit
// runs. Their bytes are the files' bytes.
//
// The script zooms and pans by the SVG viewBox and plays back the embedded path samples. An
// earth-frame point is placed as the plan view places it (report/plan_view.h, playback_layer):
// px = (X − origin_x)·scale, py = top + (Y − origin_y)·scale, the outline's vertices taken to the
// earth frame by x_W = Rot(ψ)·x_B + r_W (vehicle/outline.h).
#include <string_view>

namespace crashfit::report {

std::string_view report_css();
std::string_view report_js();

}  // namespace crashfit::report

#pragma once
// The parts of the case report's page (report/html_report.h), one file per part: the summary
// (html_summary.cpp), the plan view and playback (html_plan.cpp), the stages' tables (the EDR
// correction, the impact, the rest: html_stages.cpp), the studies (the Monte Carlo, the fit, the
// posterior, the position maps: html_studies.cpp) and the provenance (html_provenance.cpp); the
// pieces they share are in html_parts.cpp. Each section returns its <section> element.
#include <string>
#include <utility>
#include <vector>

#include "report/format.h"
#include "report/html_report.h"
#include "report/table.h"

namespace crashfit::report::html {

// The names every part uses.
using sim::Vec2;
using units::Dimension;
using units::DisplaySystem;
using units::kRadToDeg;
using units::wrap_deg;

// A report::Table as an HTML table; right-aligned columns get class "num".
std::string html_table(const Table& t, const std::string& caption = "");

// A text report exactly as the CLI prints it, folded away.
std::string as_printed(const std::string& command, const std::string& text);

// The width and height attributes of an SVG's opening tag (0 where absent).
std::pair<double, double> svg_size(const std::string& svg);

// An SVG drawn for a fixed size, made to scale with the page: the viewBox of its own width and
// height (histogram_svg gives none), so CSS can size it without cropping.
std::string scalable(const std::string& svg, double width_px, double height_px);
// scalable() for an SVG whose opening tag gives its size as width="W" height="H".
std::string scalable(const std::string& svg);

// The events the page draws: the fitted event first when there is one (the reconstruction), then
// the file's own motion ([impact.motion_k], which the fit starts from).
struct ShownEvent {
  std::string id;     // "fitted", "file": the data-event of its plan view and playback data
  std::string label;  // for the choice and the table headings
  const scenario::Scenario* scenario = nullptr;
  const sim::EventResult* event = nullptr;
};

std::vector<ShownEvent> shown_events(const CaseResults& c);

std::string summary_section(const CaseResults& c, const Display& d);
std::string plan_section(const CaseResults& c, const Display& d, const HtmlReportDef& def);
std::string correction_section(const CaseResults& c, const Display& d);
std::string impact_section(const CaseResults& c, const Display& d);
std::string rest_section(const CaseResults& c, const Display& d);
std::string monte_carlo_section(const uncertainty::McResult& mc, const Display& d, const HtmlReportDef& def,
                                const std::string& version);
std::string fit_section(const FitCase& f, const Display& d, const std::string& version);
std::string posterior_section(const optimizer::FitProblem& p, const inference::EventPosterior& r, const Display& d);
std::string maps_section(const CaseResults& c, const MapCase& m, const Display& d);
std::string provenance_section(const CaseResults& c, const Provenance& p);

}  // namespace crashfit::report::html

#include "report/html_report.h"

#include <utility>

#include "assets.h"
#include "html_parts.h"
#include "markup.h"

namespace crashfit::report {

using units::DisplaySystem;

FitCase fit_case(optimizer::FitProblem problem, optimizer::FitResult result) {
  FitCase f{std::move(problem), std::move(result), std::make_unique<scenario::Scenario>(), std::nullopt, {}};
  sim::EventResult event;
  if (optimizer::evaluate(f.problem, f.result.x_best, f.scenario.get(), &event).ok) {
    f.cross_check = fit_cross_check(*f.scenario, event);
    f.event = std::move(event);
  } else {
    f.scenario.reset();
  }
  return f;
}

HtmlReportDef html_report_defaults() {
  HtmlReportDef def{plan_view_defaults(), histogram_svg_defaults()};
  def.plan_view.playback_layer = true;
  def.plan_view.font_px = 22.0;
  return def;
}

std::string html_report(const CaseResults& c, const Provenance& p, DisplaySystem display, const HtmlReportDef& def) {
  const scenario::Scenario& s = *c.scenario;
  const Display d{display};
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                     // Nothing may be fetched: the page is the whole report.
                     "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
                     "script-src 'unsafe-inline'; img-src data:\">\n"
                     "<meta name=\"generator\" content=\"crashfit " + xml_escape(p.version) + "\">\n"
                     "<title>" + xml_escape(s.name) + ": crashfit case report</title>\n<style>\n" + std::string(report_css()) + "</style>\n</head>\n<body>\n";
  page += "<header><h1>" + xml_escape(s.name) + "</h1><p>crashfit case report, version " + xml_escape(p.version) + ". Display units: " +
          (display == DisplaySystem::US ? "US customary (mph, ft, lbf, deg)" : "SI (km/h, m, kg, deg)") + ".</p>\n"
          "<nav><a href=\"#summary\">Summary</a><a href=\"#plan\">Plan view</a><a href=\"#correction\">EDR correction</a>"
          "<a href=\"#impact\">Impact</a><a href=\"#rest\">Rest</a>" +
          std::string(c.monte_carlo ? "<a href=\"#monte-carlo\">Monte Carlo</a>" : "") +
          std::string(c.fit ? "<a href=\"#fit\">Fit</a>" : "") +
          std::string(c.fit && c.posterior ? "<a href=\"#posterior\">Posterior</a>" : "") + std::string(c.maps ? "<a href=\"#maps\">EDR maps</a>" : "") +
          "<a href=\"#provenance\">Provenance</a></nav></header>\n<main>\n";
  page += html::summary_section(c, d);
  page += html::plan_section(c, d, def);
  page += html::correction_section(c, d);
  page += html::impact_section(c, d);
  page += html::rest_section(c, d);
  if (c.monte_carlo) page += html::monte_carlo_section(*c.monte_carlo, d, def, p.version);
  if (c.fit) page += html::fit_section(*c.fit, d, p.version);
  if (c.fit && c.posterior) page += html::posterior_section(c.fit->problem, *c.posterior, d);
  if (c.maps) page += html::maps_section(c, *c.maps, d);
  page += html::provenance_section(c, p);
  page += "</main>\n<script>\n" + std::string(report_js()) + "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace crashfit::report

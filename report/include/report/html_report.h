#pragma once
// The case report of `crashfit report`: one self-contained HTML page per scenario, for a colleague,
// a client or a court. Everything is inline (SVG, and the CSS and short script of report/assets/,
// compiled in: report/src/assets.h); the page fetches nothing, so it opens anywhere with no network.
//
// The page shows: a summary that opens with the reconstruction when the scenario has [fit] (each
// parameter's profile interval and whether the evidence determines it, the Δv, the closing speed,
// the agreement with the EDRs and whether that is independent of the fit), then the scenario, the
// vehicles and the evidence with its sources; the scaled plan view (report/plan_view.h) with zoom
// buttons, wheel zoom and drag to pan, and playback of the simulated motion (play, pause, a time
// scrubber, speed buttons, each vehicle's speed and yaw rate at the current time) from the path
// samples embedded as SI JSON, both of the fitted event when there is a fit, with the file's own
// motion ([impact.motion_k]) as a labelled alternative; the tables of the EDR correction
// (edr/scenario_correction.h), the impact (sim/impact_stage.h) and the rest poses against the
// evidence (sim/event.h), of the fitted event and of the file's motion; when the scenario has
// [uncertainty], the Monte Carlo (uncertainty/monte_carlo.h) with its histograms; when it has
// [fit], the fit (optimizer/fit.h): the configuration and its targets, the profiles (table and
// pictures), residuals, the convergence trace and the cross-check of the fitted Δv against the
// EDRs; then the posterior of the same configuration (each quantity's posterior intervals beside
// its prior's, R̂ and ESS, the predictive of each target, the corner and trace plots); the EDR position maps of `crashfit map` when the scenario has EDRs and an accelerometer at
// the CG; and the provenance: the crashfit version, the SHA-256 of the scenario file, the seed, the
// solver tolerances, the wall time and the command line that reproduces the page.
//
// The page's script finds its parts by these names, which tests/browser/report_test.mjs also uses:
// one .plan-event[data-event] per event shown ("fitted", "file"), each holding its plan view, of
// which one is shown (the others hidden) and chosen by the radio buttons input[name="event"]; in
// each, the <g class="vehicle" data-id> groups with their .at-impact and .at-rest outlines, the
// playback layer <g class="playback"> with one .playback-vehicle polygon per vehicle, and the
// labels (<g class="labels">); the controls #play, #pause, #scrubber, .speed buttons, #zoom-in,
// #zoom-out, #zoom-reset; the time #time and one .readout[data-id] per vehicle; and the JSON in
// <script id="playback-data"> (events[], each with id, label, t_end_s and vehicles[]).
#include <memory>
#include <optional>
#include <string>

#include "edr/correction.h"
#include "edr/scenario_correction.h"
#include "edr/position_map.h"
#include "inference/event_posterior.h"
#include "optimizer/fit.h"
#include "report/fit_report.h"
#include "report/map_report.h"
#include "report/mc_histogram.h"
#include "report/plan_view.h"
#include "scenario/scenario.h"
#include "sim/event.h"
#include "uncertainty/monte_carlo.h"
#include "units/units.h"

namespace crashfit::report {

// Everything the page shows, computed by the caller (app/src/report_command.cpp runs the stages).
// The pointers in `event` and `correction` point into `*scenario`, which must outlive this.
// The fit of a scenario with [fit] (optimizer/fit.h), with its best point simulated again: the
// fitted scenario and event (null and nullopt when no evaluation succeeded; the event points into
// *scenario) and the cross-check of its Δv.
struct FitCase {
  optimizer::FitProblem problem;
  optimizer::FitResult result;
  std::unique_ptr<scenario::Scenario> scenario;
  std::optional<sim::EventResult> event;
  std::vector<CrossCheckRow> cross_check;  // empty when no evaluation succeeded
};

// The FitCase of a finished fit: the best point applied and simulated, and its cross-check.
FitCase fit_case(optimizer::FitProblem problem, optimizer::FitResult result);

// The EDR position maps of `crashfit map` (edr/position_map.h): the paper's Figures 27-32.
struct MapCase {
  edr::MapTruth truth;
  std::vector<edr::MapFigure> figures;
};

struct CaseResults {
  const scenario::Scenario* scenario = nullptr;
  std::optional<edr::ScenarioCorrection> correction;  // nullopt: the scenario has no EDRs
  edr::CorrectionDef correction_def;
  sim::EventResult event;
  std::optional<uncertainty::McResult> monte_carlo;   // nullopt: the scenario has no [uncertainty]
  std::optional<FitCase> fit;                         // nullopt: the scenario has no [fit]
  std::optional<MapCase> maps;                        // nullopt: no EDRs, or no accelerometer truth
  // The posterior of the fit's configuration (inference/event_posterior.h); nullopt: no [fit], or
  // not asked for (crashfit report --posterior-draws 0).
  std::optional<inference::EventPosterior> posterior;
};

// How the page was made.
struct Provenance {
  std::string version;          // crashfit version (git describe, app/src/version.h)
  std::string scenario_sha256;  // SHA-256 of the scenario file's bytes (geom/sha256.h)
  std::string command_line;     // the command that reproduces the page
  double wall_time_s = 0.0;     // loading the scenario to rendering the page
};

struct HtmlReportDef {
  PlanViewDef plan_view;
  HistogramSvgDef histogram;
};
// plan_view = plan_view_defaults() with playback_layer = true (the page moves the vehicles);
// histogram = histogram_svg_defaults().
HtmlReportDef html_report_defaults();

// The page. Numbers in tables are in `display` units; the embedded JSON is SI with the unit in
// each key (CONVENTIONS.md), with the factors the script uses to show speed and yaw rate in
// display units. A stage that failed (the impulse model refused the impact, a trajectory did not
// reach rest) is shown as such, not left out.
std::string html_report(const CaseResults& c, const Provenance& p, units::DisplaySystem display, const HtmlReportDef& def);

}  // namespace crashfit::report

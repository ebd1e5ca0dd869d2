// The studies' sections of the case report (report/src/html_studies.cpp): the Monte Carlo with its
// histograms, the fit (and the summary's reconstruction from it), the position maps; a fit that is
// inconsistent or failed is shown as such.
#include "html_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "markup.h"
#include "report/table.h"
#include "tests/support/fixed_object.h"
#include "tests/support/html_case.h"
#include "vehicle/outline.h"

namespace crashfit::report {
namespace report_html_studies_test {

using namespace crashfit::test;  // the page readers and the IPTM case (tests/support/html_case.h)

TEST(HtmlReport, MonteCarloSectionWithHistograms) {
  const auto k = case_of(scenario::load_scenario_file(kScenario), 2000);
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::SI, html_report_defaults());
  EXPECT_NE(p.find("id=\"monte-carlo\""), std::string::npos);
  // |Δv| and the closing speed (the Chevy was at rest: a known closing direction) of each EDR under
  // each corridor.
  EXPECT_EQ(count(p, "<figure><svg"), static_cast<int>(2 * k->c.monte_carlo->runs.size()));
  // Each scales with the page (a viewBox of its drawn size) rather than being cropped.
  const HistogramSvgDef h = html_report_defaults().histogram;
  EXPECT_EQ(count(p, "<figure><svg viewBox=\"0 0 " + fixed(h.width_px, 2) + " " + fixed(h.height_px, 2) + "\" xmlns="),
            static_cast<int>(2 * k->c.monte_carlo->runs.size()));
  EXPECT_EQ(k->c.monte_carlo->runs.size(), 2 * k->c.correction->edrs.size());
  EXPECT_NE(p.find("km/h"), std::string::npos);
  // The corridor is named as `crashfit mc --corridor` names it: "none" and "paper", never "yes".
  const std::string mc = between(p, "<section id=\"monte-carlo\">", "</section>");
  EXPECT_EQ(count(mc, "<td>none</td>"), static_cast<int>(k->c.correction->edrs.size()));
  EXPECT_EQ(count(mc, "<td>paper</td>"), static_cast<int>(k->c.correction->edrs.size()));
  EXPECT_EQ(mc.find("<td>yes</td>"), std::string::npos);
}

// The fit of the bundled [fit] section (cheap "fixed" profiles and a small budget: the page, not the
// fit, is under test) and the paper's position maps: the summary opens with the reconstruction
// (each parameter's interval and whether the evidence determines it, the Δv, the closing speed,
// the agreement with the EDRs); the plan view and playback show the fitted event first and the
// file's motion as the alternative; the fit section holds each parameter, each target's
// residuals, the cross-check row of every EDR and instrument, the profiles and the convergence
// trace; one figure per map, all inline.
// An impact with a fixed object, fitted: the page names the object, shows the one vehicle, and
// has no EDR correction (a two-vehicle model).
TEST(HtmlReport, FixedObjectImpactWithAFit) {
  auto k = std::make_unique<Case>();
  k->s = test::object_scenario("model = \"full\"\nfriction = 0.6\n",
                               "position = [\"0 m\", \"0 m\"]\nheading = \"0 deg\"\nspeed = \"40 mph\"\nyaw_rate = \"0 deg/s\"\n",
                               test::wall_at(1.7));
  for (auto& w : *k->s.vehicles[0].wheels) w.mode = scenario::WheelMode::Locked;
  k->c.scenario = &k->s;
  k->c.event = sim::simulate_event(k->s);
  ASSERT_EQ(k->c.event.vehicles.size(), 1u);
  scenario::RestEvidence r;
  r.vehicle = "car";
  r.position_W_m = k->c.event.vehicles[0].trajectory.rest_position_W_m;
  r.source = "synthetic";
  k->s.evidence.rests.push_back(r);
  scenario::FitSpec def;
  scenario::FitParameterSpec speed;
  speed.kind = scenario::FitParameterKind::Speed;
  speed.vehicle = "car";
  speed.initial = 15.0;
  speed.lower = 5.0;
  speed.upper = 30.0;
  def.parameters.push_back(speed);
  scenario::FitTargetSpec rest;
  rest.kind = scenario::FitTargetKind::Rest;
  rest.vehicle = "car";
  rest.tolerance_position_m = 0.3;
  def.targets.push_back(rest);
  def.max_evaluations = 200;
  def.profile = scenario::FitProfileMode::None;
  optimizer::FitProblem problem = optimizer::make_fit_problem(k->s, def);
  optimizer::FitResult result = optimizer::run_fit(problem, optimizer::fit_options(def));
  k->c.fit = fit_case(std::move(problem), std::move(result));
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::SI, html_report_defaults());
  EXPECT_NE(p.find("Fixed object: rigid wall (rigid wall, infinite mass"), std::string::npos);
  EXPECT_NE(p.find("class=\"fixed-object\""), std::string::npos);
  EXPECT_NE(p.find("car.speed"), std::string::npos);
  EXPECT_EQ(p.find(">nan"), std::string::npos);  // no number cell is NaN ("provenance" holds "nan")
  EXPECT_EQ(p.find("vehicle_2"), std::string::npos);
}

TEST(HtmlReport, FitAndPositionMapSections) {
  auto k = case_of(scenario::load_scenario_file(kScenario));
  ASSERT_TRUE(k->s.fit.has_value());
  scenario::FitSpec def = *k->s.fit;
  def.profile = scenario::FitProfileMode::Fixed;
  def.max_evaluations = 300;
  optimizer::FitProblem problem = optimizer::make_fit_problem(k->s, def);
  optimizer::FitResult result = optimizer::run_fit(problem, optimizer::fit_options(def));
  k->c.fit = fit_case(std::move(problem), std::move(result));
  ASSERT_TRUE(k->c.fit->event.has_value());
  const std::size_t rows = k->c.fit->cross_check.size();
  MapCase m;
  m.truth = edr::map_truth(k->s, "");
  m.figures = edr::paper_figures(k->s, m.truth, edr::position_map_defaults());
  const std::size_t figures = m.figures.size();
  k->c.maps = std::move(m);
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::US, html_report_defaults());

  // The summary's first part is the reconstruction, with every parameter's interval and verdict.
  const std::string summary = between(p, "<section id=\"summary\">", "</section>");
  EXPECT_EQ(summary.find("<div id=\"reconstruction\">"), summary.find("</h2>") + 6);
  const std::string rec = between(summary, "<div id=\"reconstruction\">", "</div>");
  const auto& r = k->c.fit->result;
  for (std::size_t i = 0; i < k->c.fit->problem.parameters.size(); ++i) {
    const auto& q = k->c.fit->problem.parameters[i];
    EXPECT_NE(rec.find("<td>" + q.name + "</td>"), std::string::npos) << q.name;
    EXPECT_NE(rec.find("<td>" + xml_escape(determination_text(r, i)) + "</td>"), std::string::npos) << q.name;
  }
  const double v_buick = k->c.fit->event->impact.input.state_2.v_W_mps.norm();
  EXPECT_NEAR(v_buick, r.x_best[0], 1e-9);  // the fitted event is the best point's
  EXPECT_NE(rec.find("Closing speed (|v2 − v1| before the impact) " + fixed(units::from_si(v_buick, "mph"), 2) + " mph"),
            std::string::npos);
  for (const char* part : {"EDR A ", "EDR D ", "The Δv cross-check is independent of the fit"})
    EXPECT_NE(rec.find(part), std::string::npos) << part;
  // The plan view: the fitted event first (checked), the file's motion hidden; the playback data
  // of the fitted event start from its post-impact state, not the file's.
  EXPECT_NE(p.find("<input type=\"radio\" name=\"event\" value=\"fitted\" checked>"), std::string::npos);
  EXPECT_NE(p.find("<div class=\"plan-event\" data-event=\"file\" hidden"), std::string::npos);
  const nlohmann::json events = playback_data(p)["events"];
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["id"], "fitted");
  EXPECT_EQ(events[1]["id"], "file");
  const sim::BodyImpact* fitted[] = {&k->c.fit->event->impact.result.body_1, &k->c.fit->event->impact.result.body_2};
  const sim::BodyImpact* file[] = {&k->c.event.impact.result.body_1, &k->c.event.impact.result.body_2};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& v = events[0]["vehicles"][i];
    const Vec2 v0(v["vx_W_mps"][0].get<double>(), v["vy_W_mps"][0].get<double>());
    EXPECT_LT((v0 - fitted[i]->v_W_post_mps).norm(), 1e-12);
    const auto& w = events[1]["vehicles"][i];
    EXPECT_LT((Vec2(w["vx_W_mps"][0].get<double>(), w["vy_W_mps"][0].get<double>()) - file[i]->v_W_post_mps).norm(), 1e-12);
  }
  EXPECT_EQ(count(p, "<g class=\"vehicle\""), 4);  // two events, two vehicles each

  const std::string fit = between(p, "<section id=\"fit\">", "</section>");
  ASSERT_FALSE(fit.empty());
  for (const auto& q : k->c.fit->problem.parameters) EXPECT_NE(fit.find("<td>" + q.name + "</td>"), std::string::npos) << q.name;
  for (const auto& t : r.best.targets) EXPECT_NE(fit.find("<td>" + t.name + "</td>"), std::string::npos) << t.name;
  EXPECT_EQ(rows, 7u);  // EDRs A-D, two accelerometers, the rate gyro
  for (const char* source : {"EDR A", "EDR B", "EDR C", "EDR D", "accelerometer cg-global", "rate gyro"})
    EXPECT_NE(fit.find(source), std::string::npos) << source;
  EXPECT_EQ(count(fit, "<svg viewBox="), 2);  // the profiles and the trace, each given a viewBox to scale
  EXPECT_NE(p.find("<a href=\"#fit\">"), std::string::npos);

  const std::string maps = between(p, "<section id=\"maps\">", "</section>");
  ASSERT_FALSE(maps.empty());
  EXPECT_EQ(figures, 10u);  // Figures 27, 28, 29, 30, 31a-b, 32a-d
  EXPECT_EQ(count(maps, "<figure><svg viewBox="), static_cast<int>(figures));
  EXPECT_NE(maps.find("R0"), std::string::npos);
  // Still self-contained: the only URLs are SVG namespace names.
  EXPECT_EQ(count(p, "://"), count(p, "xmlns=\"http://www.w3.org/2000/svg\""));
}

// A fit whose best point misses its evidence (the Chevy's rest moved to 600 ft) is shown as
// inconsistent in the summary and the fit section.
TEST(HtmlReport, InconsistentFitIsShownAsSuch) {
  scenario::Scenario s = scenario::load_scenario_file(kScenario);
  s.evidence.rests[0].cg_displacement_m = 600 * 0.3048;
  auto k = case_of(s);
  scenario::FitSpec def = *k->s.fit;
  def.profile = scenario::FitProfileMode::None;
  def.max_evaluations = 60;
  optimizer::FitProblem problem = optimizer::make_fit_problem(k->s, def);
  optimizer::FitResult result = optimizer::run_fit(problem, optimizer::fit_options(def));
  ASSERT_FALSE(result.quality.consistent);
  k->c.fit = fit_case(std::move(problem), std::move(result));
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::US, html_report_defaults());
  const std::string summary = between(p, "<section id=\"summary\">", "</section>");
  EXPECT_NE(summary.find("<p class=\"failed\" id=\"fit-inconsistent\">The fit does not reproduce the evidence: the residual of "
                         "chevy.rest.displacement"),
            std::string::npos)
      << summary.substr(0, 3000);
  EXPECT_NE(between(p, "<section id=\"fit\">", "</section>").find("<span class=\"failed\">inconsistent</span>"), std::string::npos);
}

// A fit in which no evaluation succeeds still gives a page, which says so; the plan view then shows
// the file's motion alone.
TEST(HtmlReport, FailedFitIsShownAsFailed) {
  scenario::Scenario s = scenario::load_scenario_file(kScenario);
  auto k = case_of(s);
  scenario::Scenario broken = k->s;
  broken.trajectory.rtol = 1e-300;
  broken.trajectory.atol = 1e-300;
  scenario::FitSpec def = *broken.fit;
  def.profile = scenario::FitProfileMode::None;
  def.max_evaluations = 20;
  optimizer::FitProblem problem = optimizer::make_fit_problem(broken, def);
  optimizer::FitResult result = optimizer::run_fit(problem, optimizer::fit_options(def));
  ASSERT_FALSE(result.best.ok);
  k->c.fit = fit_case(std::move(problem), std::move(result));
  EXPECT_FALSE(k->c.fit->event.has_value());
  const std::string p = html_report(k->c, provenance_of(k->s), units::DisplaySystem::US, html_report_defaults());
  const std::string fit = between(p, "<section id=\"fit\">", "</section>");
  EXPECT_NE(fit.find("No evaluation succeeded: chevy"), std::string::npos) << fit.substr(0, 2000);
  EXPECT_NE(fit.find("solver failure (CV_TOO_MUCH_ACC)"), std::string::npos);
  EXPECT_NE(between(p, "<section id=\"summary\">", "</section>").find("No evaluation of the fit succeeded"), std::string::npos);
  EXPECT_EQ(playback_data(p)["events"].size(), 1u);
  EXPECT_NE(p.find("</html>"), std::string::npos);
}

}  // namespace report_html_studies_test
}  // namespace crashfit::report

#pragma once
// Test support for the case report's tests (tests/report_html_*_test.cpp): the stages as `crashfit
// report` runs them on a scenario, the IPTM page built once per test program (IptmReport), and
// readers of the page's text (elements, attributes, polygon points). Needs CRASHFIT_SOURCE_DIR.
#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geom/sha256.h"
#include "report/html_report.h"
#include "vehicle/crush_profile.h"

namespace crashfit::test {

using report::CaseResults;
using report::html_report;
using report::html_report_defaults;
using report::Provenance;
using sim::Vec2;

inline const std::string kScenario = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml";

inline int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The text between `open` (the first occurrence after `from`) and the next `close`.
inline std::string between(const std::string& text, const std::string& open, const std::string& close, std::size_t from = 0) {
  const std::size_t a = text.find(open, from);
  if (a == std::string::npos) return {};
  const std::size_t b = text.find(close, a + open.size());
  return b == std::string::npos ? std::string() : text.substr(a + open.size(), b - a - open.size());
}

// The whole element (from its '<' to its "/>") that holds `marker`, the first at or after `from`.
inline std::string element_with(const std::string& text, const std::string& marker, std::size_t from = 0) {
  const std::size_t at = text.find(marker, from);
  if (at == std::string::npos) return {};
  const std::size_t a = text.rfind('<', at), b = text.find("/>", at);
  return text.substr(a, b + 2 - a);
}

inline double attribute(const std::string& element, const std::string& name) {
  return std::stod(between(element, name + "=\"", "\""));
}

inline std::vector<Vec2> points_of(const std::string& element) {
  std::vector<Vec2> pts;
  std::istringstream in(between(element, "points=\"", "\""));
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    pts.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return pts;
}

struct Case {
  scenario::Scenario s;
  CaseResults c;
};

// The stages as `crashfit report` runs them, without the Monte Carlo unless asked for (with
// `mc_trials` trials).
inline std::unique_ptr<Case> case_of(scenario::Scenario s, std::uint64_t mc_trials = 0) {
  auto k = std::make_unique<Case>();
  k->s = std::move(s);
  vehicle::resolve_impulse_centroids(k->s);
  k->c.scenario = &k->s;
  k->c.correction_def = edr::correction_defaults();
  k->c.correction = edr::correct_scenario(k->s, std::nullopt, k->c.correction_def);
  k->c.event = sim::simulate_event(k->s);
  if (mc_trials > 0) {
    uncertainty::McConfig cfg;
    cfg.trials = mc_trials;
    cfg.corridors = {scenario::CorridorSpec{}, scenario::paper_corridor()};
    k->c.monte_carlo = uncertainty::run_monte_carlo(k->s, cfg);
  }
  return k;
}

inline Provenance provenance_of(const scenario::Scenario& s) {
  return {"v-test-1", geom::sha256_hex(s.text), "crashfit report scenarios/iptm-2018-test3.toml --out 'my out/'", 1.25};
}

class IptmReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    k_ = case_of(scenario::load_scenario_file(kScenario)).release();
    page_ = new std::string(html_report(k_->c, provenance_of(k_->s), units::DisplaySystem::US, html_report_defaults()));
  }
  static void TearDownTestSuite() {
    delete page_;
    delete k_;
  }
  static inline Case* k_ = nullptr;
  static inline std::string* page_ = nullptr;
};

inline nlohmann::json playback_data(const std::string& page) {
  return nlohmann::json::parse(between(page, "<script type=\"application/json\" id=\"playback-data\">", "</script>"));
}

// The playback data of the first (or only) event shown.
inline nlohmann::json first_event(const std::string& page) { return playback_data(page)["events"][0]; }

}  // namespace crashfit::test

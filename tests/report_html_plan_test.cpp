// The plan view and playback of the case report (report/src/html_plan.cpp): the plan view and the
// playback data agree with the simulation they show (positions, units, the continuity of the pose
// through the impact), and the labels are drawn last.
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
namespace report_html_plan_test {

using namespace crashfit::test;  // the page readers and the IPTM case (tests/support/html_case.h)

TEST_F(IptmReport, PlanViewHoldsEachVehicleAtImpactAtRestAndForPlayback) {
  const std::string& p = *page_;
  EXPECT_EQ(count(p, "<g class=\"vehicle\""), 2);
  EXPECT_EQ(count(p, "class=\"at-impact\""), 2);
  EXPECT_EQ(count(p, "class=\"at-rest\""), 2);
  EXPECT_EQ(count(p, "class=\"evidence-rest\""), 1);  // the Chevy's documented rest; the Buick's is not documented
  EXPECT_EQ(count(p, "class=\"pdof\""), 2);
  EXPECT_EQ(count(p, "class=\"playback-vehicle\""), 2);
  for (const char* control : {"id=\"play\"", "id=\"pause\"", "id=\"scrubber\"", "id=\"zoom-in\"", "id=\"zoom-out\"",
                              "id=\"zoom-reset\"", "class=\"speed\"", "class=\"readout\" data-id=\"chevy\"",
                              "class=\"readout\" data-id=\"buick\""}) {
    EXPECT_NE(p.find(control), std::string::npos) << control;
  }
}

TEST_F(IptmReport, PdofArrowsAreOppositeThroughTheImpactPoint) {
  // The impulse on vehicle 2 is −P (Newton's third law): the two arrows start at the impact point
  // and end symmetrically about it.
  const std::string a = element_with(*page_, "<line class=\"pdof\"");
  const std::string b = element_with(*page_, "<line class=\"pdof\"", page_->find(a) + a.size());
  EXPECT_DOUBLE_EQ(attribute(a, "x1"), attribute(b, "x1"));
  EXPECT_DOUBLE_EQ(attribute(a, "y1"), attribute(b, "y1"));
  // Written with 2 decimals: the midpoint of the tips is the start to within the rounding (0.005 px
  // each; measured 0.000-0.005 px).
  EXPECT_NEAR((attribute(a, "x2") + attribute(b, "x2")) / 2, attribute(a, "x1"), 0.01);
  EXPECT_NEAR((attribute(a, "y2") + attribute(b, "y2")) / 2, attribute(a, "y1"), 0.01);
}

TEST_F(IptmReport, PlaybackDataAreThePathsInSi) {
  const nlohmann::json all = playback_data(*page_);
  // The display factors: 1 mph = 0.44704 m/s exactly; 1 deg/s = π/180 rad/s.
  EXPECT_DOUBLE_EQ(all["speed_display_per_mps"].get<double>(), 1.0 / 0.44704);
  EXPECT_DOUBLE_EQ(all["yaw_rate_display_per_radps"].get<double>(), 180.0 / std::numbers::pi);
  EXPECT_EQ(all["speed_unit"], "mph");
  // Without a fit the one event is the file's motion.
  ASSERT_EQ(all["events"].size(), 1u);
  EXPECT_EQ(all["events"][0]["id"], "file");
  const nlohmann::json& j = all["events"][0];
  ASSERT_EQ(j["vehicles"].size(), 2u);
  double t_end = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& run = k_->c.event.vehicles[k];
    const auto& v = j["vehicles"][k];
    EXPECT_EQ(v["id"], run.vehicle->id);
    const auto& path = run.trajectory.path;
    ASSERT_EQ(v["t_s"].size(), path.size());
    // JSON keeps every double exactly (nlohmann writes the shortest round-trip form).
    for (std::size_t i = 0; i < path.size(); i += path.size() / 7 + 1) {
      EXPECT_EQ(v["t_s"][i].get<double>(), path[i].t_s);
      EXPECT_EQ(v["x_W_m"][i].get<double>(), path[i].r_W_m.x());
      EXPECT_EQ(v["y_W_m"][i].get<double>(), path[i].r_W_m.y());
      EXPECT_EQ(v["heading_rad"][i].get<double>(), path[i].heading_rad);
      EXPECT_EQ(v["yaw_rate_radps"][i].get<double>(), path[i].yaw_rate_radps);
    }
    // The last sample is the rest: speed and yaw rate below the rest thresholds.
    const std::size_t n = path.size() - 1;
    EXPECT_LT(std::hypot(v["vx_W_mps"][n].get<double>(), v["vy_W_mps"][n].get<double>()), run.model.def.rest_speed_mps);
    EXPECT_LT(std::abs(v["yaw_rate_radps"][n].get<double>()), run.model.def.rest_yaw_rate_radps);
    t_end = std::max(t_end, run.trajectory.end.t_s);
  }
  EXPECT_EQ(j["t_end_s"].get<double>(), t_end);
}

TEST_F(IptmReport, PlaybackStartsAtTheImpactPoseAndTheLayerScalePlacesIt) {
  const std::string& p = *page_;
  const std::string layer = between(p, "<g class=\"playback\"", ">");
  const double ox = attribute(layer, "data-origin-x-m"), oy = attribute(layer, "data-origin-y-m");
  const double scale = attribute(layer, "data-px-per-m"), top = attribute(layer, "data-top-px");
  // The impact point, drawn by the plan view, lands where the layer's scale puts it (rounding of
  // the drawing to 0.01 px; measured below 0.005 px).
  const std::string dot = element_with(p, "<circle class=\"impact-point\"");
  const Vec2 p_W = k_->c.event.impact.input.contact.p_W_m;
  EXPECT_NEAR(attribute(dot, "cx"), (p_W.x() - ox) * scale, 0.006);
  EXPECT_NEAR(attribute(dot, "cy"), top + (p_W.y() - oy) * scale, 0.006);

  // Each playback outline, placed by the script's rule from the first path sample, is the drawn one:
  // the pose is continuous through the (instantaneous) impact, so the path starts at the pre-impact
  // pose. It starts hidden: at t = 0 it lies on the outline at impact.
  const nlohmann::json j = first_event(p);
  const sim::BodyState* pre[] = {&k_->c.event.impact.input.state_1, &k_->c.event.impact.input.state_2};
  std::size_t from = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& v = j["vehicles"][k];
    EXPECT_NEAR(v["x_W_m"][0].get<double>(), pre[k]->r_W_m.x(), 1e-12);
    EXPECT_NEAR(v["y_W_m"][0].get<double>(), pre[k]->r_W_m.y(), 1e-12);
    EXPECT_NEAR(v["heading_rad"][0].get<double>(), pre[k]->heading_rad, 1e-12);
    const std::string poly = element_with(p, "class=\"playback-vehicle\"", from);
    from = p.find(poly, from) + poly.size();
    EXPECT_NE(poly.find("data-id=\"" + v["id"].get<std::string>() + "\""), std::string::npos);
    EXPECT_NE(poly.find("visibility=\"hidden\""), std::string::npos) << poly;
    const std::vector<Vec2> drawn = points_of(poly);
    ASSERT_EQ(drawn.size(), v["outline_B_m"].size());
    const double psi = v["heading_rad"][0].get<double>();
    const Vec2 r(v["x_W_m"][0].get<double>(), v["y_W_m"][0].get<double>());
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      const Vec2 b(v["outline_B_m"][i][0].get<double>(), v["outline_B_m"][i][1].get<double>());
      const Vec2 w = geom::point_to_W(b, r, psi);
      EXPECT_NEAR(drawn[i].x(), (w.x() - ox) * scale, 0.006);
      EXPECT_NEAR(drawn[i].y(), top + (w.y() - oy) * scale, 0.006);
    }
  }
}

// The labels are drawn after every fill and the playback layer, so nothing covers them.
TEST_F(IptmReport, LabelsAreDrawnLast) {
  const std::string& p = *page_;
  const std::size_t labels = p.find("<g class=\"labels\">");
  ASSERT_NE(labels, std::string::npos);
  EXPECT_GT(labels, p.rfind("class=\"playback-vehicle\""));
  EXPECT_GT(labels, p.rfind("class=\"at-rest\""));
  EXPECT_GT(labels, p.rfind("<circle class=\"impact-point\""));
  for (const char* text : {"chevy at rest</text>", "buick at rest</text>", "PDOF of chevy</text>", "PDOF of buick</text>"}) {
    EXPECT_GT(p.find(text), labels) << text;
  }
}

}  // namespace report_html_plan_test
}  // namespace crashfit::report

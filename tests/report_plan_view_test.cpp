// The plan view: what a reader must be able to find in it.
#include "report/plan_view.h"

#include <gtest/gtest.h>

#include "tests/support/fixed_object.h"
#include "vehicle/crush_profile.h"

namespace crashfit::report {
namespace report_plan_view_test {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PlanView, IptmHasEachVehicleAtImpactAndAtRest) {
  auto s = scenario::load_scenario_file(std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml");
  vehicle::resolve_impulse_centroids(s);
  const sim::EventResult e = sim::simulate_event(s);
  const std::string svg = plan_view_svg(s, e, units::DisplaySystem::US, plan_view_defaults());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"at-impact\""), 2);
  EXPECT_EQ(count(svg, "class=\"at-rest\""), 2);
  EXPECT_EQ(count(svg, "class=\"cg-path\""), 2);
  EXPECT_EQ(count(svg, "class=\"evidence-rest\""), 1);  // the Chevy's documented rest; the Buick's is not documented
  EXPECT_NE(svg.find("seen from above"), std::string::npos);
  EXPECT_NE(svg.find(" ft</text>"), std::string::npos);  // the scale bar in display units
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(count(svg, "<g class=\"vehicle\""), 2);
}

// An impact with a fixed object: the one vehicle at impact and at rest, the object drawn once, and
// one PDOF arrow (the object's −P is not drawn).
TEST(PlanView, FixedObjectImpactHasTheVehicleAndTheObject) {
  const auto s = test::object_scenario("model = \"full\"\nfriction = 0.6\n",
                                       "position = [\"0 m\", \"0 m\"]\nheading = \"0 deg\"\nspeed = \"40 mph\"\nyaw_rate = \"0 deg/s\"\n",
                                       test::wall_at(1.7));
  const sim::EventResult e = sim::simulate_event(s);
  ASSERT_EQ(e.vehicles.size(), 1u);
  auto def = plan_view_defaults();
  def.playback_layer = true;
  const std::string svg = plan_view_svg(s, e, units::DisplaySystem::SI, def);
  EXPECT_EQ(count(svg, "class=\"at-impact\""), 1);
  EXPECT_EQ(count(svg, "class=\"at-rest\""), 1);
  EXPECT_EQ(count(svg, "class=\"fixed-object\""), 1);
  EXPECT_EQ(count(svg, "class=\"pdof\""), 1);
  EXPECT_EQ(count(svg, "class=\"playback-vehicle\""), 1);
  EXPECT_NE(svg.find("rigid wall (fixed)"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(PlanView, PlaybackLayerOnlyWhenAskedForAndPdofOfBothVehicles) {
  auto s = scenario::load_scenario_file(std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml");
  vehicle::resolve_impulse_centroids(s);
  const sim::EventResult e = sim::simulate_event(s);
  PlanViewDef def = plan_view_defaults();
  const std::string still = plan_view_svg(s, e, units::DisplaySystem::US, def);
  EXPECT_EQ(still.find("playback"), std::string::npos);
  def.playback_layer = true;
  const std::string moving = plan_view_svg(s, e, units::DisplaySystem::US, def);
  EXPECT_EQ(count(moving, "<g class=\"playback\" data-origin-x-m="), 1);
  EXPECT_EQ(count(moving, "class=\"playback-vehicle\" data-id=\"chevy\""), 1);
  EXPECT_EQ(count(moving, "class=\"playback-vehicle\" data-id=\"buick\""), 1);
  // The layer adds only itself: the picture's own outlines are unchanged.
  EXPECT_EQ(count(moving, "class=\"at-impact\""), 2);
  EXPECT_EQ(count(moving, "class=\"at-rest\""), 2);
  // The impulse on each vehicle: +P on the Chevy, −P on the Buick.
  EXPECT_EQ(count(still, "class=\"pdof\""), 2);
  EXPECT_NE(still.find("PDOF of chevy"), std::string::npos);
  EXPECT_NE(still.find("PDOF of buick"), std::string::npos);
  EXPECT_STREQ(vehicle_colour(0), "#0072B2");
  EXPECT_STREQ(vehicle_colour(1), "#D55E00");
}

}  // namespace report_plan_view_test
}  // namespace crashfit::report

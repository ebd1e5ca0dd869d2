// The scenario loader as a whole (scenario/src/scenario.cpp): the bundled IPTM 2018 Test 3 file
// converts to the paper's numbers in SI, the documentation's example loads, mirrored() is an
// involution, the document's structure is checked, and a mutated file loads or throws InputError.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>

#include "scenario/scenario.h"
#include "tests/support/mirror.h"
#include "tests/support/scenario_text.h"

namespace crashfit::scenario {
namespace scenario_scenario_test {

using namespace fixture;
using test::mirrored;

// ---------------------------------------------------------------------------------------------
// The bundled scenario

TEST(BundledScenario, HeaderAndVehicles) {
  const Scenario s = load_scenario_file(bundled_path());
  EXPECT_EQ(s.file, bundled_path());
  EXPECT_EQ(s.text, read_text(bundled_path()));
  EXPECT_EQ(s.name, "IPTM 2018 Crash Test 3");
  EXPECT_EQ(s.display, units::DisplaySystem::US);
  EXPECT_EQ(s.seed, 20180521u);
  EXPECT_FALSE(s.description.empty());
  ASSERT_EQ(s.vehicles.size(), 2u);

  const VehicleSpec* chevy = find_vehicle(s, "chevy");
  ASSERT_NE(chevy, nullptr);
  EXPECT_EQ(chevy->name, "1998 Chevrolet Malibu LS");
  expect_rel(chevy->mass_kg, 2832 * kLbf_N / kG, "Chevy mass from 2832 lbf");
  expect_rel(*chevy->front_axle_weight_N, 1806 * kLbf_N, "Chevy front axle");
  expect_rel(*chevy->rear_axle_weight_N, 1026 * kLbf_N, "Chevy rear axle");
  expect_rel(chevy->length_m, 190 * kIn_m, "Chevy OL");
  expect_rel(chevy->wheelbase_m, 107 * kIn_m, "Chevy WB");
  const double a_chevy = 107.0 * 1026.0 / 2832.0 * kIn_m;  // a = WB·W_rear/W
  expect_rel(chevy->cg_to_front_axle_m, a_chevy, "Chevy a");
  expect_rel(*chevy->front_bumper_to_cg_m, 38 * kIn_m + a_chevy, "Chevy FBtoCG = overhang + a");
  expect_rel(*chevy->width_m, 68.0 * kIn_m, "Chevy width");
  expect_rel(*chevy->track_front_m, 59.9 * kIn_m, "Chevy front track");
  expect_rel(*chevy->track_rear_m, 59.4 * kIn_m, "Chevy rear track");
  expect_rel(*chevy->cg_height_m, 21 * kIn_m, "Chevy CG height");
  expect_rel(*chevy->yaw_inertia_kgm2, 1836.7 * kSlugFt2_kgm2, "Chevy yaw inertia, Table 3");

  const VehicleSpec* buick = find_vehicle(s, "buick");
  ASSERT_NE(buick, nullptr);
  EXPECT_EQ(buick->name, "2002 Buick LeSabre Custom");
  expect_rel(buick->mass_kg, 3755 * kLbf_N / kG, "Buick mass");
  expect_rel(buick->cg_to_front_axle_m, 112.0 * 1421.0 / 3755.0 * kIn_m, "Buick a");
  expect_rel(*buick->front_bumper_to_cg_m, 84.56 * kIn_m, "Buick FBtoCG, Appendix 2");
  expect_rel(buick->length_m, 200 * kIn_m, "Buick OL");
  expect_rel(buick->wheelbase_m, 112 * kIn_m, "Buick WB");
  expect_rel(*buick->yaw_inertia_kgm2, 2683.3 * kSlugFt2_kgm2, "Buick yaw inertia, Table 3");
  EXPECT_TRUE(buick->edrs.empty());
  EXPECT_EQ(find_vehicle(s, "lesabre"), nullptr);
}

TEST(BundledScenario, Edrs) {
  const Scenario s = load_scenario_file(bundled_path());
  const VehicleSpec& chevy = *find_vehicle(s, "chevy");
  ASSERT_EQ(chevy.edrs.size(), 4u);
  struct Expected {
    const char* id;
    double x_ft, y_ft, dvx_mph, dvy_mph;
  };
  // Table 1 / "EDR Measurements" / Table 3, with EDR D's Δv_y = −5.73 (Table 1 prints +5.73).
  const Expected table[] = {{"A", -7.80, -1.50, 5.09, -24.19},
                            {"B", -6.98, -1.50, 5.09, -21.01},
                            {"C", -0.67, 0.00, 0.64, -6.37},
                            {"D", 0.30, 0.73, 0.0, -5.73}};
  for (std::size_t i = 0; i < 4; ++i) {
    const EdrSpec& e = chevy.edrs[i];
    SCOPED_TRACE(e.id);
    EXPECT_EQ(e.id, table[i].id);
    EXPECT_EQ(e.axes, EdrAxes::Vehicle);
    // Paper, Experimental Set-up: trunk modules along the Chevy's −y, cabin modules along +y.
    EXPECT_TRUE(e.mounting_known);
    EXPECT_EQ(e.mounting_yaw_rad, (i < 2 ? -90.0 : 90.0) * kDeg_rad);
    expect_rel(e.r_BA_m.x(), table[i].x_ft * kFt_m, "x");
    expect_rel(e.r_BA_m.y(), table[i].y_ft * kFt_m, "y");
    expect_rel(e.dv_reading_mps.x(), table[i].dvx_mph * kMph_mps, "dv x");
    expect_rel(e.dv_reading_mps.y(), table[i].dvy_mph * kMph_mps, "dv y");
    EXPECT_EQ(e.dv_A_B_mps, e.dv_reading_mps);  // vehicle axes: no rotation
    EXPECT_FALSE(e.remark.empty());
    EXPECT_EQ(e.where.file, bundled_path());
    EXPECT_GT(e.where.line, 0);
  }
  EXPECT_LT(chevy.edrs[3].dv_A_B_mps.y(), 0.0);
  expect_rel(chevy.edrs[3].dv_A_B_mps.y(), -5.73 * kMph_mps, "EDR D y reading");
  EXPECT_EQ(chevy.edrs[0].remark, "In trunk near impulse");
}

TEST(BundledScenario, ImpactAndEvidence) {
  const Scenario s = load_scenario_file(bundled_path());
  ASSERT_TRUE(s.impact.has_value());
  const ImpactSpec& im = *s.impact;
  EXPECT_EQ(im.vehicle_1, "chevy");
  EXPECT_EQ(im.vehicle_2, "buick");
  expect_rel(im.r_1P_m.x(), -8.2 * kFt_m, "centroid_1 x");
  expect_rel(im.r_1P_m.y(), 1.46 * kFt_m, "centroid_1 y");
  expect_rel(im.r_2P_m.x(), 84.56 * kIn_m, "centroid_2 x = FBtoCG");
  expect_rel(im.r_2P_m.y(), 1.3 * kFt_m, "centroid_2 y");
  expect_rel(im.heading_2_in_1_rad, -90 * kDeg_rad, "heading");
  EXPECT_EQ(im.restitution, 0.15);
  EXPECT_EQ(im.at_rest, std::optional<std::string>("chevy"));

  const Evidence& ev = s.evidence;
  ASSERT_EQ(ev.impact_speeds.size(), 1u);
  EXPECT_EQ(ev.impact_speeds[0].vehicle, "buick");
  expect_rel(ev.impact_speeds[0].speed_mps, 27 * kMph_mps, "Buick impact speed");
  EXPECT_NE(ev.impact_speeds[0].source.find("VBox"), std::string::npos);

  ASSERT_EQ(ev.rests.size(), 1u);
  EXPECT_EQ(ev.rests[0].vehicle, "chevy");
  EXPECT_FALSE(ev.rests[0].position_W_m.has_value());
  EXPECT_FALSE(ev.rests[0].heading_rad.has_value());
  expect_rel(*ev.rests[0].cg_displacement_m, 15.3 * kFt_m, "rest CG displacement");
  expect_rel(*ev.rests[0].rotation_rad, 135 * kDeg_rad, "rest rotation");

  ASSERT_EQ(ev.accelerometers.size(), 2u);
  const AccelerometerEvidence& local = ev.accelerometers[0];
  const AccelerometerEvidence& global = ev.accelerometers[1];
  EXPECT_EQ(local.frame, AccelFrame::Local);
  EXPECT_EQ(global.frame, AccelFrame::Global);
  EXPECT_EQ(local.r_BA_m, Vec2::Zero());
  expect_rel(local.dv_mps.x(), 1.04 * kMph_mps, "local dv x");
  expect_rel(local.dv_mps.y(), -6.30 * kMph_mps, "local dv y");
  expect_rel(local.dv_uncertainty_mps->x(), 0.28 * kMph_mps, "local ± x");
  expect_rel(local.dv_uncertainty_mps->y(), 0.25 * kMph_mps, "local ± y");
  expect_rel(global.dv_mps.x(), 1.31 * kMph_mps, "global dv x");
  expect_rel(global.dv_mps.y(), -6.14 * kMph_mps, "global dv y");
  expect_rel(global.dv_uncertainty_mps->x(), 0.27 * kMph_mps, "global ± x");
  expect_rel(global.dv_uncertainty_mps->y(), 0.27 * kMph_mps, "global ± y");

  ASSERT_EQ(ev.yaw_rates.size(), 1u);
  expect_rel(*ev.yaw_rates[0].peak_radps, 204.5 * kDeg_rad, "peak yaw rate");
  expect_rel(*ev.yaw_rates[0].pulse_rotation_rad, 12.3 * kDeg_rad, "pulse rotation");
  expect_rel(*ev.yaw_rates[0].total_rotation_rad, 134.6 * kDeg_rad, "total rotation");

  ASSERT_EQ(ev.crush_profiles.size(), 2u);
  const CrushProfileEvidence& contact = ev.crush_profiles[0];
  const CrushProfileEvidence& induced = ev.crush_profiles[1];
  EXPECT_EQ(contact.label, "contact damage only");
  EXPECT_EQ(contact.side, Side::Right);
  EXPECT_EQ(side_name(contact.side), "right");
  expect_rel(contact.length_m, 23.0 * kIn_m, "L");
  expect_rel(contact.offset_m, -91.5 * kIn_m, "D");
  const double c_contact[] = {13.0, 16.5, 15.5, 14.0, 12.0, 8.0};
  const double c_induced[] = {13.0, 16.5, 13.0, 12.0, 3.0, 0.0};
  ASSERT_EQ(contact.depths_m.size(), 6u);
  ASSERT_EQ(induced.depths_m.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    expect_rel(contact.depths_m[i], c_contact[i] * kIn_m, "contact C_i");
    expect_rel(induced.depths_m[i], c_induced[i] * kIn_m, "induced C_i");
  }
  expect_rel(induced.length_m, 38.0 * kIn_m, "induced L");
  expect_rel(induced.offset_m, -84.0 * kIn_m, "induced D");
}

// Every number in the bundled file carries a citation or an ASSUMPTION marker: a line that
// assigns a value (outside the free-text strings) either has a comment itself or sits under a
// comment block. This keeps the file usable as a court exhibit.
TEST(BundledScenario, EveryPhysicalValueIsCommented) {
  std::istringstream in(read_text(bundled_path()));
  std::string line;
  bool comment_above = false;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const bool is_comment = line.rfind('#', 0) == 0;
    const bool has_unit_value =
        line.find("= \"") != std::string::npos &&
        (line.find(" in\"") != std::string::npos || line.find(" ft\"") != std::string::npos ||
         line.find(" mph\"") != std::string::npos || line.find(" lbf\"") != std::string::npos ||
         line.find(" deg") != std::string::npos || line.find("slug") != std::string::npos);
    if (has_unit_value) {
      EXPECT_TRUE(comment_above || line.find('#') != std::string::npos) << "line " << n << ": " << line;
    }
    if (is_comment) comment_above = true;
    if (line.rfind("[", 0) == 0) comment_above = false;
  }
  const std::string text = read_text(bundled_path());
  EXPECT_NE(text.find("ASSUMPTION:"), std::string::npos);
  EXPECT_NE(text.find("+5.73"), std::string::npos) << "the Table 1 sign discrepancy of EDR D is explained";
  EXPECT_NE(text.find("(1.29 mph, -3.94 mph)"), std::string::npos)
      << "the Table 1 CG accelerometer discrepancy";
}

// The bundled impact with a fixed object (scenarios/small-overlap-barrier.toml): the NHTSA entry's
// values, the barrier polygon in SI, no second vehicle, and every value with a unit commented (the
// rule of the test above).
TEST(BundledObjectScenario, LoadsAndEveryValueIsCommented) {
  const std::string path = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/small-overlap-barrier.toml";
  const Scenario s = load_scenario_file(path);
  ASSERT_EQ(s.vehicles.size(), 1u);
  EXPECT_NEAR(s.vehicles[0].mass_kg, 1450.1, 1e-9);  // NHTSA T509
  EXPECT_NEAR(*s.vehicles[0].yaw_inertia_kgm2, 2765.0, 1e-9);
  EXPECT_NEAR(*s.vehicles[0].width_m, 71.2 * 0.0254, 1e-12);
  EXPECT_NEAR(*s.vehicles[0].front_bumper_to_cg_m, 0.959 + 39 * 0.0254, 1e-12);
  ASSERT_TRUE(s.impact && s.impact->object);
  EXPECT_TRUE(s.impact->vehicle_2.empty());
  EXPECT_TRUE(s.impact->centroid_1_given);
  EXPECT_NEAR(s.impact->r_1P_m.y(), -0.375 * 71.2 * 0.0254, 1e-12);  // the middle of the outer 25 %
  const FixedObjectSpec& o = *s.impact->object;
  EXPECT_EQ(o.kind, FixedObjectKind::Polygon);
  ASSERT_EQ(o.polygon_W_m.size(), 4u);
  EXPECT_NEAR(o.polygon_W_m[0].y(), -17.8 * 0.0254, 1e-12);  // the barrier's edge: 25 % of the width in
  EXPECT_NEAR(s.impact->motion_1->v_W_mps.x(), 40 * 0.44704, 1e-12);
  std::istringstream in(read_text(path));
  std::string line;
  bool comment_above = false;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const bool has_unit_value = line.find("= \"") != std::string::npos &&
                                (line.find(" in\"") != std::string::npos || line.find(" ft\"") != std::string::npos ||
                                 line.find(" mph\"") != std::string::npos || line.find(" deg") != std::string::npos);
    if (has_unit_value) {
      EXPECT_TRUE(comment_above || line.find('#') != std::string::npos) << "line " << n << ": " << line;
    }
    if (line.rfind('#', 0) == 0) comment_above = true;
    if (line.rfind("[", 0) == 0) comment_above = false;
  }
}

TEST(InlineScenario, BaseLoads) {
  const Scenario s = parse_scenario(kBase, "test.toml");
  EXPECT_EQ(s.display, units::DisplaySystem::SI);
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_FALSE(s.vehicles[0].yaw_inertia_kgm2.has_value()) << "\"estimate\" leaves it to the vehicle module";
  EXPECT_FALSE(s.vehicles[0].front_bumper_to_cg_m.has_value());
  EXPECT_FALSE(s.vehicles[0].width_m.has_value());
  EXPECT_FALSE(s.vehicles[0].cg_height_m.has_value());
  expect_rel(s.vehicles[1].mass_kg, 1700.0, "mass given directly");
  expect_rel(s.vehicles[1].cg_to_front_axle_m, 1.2, "a given directly");
  EXPECT_FALSE(s.vehicles[1].front_axle_weight_N.has_value());
  EXPECT_FALSE(s.impact->at_rest.has_value());
  EXPECT_TRUE(s.evidence.rests.empty());
  EXPECT_EQ(s.description, "");
}

// The complete example of docs/scenario-format.md must stay a valid scenario.
TEST(InlineScenario, DocumentationExampleLoads) {
  const std::string doc = read_text(std::string(CRASHFIT_SOURCE_DIR) + "/docs/scenario-format.md");
  const std::size_t section = doc.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  const std::size_t begin = doc.find("```toml\n", section);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const Scenario s = parse_scenario(doc.substr(begin + 8, end - begin - 8), "scenario-format.md");
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].edrs.size(), 1u);
  EXPECT_EQ(s.impact->at_rest, std::optional<std::string>("sedan"));
  EXPECT_EQ(s.evidence.rests.size(), 2u);
  EXPECT_EQ(s.evidence.crush_profiles[0].depths_m.size(), 6u);
}

// ---------------------------------------------------------------------------------------------
// mirrored()

void expect_identical(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleSpec& u = a.vehicles[i];
    const VehicleSpec& v = b.vehicles[i];
    EXPECT_EQ(u.id, v.id);
    EXPECT_EQ(u.mass_kg, v.mass_kg);
    EXPECT_EQ(u.cg_to_front_axle_m, v.cg_to_front_axle_m);
    EXPECT_EQ(u.front_bumper_to_cg_m, v.front_bumper_to_cg_m);
    EXPECT_EQ(u.width_m, v.width_m);
    EXPECT_EQ(u.yaw_inertia_kgm2, v.yaw_inertia_kgm2);
    ASSERT_EQ(u.edrs.size(), v.edrs.size());
    for (std::size_t j = 0; j < u.edrs.size(); ++j) {
      EXPECT_EQ(u.edrs[j].r_BA_m, v.edrs[j].r_BA_m);
      EXPECT_EQ(u.edrs[j].mounting_yaw_rad, v.edrs[j].mounting_yaw_rad);
      EXPECT_EQ(u.edrs[j].dv_reading_mps, v.edrs[j].dv_reading_mps);
      EXPECT_EQ(u.edrs[j].dv_A_B_mps, v.edrs[j].dv_A_B_mps);
    }
  }
  ASSERT_EQ(a.impact.has_value(), b.impact.has_value());
  if (a.impact) {
    EXPECT_EQ(a.impact->r_1P_m, b.impact->r_1P_m);
    EXPECT_EQ(a.impact->r_2P_m, b.impact->r_2P_m);
    EXPECT_EQ(a.impact->heading_2_in_1_rad, b.impact->heading_2_in_1_rad);
    EXPECT_EQ(a.impact->restitution, b.impact->restitution);
    EXPECT_EQ(a.impact->at_rest, b.impact->at_rest);
  }
  const Evidence& x = a.evidence;
  const Evidence& y = b.evidence;
  ASSERT_EQ(x.rests.size(), y.rests.size());
  for (std::size_t i = 0; i < x.rests.size(); ++i) {
    EXPECT_EQ(x.rests[i].position_W_m, y.rests[i].position_W_m);
    EXPECT_EQ(x.rests[i].heading_rad, y.rests[i].heading_rad);
    EXPECT_EQ(x.rests[i].rotation_rad, y.rests[i].rotation_rad);
    EXPECT_EQ(x.rests[i].cg_displacement_m, y.rests[i].cg_displacement_m);
  }
  ASSERT_EQ(x.accelerometers.size(), y.accelerometers.size());
  for (std::size_t i = 0; i < x.accelerometers.size(); ++i) {
    EXPECT_EQ(x.accelerometers[i].r_BA_m, y.accelerometers[i].r_BA_m);
    EXPECT_EQ(x.accelerometers[i].dv_mps, y.accelerometers[i].dv_mps);
    EXPECT_EQ(x.accelerometers[i].dv_uncertainty_mps, y.accelerometers[i].dv_uncertainty_mps);
  }
  ASSERT_EQ(x.yaw_rates.size(), y.yaw_rates.size());
  for (std::size_t i = 0; i < x.yaw_rates.size(); ++i) {
    EXPECT_EQ(x.yaw_rates[i].peak_radps, y.yaw_rates[i].peak_radps);
    EXPECT_EQ(x.yaw_rates[i].pulse_rotation_rad, y.yaw_rates[i].pulse_rotation_rad);
    EXPECT_EQ(x.yaw_rates[i].total_rotation_rad, y.yaw_rates[i].total_rotation_rad);
  }
  ASSERT_EQ(x.crush_profiles.size(), y.crush_profiles.size());
  for (std::size_t i = 0; i < x.crush_profiles.size(); ++i) {
    EXPECT_EQ(x.crush_profiles[i].side, y.crush_profiles[i].side);
    EXPECT_EQ(x.crush_profiles[i].offset_m, y.crush_profiles[i].offset_m);
    EXPECT_EQ(x.crush_profiles[i].depths_m, y.crush_profiles[i].depths_m);
  }
}

// `outline`: a polygon in the vehicle frame, kept as given (vehicle::vehicle_outline checks its
// shape); too few points is refused at the key, and mirroring flips it.
TEST(VehicleOutlineKey, ParsedCheckedAndMirrored) {
  const std::string text = with(kBase, "yaw_inertia = \"estimate\"\n",
                                "yaw_inertia = \"estimate\"\noutline = [[\"2.3 m\", \"-0.9 m\"], [\"2.3 m\", \"0.9 m\"], "
                                "[\"-2.5 m\", \"0.9 m\"], [\"-2.5 m\", \"-0.9 m\"]]\n");
  const Scenario s = parse_scenario(text, "test.toml");
  ASSERT_TRUE(s.vehicles[0].outline_B_m);
  ASSERT_EQ(s.vehicles[0].outline_B_m->size(), 4u);
  EXPECT_EQ((*s.vehicles[0].outline_B_m)[1], Vec2(2.3, 0.9));
  EXPECT_EQ(s.vehicles[0].outline_where.line, line_starting(text, "outline"));
  EXPECT_FALSE(s.vehicles[1].outline_B_m);
  const Scenario m = mirrored(s);
  EXPECT_EQ((*m.vehicles[0].outline_B_m)[1], Vec2(2.3, -0.9));
  const std::string two = with(kBase, "yaw_inertia = \"estimate\"\n",
                               "yaw_inertia = \"estimate\"\noutline = [[\"2.3 m\", \"-0.9 m\"], [\"2.3 m\", \"0.9 m\"]]\n");
  expect_error(two, line_starting(two, "outline"), "vehicles[0].outline", {"at least 3 [x, y] points"});
}

TEST(Mirrored, TwiceIsTheIdentity) {
  const Scenario s = load_scenario_file(bundled_path());
  expect_identical(mirrored(mirrored(s)), s);
}

TEST(Mirrored, FlipsYAnglesAndSides) {
  const Scenario s = load_scenario_file(bundled_path());
  const Scenario m = mirrored(s);
  const EdrSpec& a = s.vehicles[0].edrs[0];
  const EdrSpec& ma = m.vehicles[0].edrs[0];
  EXPECT_EQ(ma.r_BA_m, Vec2(a.r_BA_m.x(), -a.r_BA_m.y()));
  EXPECT_EQ(ma.dv_A_B_mps, Vec2(a.dv_A_B_mps.x(), -a.dv_A_B_mps.y()));
  EXPECT_EQ(m.impact->r_1P_m, Vec2(s.impact->r_1P_m.x(), -s.impact->r_1P_m.y()));
  EXPECT_EQ(m.impact->r_2P_m, Vec2(s.impact->r_2P_m.x(), -s.impact->r_2P_m.y()));
  EXPECT_EQ(m.impact->heading_2_in_1_rad, -s.impact->heading_2_in_1_rad);
  EXPECT_EQ(m.impact->restitution, s.impact->restitution);
  EXPECT_EQ(*m.evidence.rests[0].rotation_rad, -*s.evidence.rests[0].rotation_rad);
  EXPECT_EQ(*m.evidence.rests[0].cg_displacement_m, *s.evidence.rests[0].cg_displacement_m);
  EXPECT_EQ(*m.evidence.yaw_rates[0].peak_radps, -*s.evidence.yaw_rates[0].peak_radps);
  EXPECT_EQ(m.evidence.accelerometers[0].dv_mps.y(), -s.evidence.accelerometers[0].dv_mps.y());
  EXPECT_EQ(m.evidence.accelerometers[0].dv_uncertainty_mps, s.evidence.accelerometers[0].dv_uncertainty_mps);
  EXPECT_EQ(m.evidence.crush_profiles[0].side, Side::Left);
  EXPECT_EQ(m.evidence.crush_profiles[0].offset_m, s.evidence.crush_profiles[0].offset_m);
  EXPECT_EQ(m.evidence.crush_profiles[0].depths_m, s.evidence.crush_profiles[0].depths_m);
  EXPECT_EQ(m.vehicles[0].mass_kg, s.vehicles[0].mass_kg);
}

TEST(Mirrored, ModuleAxesReadingStaysConsistent) {
  // After mirroring, rotating the mirrored module reading by the mirrored mounting yaw must give
  // the mirrored vehicle-axes reading, as the loader would compute it.
  const Scenario s = parse_scenario(
      with(kBase, "axes = \"vehicle\"\n", "axes = \"module\"\nmounting_yaw = \"-30 deg\"\n"), "test.toml");
  const Scenario m = mirrored(s);
  const EdrSpec& e = m.vehicles[0].edrs[0];
  const double c = std::cos(e.mounting_yaw_rad), sn = std::sin(e.mounting_yaw_rad);
  EXPECT_NEAR(c * e.dv_reading_mps.x() - sn * e.dv_reading_mps.y(), e.dv_A_B_mps.x(), 1e-12);
  EXPECT_NEAR(sn * e.dv_reading_mps.x() + c * e.dv_reading_mps.y(), e.dv_A_B_mps.y(), 1e-12);
}

TEST(Mirrored, FrontProfileRunsTheOtherWay) {
  const Scenario s = parse_scenario(with(kBase, "side = \"right\"", "side = \"front\""), "test.toml");
  const Scenario m = mirrored(s);
  const CrushProfileEvidence& c = s.evidence.crush_profiles[0];
  const CrushProfileEvidence& mc = m.evidence.crush_profiles[0];
  EXPECT_EQ(mc.side, Side::Front);
  EXPECT_EQ(mc.offset_m, -c.offset_m);
  EXPECT_EQ(mc.depths_m, std::vector<double>(c.depths_m.rbegin(), c.depths_m.rend()));
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST(ScenarioErrors, TomlSyntax) {
  const std::string text = with(kBase, "name = \"Car A\"", "name = \"Car A");
  expect_error(text, line_starting(text, "name = \"Car A"), "", {"TOML syntax error", "line 8, column"});
}

TEST(ScenarioErrors, DuplicateIds) {
  const std::string t1 = with(kBase, "id = \"b\"", "id = \"a\"");
  expect_error(t1, 23, "vehicles[1].id", {"duplicate vehicle id \"a\"", "line 6"});
  const std::string t2 =
      with(kBase, "\n[[vehicles]]\nid = \"b\"",
           "\n[[vehicles.edrs]]\nid = \"A\"\nposition = [\"0 ft\", \"0 ft\"]\naxes = \"vehicle\"\n"
           "dv = [\"1 mph\", \"1 mph\"]\n\n[[vehicles]]\nid = \"b\"");
  expect_error(t2, 23, "vehicles[0].edrs[1].id", {"duplicate EDR id \"A\"", "vehicle \"a\"", "line 16"});
}

TEST(ScenarioErrors, StructuralProblems) {
  const std::string t1 = kBase.substr(0, kBase.find("[[vehicles]]"));
  expect_error(t1, 1, "vehicles", {"no vehicles", "at least one [[vehicles]]"});
  const std::string t2 = with(kBase, "[scenario]\nname = \"t\"\nunits = \"si\"\nseed = 1\n", "");
  expect_error(t2, 1, "scenario", {"missing required key \"scenario\"", "[scenario]"});
  const std::string t3 = with(kBase, "[[evidence.crush]]",
                              "[[evidence.rest]]\nvehicle = \"a\"\nsource = \"x\"\n\n[[evidence.crush]]");
  expect_error(t3, line_starting(t3, "[[evidence.rest]]"), "evidence.rest[0]",
               {"at least one of position", "heading", "cg_displacement", "rotation"});
  const std::string t4 = with(kBase, "[[evidence.crush]]",
                              "[[evidence.yaw_rate]]\nvehicle = \"a\"\nsource = \"x\"\n\n[[evidence.crush]]");
  expect_error(t4, line_starting(t4, "[[evidence.yaw_rate]]"), "evidence.yaw_rate[0]",
               {"at least one of peak", "pulse_rotation", "total_rotation"});
  const std::string t5 = with(kBase, "source = \"hand\"", "source = \"  \"");
  expect_error(t5, line_starting(t5, "source"), "evidence.crush[0].source", {"empty text"});
}

TEST(ScenarioErrors, FileCannotBeOpened) {
  const std::filesystem::path missing =
      std::filesystem::path(CRASHFIT_BINARY_DIR) / "no-such-dir" / "missing.toml";
  try {
    (void)load_scenario_file(missing);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, missing.string());
    EXPECT_NE(e.message().find(missing.string()), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("No such file or directory"), std::string::npos) << e.what();
  }
  try {
    (void)load_scenario_file(CRASHFIT_SOURCE_DIR);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("Is a directory"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Robustness: garbage in gives an InputError, never a crash or another exception.

TEST(ScenarioRobustness, MutatedBundledFileLoadsOrThrowsInputError) {
  const std::string original = read_text(bundled_path());
  ASSERT_FALSE(original.empty());
  std::mt19937_64 rng(20180521);  // fixed, so that a failure reproduces
  const std::string interesting = "\"[]{}=#.,-+\n\\ 0123456789eEinfa'_\x01\x7f\xc3\xa9\xff";
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % std::max<std::size_t>(n, 1)); };
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(pick(4));
    for (int k = 0; k < edits && !text.empty(); ++k) {
      switch (pick(6)) {
        case 0: text.resize(pick(text.size())); break;               // truncate
        case 1: text.erase(pick(text.size()), 1 + pick(16)); break;  // delete a run
        case 2: text.insert(pick(text.size()), 1, interesting[pick(interesting.size())]); break;
        case 3: text[pick(text.size())] = static_cast<char>(rng() & 0xff); break;  // any byte
        case 4: {                                                                  // duplicate a line
          const std::size_t at = pick(text.size());
          const std::size_t b = text.rfind('\n', at);
          const std::size_t e = text.find('\n', at);
          const std::size_t begin = b == std::string::npos ? 0 : b + 1;
          const std::size_t end = e == std::string::npos ? text.size() : e + 1;
          text.insert(end, text.substr(begin, end - begin));
          break;
        }
        default: {  // change a digit
          const std::size_t at = text.find_first_of("0123456789", pick(text.size()));
          if (at != std::string::npos) text[at] = "0123456789-."[pick(12)];
          break;
        }
      }
    }
    try {
      (void)parse_scenario(text, "mutated.toml");
      ++loaded;
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_EQ(e.where().file, "mutated.toml");
      EXPECT_FALSE(e.message().empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": not an InputError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "trial " << trial << ": unknown exception";
    }
  }
  EXPECT_EQ(loaded + rejected, 600);
  EXPECT_GT(rejected, 100) << "the mutations should break most files";
  std::cout << "[ mutations ] loaded " << loaded << ", rejected " << rejected << "\n";
}

}  // namespace scenario_scenario_test
}  // namespace crashfit::scenario

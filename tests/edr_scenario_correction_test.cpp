// The `correct` stage on whole scenarios: the bundled IPTM 2018 test 3 against the paper's
// Tables 5 and 7, role swapping for an EDR on vehicle 2, mirror symmetry, and its input errors.
#include "edr/scenario_correction.h"
#include "tests/support/mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/conversions.h"
#include "tests/support/bundled.h"

namespace crashfit::edr {
namespace edr_scenario_correction_test {

using crashfit::test::kMph, crashfit::test::kFt, crashfit::test::kIptm;

const EdrCorrection& by_id(const ScenarioCorrection& c, const std::string& id) {
  for (const auto& e : c.edrs)
    if (e.edr->id == id) return e;
  throw std::runtime_error("no EDR " + id);
}

// Table 5 (Δv at the CG, best estimates) and Table 7 (closing speed), from the bundled file.
// Table 7 prints 27.07 mph for EDR D; Table 8's 0.02 mph from the true 27 mph implies 27.02, which
// is what the equations give (docs/paper-errata.md).
TEST(ScenarioCorrection, IptmReproducesTables5And7) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto c = correct_scenario(s, std::nullopt, correction_defaults());
  ASSERT_EQ(c.edrs.size(), 4u);
  struct Row {
    const char* id;
    double dvx, dvy, closing;
  } rows[] = {{"A", 1.62, -6.17, 25.82}, {"B", 1.83, -5.85, 24.56}, {"C", 0.64, -5.07, 21.44}, {"D", 1.76, -6.45, 27.02}};
  for (const Row& r : rows) {
    const auto& e = by_id(c, r.id);
    ASSERT_TRUE(e.result.corrected) << r.id;
    EXPECT_NEAR(e.result.corrected->dv_1_mps.x() / kMph, r.dvx, 0.005) << r.id;  // A 1.6243 B 1.8326 C 0.6400 D 1.7615
    EXPECT_NEAR(e.result.corrected->dv_1_mps.y() / kMph, r.dvy, 0.005) << r.id;  // A −6.1686 B −5.8523 C −5.0661 D −6.4539
    ASSERT_TRUE(e.closing_speed_mps) << r.id;
    EXPECT_NEAR(*e.closing_speed_mps / kMph, r.closing, 0.005) << r.id;  // A 25.8183 B 24.5607 C 21.4397 D 27.0189
  }
  EXPECT_EQ(c.inertia_1.source, vehicle::InertiaSource::Given);
  EXPECT_NE(c.closing_direction_basis.find("chevy at rest"), std::string::npos);
}

// The R0 line of the Chevy crosses its centre line about 9 in behind the front axle (paper,
// "Uncertainty Near the R0 Line"); the equations give 8.23 in, with the CG 38.76 in behind the
// axle from the axle weights. The R0 point comes from the accelerometer, when there is one.
TEST(ScenarioCorrection, IptmR0Geometry) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto c = correct_scenario(s, std::nullopt, correction_defaults());
  ASSERT_EQ(c.r0.size(), 1u);
  const auto& r = c.r0[0];
  const double t = -r.line.point_m.y() / r.line.direction.y();
  const double x_cross = r.line.point_m.x() + t * r.line.direction.x();
  const double behind_axle_in = (r.vehicle->cg_to_front_axle_m - x_cross) / 0.0254;
  EXPECT_NEAR(behind_axle_in, 9.0, 1.0);  // measured 8.23 in
  ASSERT_TRUE(r.point_m);
  EXPECT_EQ(r.point_basis, "accelerometer cg-global");
  // The R0 point of the global accelerometer Δv (1.31, −6.14) mph: the reading there is zero.
  const double k_sq = *s.vehicles[0].yaw_inertia_kgm2 / s.vehicles[0].mass_kg;
  const Vec2 dv(1.31 * kMph, -6.14 * kMph);
  EXPECT_LT(reading_at(dv, s.impact->r_1P_m, *r.point_m, k_sq).norm(), 1e-12);
}

TEST(ScenarioCorrection, OnlyOneEdr) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto c = correct_scenario(s, std::string("C"), correction_defaults());
  ASSERT_EQ(c.edrs.size(), 1u);
  EXPECT_EQ(c.edrs[0].edr->id, "C");
  EXPECT_THROW(correct_scenario(s, std::string("Z"), correction_defaults()), InputError);
}

// Mirroring the scenario left to right mirrors every result: Δv_y, Δω, PDOF and lever arms change
// sign; |R|, |Δv| and the closing speeds do not.
TEST(ScenarioCorrection, MirrorSymmetry) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto m = test::mirrored(s);
  const auto c = correct_scenario(s, std::nullopt, correction_defaults());
  const auto cm = correct_scenario(m, std::nullopt, correction_defaults());
  ASSERT_EQ(c.edrs.size(), cm.edrs.size());
  for (std::size_t i = 0; i < c.edrs.size(); ++i) {
    const auto& a = *c.edrs[i].result.corrected;
    const auto& b = *cm.edrs[i].result.corrected;
    EXPECT_NEAR(c.edrs[i].result.det_R, cm.edrs[i].result.det_R, 1e-12);
    EXPECT_NEAR(a.dv_1_mps.x(), b.dv_1_mps.x(), 1e-12);
    EXPECT_NEAR(a.dv_1_mps.y(), -b.dv_1_mps.y(), 1e-12);
    EXPECT_NEAR(a.domega_1_radps, -b.domega_1_radps, 1e-12);
    EXPECT_NEAR(a.pdof_1_rad, -b.pdof_1_rad, 1e-12);
    EXPECT_NEAR(a.lever_arm_1_m, -b.lever_arm_1_m, 1e-12);
    EXPECT_NEAR(a.lever_arm_2_m, -b.lever_arm_2_m, 1e-12);
    EXPECT_NEAR(a.dv_2_mps.y(), -b.dv_2_mps.y(), 1e-12);
    EXPECT_NEAR(*c.edrs[i].closing_speed_mps, *cm.edrs[i].closing_speed_mps, 1e-12);
  }
}

// An EDR on impact.vehicle_2 is corrected with the roles swapped: synthesise the Buick's reading
// from the Chevy's Δv through momentum (eq. 102) and R (eq. 76), and the Buick's correction must
// give back the Buick's Δv and the same closing-velocity component along the PDOF.
TEST(ScenarioCorrection, EdrOnVehicle2SwapsRoles) {
  auto s = scenario::load_scenario_file(kIptm);
  const auto base = correct_scenario(s, std::string("A"), correction_defaults());
  const Corrected& chevy = *base.edrs[0].result.corrected;

  auto& buick = s.vehicles[1];
  const double k2_sq = *buick.yaw_inertia_kgm2 / buick.mass_kg;
  scenario::EdrSpec e;
  e.id = "BUICK-ACM";
  e.r_BA_m = Vec2(1.0 * kFt, -0.4 * kFt);
  e.dv_A_B_mps = reading_at(chevy.dv_2_mps, s.impact->r_2P_m, e.r_BA_m, k2_sq);
  e.dv_reading_mps = e.dv_A_B_mps;
  buick.edrs.push_back(e);

  const auto c = correct_scenario(s, std::string("BUICK-ACM"), correction_defaults());
  ASSERT_EQ(c.edrs.size(), 1u);
  const Corrected& k = *c.edrs[0].result.corrected;
  EXPECT_NEAR((k.dv_1_mps - chevy.dv_2_mps).norm(), 0.0, 1e-12);
  EXPECT_NEAR((k.dv_2_mps - chevy.dv_1_mps).norm(), 0.0, 1e-12);  // the Chevy seen from the Buick
  EXPECT_NEAR(k.domega_1_radps, chevy.domega_2_radps, 1e-12);
  // Both sides see the same impulse line, so the same γ pair (swapped) and closing component.
  EXPECT_NEAR(k.closing_speed_pdof_mps, chevy.closing_speed_pdof_mps, 1e-12);
  // And the same closing speed along the known direction (the Chevy at rest).
  ASSERT_TRUE(c.edrs[0].closing_speed_mps);
  EXPECT_NEAR(*c.edrs[0].closing_speed_mps, *base.edrs[0].closing_speed_mps, 1e-12);
  ASSERT_EQ(c.r0.size(), 1u);
  EXPECT_EQ(c.r0[0].vehicle->id, "buick");
}

TEST(ScenarioCorrection, NoImpactIsAnInputError) {
  auto s = scenario::load_scenario_file(kIptm);
  s.impact.reset();
  try {
    correct_scenario(s, std::nullopt, correction_defaults());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[impact]"), std::string::npos) << e.what();
  }
}

// Without knowing which vehicle was at rest the closing speed is ambiguous (Appendix 1): only the
// component along the PDOF is given, and the basis says why.
TEST(ScenarioCorrection, NoAtRestMeansNoClosingSpeed) {
  auto s = scenario::load_scenario_file(kIptm);
  s.impact->at_rest.reset();
  const auto c = correct_scenario(s, std::nullopt, correction_defaults());
  for (const auto& e : c.edrs) {
    EXPECT_FALSE(e.closing_speed_mps);
    EXPECT_TRUE(e.result.corrected);
  }
  EXPECT_NE(c.closing_direction_basis.find("at_rest"), std::string::npos);
  EXPECT_NE(c.closing_direction_basis.find("departure"), std::string::npos);
}

// Appendix 1 on the bundled test: the Chevy at rest gives the Buick's speed as the closing speed.
TEST(ScenarioCorrection, Appendix1AtRest) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto c = correct_scenario(s, std::nullopt, correction_defaults());
  for (const auto& e : c.edrs) {
    ASSERT_TRUE(e.pre_impact_speeds) << e.edr->id;
    EXPECT_EQ(e.pre_impact_speeds->speed_1_mps, 0.0);
    EXPECT_NEAR(e.pre_impact_speeds->speed_2_mps, *e.closing_speed_mps, 1e-12);  // A 25.818 mph
  }
}

// Appendix 1 with a departure direction: synthesise a consistent two-vehicle case and recover
// both pre-impact speeds. Vehicle 1 moves at 10 m/s along its heading, vehicle 2 at 15 m/s along
// its own (θ2 = −90°); the Chevy's EDR A correction fixes Δv1; momentum gives Δv2; the departure
// direction of vehicle 1 is that of v1 + Δv1. The closing component C must then be consistent, so
// restitution is chosen to make eq. (100) hold for the synthesised velocities.
TEST(ScenarioCorrection, Appendix1KnownDeparture) {
  auto s = scenario::load_scenario_file(kIptm);
  s.impact->at_rest.reset();
  const auto base = correct_scenario(s, std::string("A"), correction_defaults());
  const Corrected& k = *base.edrs[0].result.corrected;
  const Vec2 u = k.dv_1_mps / k.dv_1_mag_mps;
  const double th = s.impact->heading_2_in_1_rad;
  // Choose speeds so that −(v1 − v2)·Δv̂1 equals C, the eq. (101) component (with v at P taken as
  // v at the CG, the special case of Appendix 1).
  const Vec2 x1(1.0, 0.0), x2(std::cos(th), std::sin(th));
  const double A = -x1.dot(u), B = x2.dot(u), speed_1 = 2.0;
  const double speed_2 = (k.closing_speed_pdof_mps - A * speed_1) / B;
  const Vec2 v1f = speed_1 * x1 + k.dv_1_mps;
  s.impact->departure_1_rad = std::atan2(v1f.y(), v1f.x());
  const auto c = correct_scenario(s, std::string("A"), correction_defaults());
  ASSERT_TRUE(c.edrs[0].pre_impact_speeds);
  EXPECT_NEAR(c.edrs[0].pre_impact_speeds->speed_1_mps, speed_1, 1e-9);
  EXPECT_NEAR(c.edrs[0].pre_impact_speeds->speed_2_mps, speed_2, 1e-9);
  EXPECT_NE(c.pre_impact_basis.find("departure"), std::string::npos);
  // Both speeds known, so is the closing velocity v1 − v2 (issue 17: it was n/a): its magnitude.
  ASSERT_TRUE(c.edrs[0].closing_speed_mps);
  EXPECT_NEAR(*c.edrs[0].closing_speed_mps, (speed_1 * x1 - speed_2 * x2).norm(), 1e-9);
  EXPECT_NE(c.closing_direction_basis.find("|v1 - v2|"), std::string::npos);
  // The same from vehicle 2's departure direction, given in vehicle 2's own frame.
  s.impact->departure_1_rad.reset();
  const Vec2 v2f = speed_2 * x2 + k.dv_2_in_1_mps;
  s.impact->departure_2_rad = std::atan2(v2f.y(), v2f.x()) - th;
  const auto c2 = correct_scenario(s, std::string("A"), correction_defaults());
  ASSERT_TRUE(c2.edrs[0].pre_impact_speeds);
  EXPECT_NEAR(c2.edrs[0].pre_impact_speeds->speed_1_mps, speed_1, 1e-9);
  EXPECT_NEAR(c2.edrs[0].pre_impact_speeds->speed_2_mps, speed_2, 1e-9);
  ASSERT_TRUE(c2.edrs[0].closing_speed_mps);
  EXPECT_NEAR(*c2.edrs[0].closing_speed_mps, (speed_1 * x1 - speed_2 * x2).norm(), 1e-9);
}

// With a vehicle at rest the two routes to the closing speed agree: Appendix 2's v_c,PDOF/|cos φ|
// along the mover's heading, and |v1 − v2| of Appendix 1's pre-impact speeds.
TEST(ScenarioCorrection, ClosingSpeedRoutesAgree) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto c = correct_scenario(s, std::nullopt, correction_defaults());
  const ClosingKnowledge knowledge = closing_knowledge(*s.impact);
  const double th = s.impact->heading_2_in_1_rad;
  for (const auto& e : c.edrs) {
    const auto v = pre_impact_speeds(knowledge, th, *e.result.corrected, true);
    ASSERT_TRUE(v && e.closing_speed_mps);
    const double from_speeds = (v->speed_1_mps * Vec2(1.0, 0.0) - v->speed_2_mps * Vec2(std::cos(th), std::sin(th))).norm();
    EXPECT_NEAR(from_speeds, *e.closing_speed_mps, 1e-12) << e.edr->id;
  }
}

}  // namespace edr_scenario_correction_test
}  // namespace crashfit::edr

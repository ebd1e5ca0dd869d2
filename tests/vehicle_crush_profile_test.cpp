#include "vehicle/crush_profile.h"

#include <gtest/gtest.h>

#include "tests/support/conversions.h"

namespace crashfit::vehicle {
namespace vehicle_crush_profile_test {

using crashfit::test::kIn, crashfit::test::kFt;

scenario::CrushProfileEvidence profile(double L_in, double D_in, std::vector<double> c_in,
                                       scenario::Side side = scenario::Side::Right) {
  scenario::CrushProfileEvidence p;
  p.vehicle = "chevy";
  p.label = "test";
  p.side = side;
  p.length_m = L_in * kIn;
  p.offset_m = D_in * kIn;
  for (double c : c_in) p.depths_m.push_back(c * kIn);
  return p;
}

scenario::VehicleSpec chevy() {
  scenario::VehicleSpec v;
  v.id = "chevy";
  v.length_m = 190 * kIn;
  v.wheelbase_m = 107 * kIn;
  v.width_m = 68.0 * kIn;  // the half-width 34.0 in that reproduces Table 2 (models.md)
  v.front_bumper_to_cg_m = (38.0 + 38.76) * kIn;
  return v;
}

// The paper's Table 2, contact damage only: centroid (−92.4 in, 27.0 in); the point of maximum
// crush (C2 = 16.5 in) is the paper's impulse centroid (−8.2 ft, 1.46 ft).
TEST(CrushProfile, Table2ContactDamageOnly) {
  const auto g = crush_geometry(profile(23.0, -91.5, {13.0, 16.5, 15.5, 14.0, 12.0, 8.0}), chevy());
  EXPECT_NEAR(g.centroid_B_m.x() / kIn, -92.4, 0.05);  // measured −92.367
  EXPECT_NEAR(g.centroid_B_m.y() / kIn, 27.0, 0.05);   // measured 26.970
  EXPECT_NEAR(g.max_crush_B_m.x() / kFt, -8.2, 0.005);  // measured −8.200 (−98.4 in)
  EXPECT_NEAR(g.max_crush_B_m.y() / kFt, 1.46, 0.005);  // measured 1.458 (17.5 in)
}

// Table 2, contact and induced damage: centroid (−89.2 in, 27.5 in).
TEST(CrushProfile, Table2WithInducedDamage) {
  const auto g = crush_geometry(profile(38.0, -84.0, {13.0, 16.5, 13.0, 12.0, 3.0, 0.0}), chevy());
  EXPECT_NEAR(g.centroid_B_m.x() / kIn, -89.2, 0.05);  // measured −89.191
  EXPECT_NEAR(g.centroid_B_m.y() / kIn, 27.5, 0.05);   // measured 27.534
}

// A uniform crush of depth C over L is a rectangle: area L·C, centroid at D and half the depth.
TEST(CrushProfile, UniformProfileIsARectangle) {
  const auto g = crush_geometry(profile(40.0, 10.0, {6.0, 6.0, 6.0, 6.0}), chevy());
  EXPECT_NEAR(g.area_m2, 40.0 * kIn * 6.0 * kIn, 1e-12);
  EXPECT_NEAR(g.centroid_B_m.x(), 10.0 * kIn, 1e-12);
  EXPECT_NEAR(g.centroid_B_m.y(), (34.0 - 3.0) * kIn, 1e-12);
}

// A triangle (0 to C linearly) has its centroid a third of the way from the deep end, and a third
// of the depth in.
TEST(CrushProfile, LinearProfileIsATriangle) {
  const auto g = crush_geometry(profile(30.0, 0.0, {0.0, 10.0}), chevy());
  EXPECT_NEAR(g.area_m2, 0.5 * 30.0 * kIn * 10.0 * kIn, 1e-12);
  EXPECT_NEAR(g.centroid_B_m.x(), 5.0 * kIn, 1e-12);
  EXPECT_NEAR(g.centroid_B_m.y(), (34.0 - 10.0 / 3.0) * kIn, 1e-12);
}

// The left side mirrors the right.
TEST(CrushProfile, LeftMirrorsRight) {
  const std::vector<double> c{13.0, 16.5, 15.5, 14.0, 12.0, 8.0};
  const auto r = crush_geometry(profile(23.0, -91.5, c, scenario::Side::Right), chevy());
  const auto l = crush_geometry(profile(23.0, -91.5, c, scenario::Side::Left), chevy());
  EXPECT_DOUBLE_EQ(l.centroid_B_m.x(), r.centroid_B_m.x());
  EXPECT_DOUBLE_EQ(l.centroid_B_m.y(), -r.centroid_B_m.y());
  EXPECT_DOUBLE_EQ(l.max_crush_B_m.y(), -r.max_crush_B_m.y());
}

// End damage is measured in from the bumper: a front profile's crushed surface lies behind the
// front bumper, a rear profile's ahead of the rear bumper.
TEST(CrushProfile, EndsMeasureFromTheBumpers) {
  const auto v = chevy();
  const auto f = crush_geometry(profile(50.0, 0.0, {10.0, 10.0}, scenario::Side::Front), v);
  EXPECT_NEAR(f.max_crush_B_m.x(), *v.front_bumper_to_cg_m - 10.0 * kIn, 1e-12);
  const auto r = crush_geometry(profile(50.0, 0.0, {10.0, 10.0}, scenario::Side::Rear), v);
  EXPECT_NEAR(r.max_crush_B_m.x(), -(v.length_m - *v.front_bumper_to_cg_m) + 10.0 * kIn, 1e-12);
}

TEST(CrushProfile, MissingWidthIsAnInputError) {
  auto v = chevy();
  v.width_m.reset();
  try {
    crush_geometry(profile(23.0, -91.5, {13.0, 16.5}), v);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos) << e.what();
  }
}

// An impulse centroid taken from the contact-damage profile's point of maximum crush is the
// paper's (−8.2 ft, 1.46 ft) (Table 3; paper, Crush Damage).
TEST(CrushProfile, ResolvesImpulseCentroidFromTheBundledProfile) {
  scenario::Scenario s = scenario::load_scenario_file(std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3.toml");
  const Eigen::Vector2d given = s.impact->r_1P_m;
  s.impact->centroid_1_crush = scenario::CrushReference{"contact damage only", scenario::CrushPoint::MaxCrush, {}};
  s.impact->centroids_resolved = false;
  s.impact->r_1P_m.setZero();
  resolve_impulse_centroids(s);
  EXPECT_TRUE(s.impact->centroids_resolved);
  EXPECT_NEAR((s.impact->r_1P_m - given).norm(), 0.0, 0.002);  // measured 0.6 mm: 17.5 in vs 1.46 ft
  s.impact->centroid_1_crush->point = scenario::CrushPoint::Centroid;
  s.impact->centroids_resolved = false;
  resolve_impulse_centroids(s);
  EXPECT_NEAR(s.impact->r_1P_m.x() / kIn, -92.37, 0.01);  // Table 2: −92.4 in
  EXPECT_NEAR(s.impact->r_1P_m.y() / kIn, 26.97, 0.01);   // Table 2: 27.0 in
}

}  // namespace vehicle_crush_profile_test
}  // namespace crashfit::vehicle

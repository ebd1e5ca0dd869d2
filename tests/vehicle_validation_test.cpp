// The physical checks of vehicle/validation.h on the bundled scenario and on variants of it: each
// check refuses just beyond its limit and accepts just within it, the messages quote the file's
// values and give limits in the units the file uses, and mirroring a scenario changes nothing.
#include "vehicle/validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/defaults.h"
#include "tests/support/mirror.h"
#include "tests/support/validation.h"
#include "vehicle/inertia.h"
#include "tests/support/conversions.h"

namespace crashfit::vehicle {
namespace vehicle_validation_test {

using scenario::Vec2;
using crashfit::test::kIn, crashfit::test::kFt;

using test::any_contains;
using test::iptm;
using test::refusal;
using test::variant;
using test::warnings;

TEST(ValidationDefaults, InClassValuesAreTheDocumentedDefaults) {
  // validation.h documents each default beside the struct.
  const ValidationDef in_class{}, fn = validation_defaults();
  test::expect_default(in_class.on_body_tolerance_m, fn.on_body_tolerance_m, 0.01, "on_body_tolerance_m");
  test::expect_default(in_class.centroid_outside_m, fn.centroid_outside_m, 0.05, "centroid_outside_m");
  test::expect_default(in_class.centroid_depth_error, fn.centroid_depth_error, 0.9, "centroid_depth_error");
  test::expect_default(in_class.centroid_depth_warning, fn.centroid_depth_warning, 0.5, "centroid_depth_warning");
  test::expect_default(in_class.centroid_crush_margin_m, fn.centroid_crush_margin_m, 0.1, "centroid_crush_margin_m");
  test::expect_default(in_class.max_length_m, fn.max_length_m, 60.0, "max_length_m");
  test::expect_default(in_class.max_cg_height_m, fn.max_cg_height_m, 3.0, "max_cg_height_m");
  test::expect_default(in_class.min_cg_height_warning_m, fn.min_cg_height_warning_m, 0.25, "min_cg_height_warning_m");
  test::expect_default(in_class.inertia_ratio_warning, fn.inertia_ratio_warning, 2.0, "inertia_ratio_warning");
  test::expect_default(in_class.min_areal_density_kgm2, fn.min_areal_density_kgm2, 40.0, "min_areal_density_kgm2");
  test::expect_default(in_class.max_areal_density_kgm2, fn.max_areal_density_kgm2, 2000.0, "max_areal_density_kgm2");
  test::expect_default(in_class.max_rest_distance_m, fn.max_rest_distance_m, 1000.0, "max_rest_distance_m");
  test::expect_default(in_class.rest_deceleration_warning_mps2, fn.rest_deceleration_warning_mps2, 0.1 * 9.80665,
                       "rest_deceleration_warning_mps2");
  test::expect_default(in_class.rest_displacement_mismatch, fn.rest_displacement_mismatch, 0.1, "rest_displacement_mismatch");
  test::expect_default(in_class.rest_rotation_mismatch_rad, fn.rest_rotation_mismatch_rad, 10.0 * (std::numbers::pi / 180.0),
                       "rest_rotation_mismatch_rad");
}

TEST(Validation, TheBundledScenarioPassesWithoutWarnings) {
  scenario::Scenario s = iptm();
  validate_scenario(s);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().message;
  EXPECT_TRUE(s.impact->centroids_resolved);
}

// The mirror image of a valid scenario is valid with the same warnings (left and right swap).
TEST(Validation, MirrorSymmetry) {
  scenario::Scenario s = variant("centroid_2 = [\"84.56 in\", \"1.3 ft\"]", "centroid_2 = [\"60 in\", \"1.3 ft\"]");
  scenario::Scenario m = test::mirrored(s);
  m.text.clear();  // the mirror has no file text: messages fall back to the values in display units
  validate_scenario(s);
  validate_scenario(m);
  ASSERT_EQ(s.warnings.size(), 1u);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].message.find("57.6 % of the way"), std::string::npos) << m.warnings[0].message;
}

// k = sqrt(I/m) against half the length, 95 in for the Chevy (1284.6 kg): refused from
// I = m·(L/2)², accepted just below.
TEST(Validation, RadiusOfGyrationBelowHalfTheLength) {
  scenario::Scenario s = iptm();
  const double m = s.vehicles[0].mass_kg, half = 95.0 * kIn;
  s.vehicles[0].yaw_inertia_kgm2 = m * half * half;
  EXPECT_NE(refusal(s).find("at least half the length"), std::string::npos) << refusal(s);
  s.vehicles[0].yaw_inertia_kgm2 = 0.999 * m * half * half;
  EXPECT_EQ(refusal(s), "");
  // That is 3.8 times the MacInnis estimate: a warning.
  EXPECT_TRUE(any_contains(warnings(s), "times the MacInnis et al. estimate"));
}

TEST(Validation, CgHeightAgainstTheWidth) {
  scenario::Scenario s = iptm();
  s.vehicles[0].cg_height_m = *s.vehicles[0].width_m;
  EXPECT_NE(refusal(s).find("is not below the width"), std::string::npos);
  s.vehicles[0].cg_height_m = 0.99 * *s.vehicles[0].width_m;
  EXPECT_EQ(refusal(s), "");
  s.vehicles[0].width_m.reset();
  s.evidence.crush_profiles.clear();
  s.vehicles[0].cg_height_m = 3.01;
  EXPECT_NE(refusal(s).find("is above 118.1 in"), std::string::npos) << refusal(s);  // 3 m in the unit of the file's value
}

// An EDR on the body (within 1 cm) passes; 2 cm beyond the right side (y = 34 in) is refused, with
// the distance in the unit of the file's position (ft).
TEST(Validation, EdrOnTheBody) {
  scenario::Scenario s = iptm();
  s.vehicles[0].edrs[0].r_BA_m = Vec2(-7.8 * kFt, 34.0 * kIn + 0.009);
  EXPECT_EQ(refusal(s), "");
  s.vehicles[0].edrs[0].r_BA_m = Vec2(-7.8 * kFt, 34.0 * kIn + 0.02);
  const std::string e = refusal(s);
  EXPECT_NE(e.find("vehicles[0].edrs[0].position: EDR \"A\" at [\"-7.80 ft\", \"-1.50 ft\"] lies outside vehicle \"chevy\": "
                   "0.06562 ft beyond"),
            std::string::npos)
      << e;  // the text quotes the file's value; the SI value was changed behind it
}

// Without width and bumper position the axles bound the body: the front bumper lies at most
// length − wheelbase + a = 190 − 107 + 38.76 = 121.76 in ahead of the CG.
TEST(Validation, WithoutTheBumperTheAxlesBoundTheBody) {
  scenario::Scenario s = iptm();
  s.vehicles[0].front_bumper_to_cg_m.reset();
  s.vehicles[0].width_m.reset();
  s.evidence.crush_profiles.clear();
  s.vehicles[0].edrs[0].r_BA_m = Vec2(121.76 * kIn, 0.0);
  EXPECT_EQ(refusal(s), "");
  s.vehicles[0].edrs[0].r_BA_m = Vec2(121.76 * kIn + 0.02, 0.0);
  EXPECT_NE(refusal(s).find("the widest the length and the axles allow"), std::string::npos) << refusal(s);
}

TEST(Validation, CrushProfiles) {
  // The rear bumper is 190 − 76.76 = 113.24 in behind the CG: stations down to it pass.
  EXPECT_EQ(refusal(variant("offset = \"-91.5 in\"", "offset = \"-101.74 in\"")), "");
  EXPECT_NE(refusal(variant("offset = \"-91.5 in\"", "offset = \"-102.5 in\"")).find("every station must lie on the body"),
            std::string::npos);
  // A depth of the whole width (68 in) goes through the body; one below it passes with a warning
  // (past the centre line at 34 in).
  EXPECT_NE(refusal(variant("\"16.5 in\", \"15.5 in\"", "\"68 in\", \"15.5 in\"")).find("not less than the body's extent"),
            std::string::npos);
  const auto w = warnings(variant("\"16.5 in\", \"15.5 in\"", "\"67 in\", \"15.5 in\""));
  EXPECT_TRUE(any_contains(w, "depth C2 \"67 in\" reaches past the vehicle's centre line")) << w.size();
  // Longer than the side (190 in).
  EXPECT_NE(refusal(variant("length = \"23.0 in\"", "length = \"191 in\"")).find("longer than that side"), std::string::npos);
}

// The inradius of the Chevy's rectangle is half its width, 34 in: a centroid 90 % of the way in
// (30.6 in deep) passes, one deeper is refused, the depth in the file's unit for the centroid (ft).
TEST(Validation, CentroidDepthAgainstTheInradius) {
  scenario::Scenario s = iptm();
  s.impact->r_1P_m = Vec2(-2.0 * kFt, (34.0 - 30.5) * kIn);
  EXPECT_EQ(refusal(s), "");
  s.impact->r_1P_m = Vec2(-2.0 * kFt, (34.0 - 30.7) * kIn);
  EXPECT_NE(refusal(s).find("% of the way from its surface to its centre (2.833 ft deep)"), std::string::npos) << refusal(s);
}

TEST(Validation, CentroidAgainstTheCrush) {
  // The bundled centroid lies at the maximum crush (16.5 in inside the right side): no warning.
  // 0.1 m deeper than the deepest station is still the rebound of residual crush; more warns.
  scenario::Scenario s = iptm();
  s.impact->r_1P_m.y() = (34.0 - 16.5) * kIn - 0.099;
  EXPECT_TRUE(warnings(s).empty());
  s.impact->r_1P_m.y() = (34.0 - 16.5) * kIn - 0.11;
  EXPECT_TRUE(any_contains(warnings(s), "deeper than the crush measured there"));
}

}  // namespace vehicle_validation_test
}  // namespace crashfit::vehicle

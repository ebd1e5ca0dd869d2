// The checks of vehicle/validation.h that read the impact section (vehicle/src/validation_impact.cpp)
// on the bundled scenario and on variants of it: impact.at_rest against the speeds the file gives,
// the rests against the impact positions, and the Monte Carlo offsets against the body.
#include <gtest/gtest.h>

#include "tests/support/validation.h"
#include "vehicle/validation.h"
#include "tests/support/conversions.h"

namespace crashfit::vehicle {
namespace vehicle_validation_impact_test {

using scenario::Vec2;
using test::any_contains;
using test::iptm;
using test::refusal;
using test::warnings;
using crashfit::test::kIn, crashfit::test::kMph;

TEST(Validation, AtRestContradictions) {
  scenario::Scenario s = iptm();
  s.impact->motion_1->v_W_mps = Vec2(0.01 * kMph, 0.0);
  EXPECT_NE(refusal(s).find("impact.motion_1.speed: impact.at_rest = \"chevy\" says"), std::string::npos) << refusal(s);
  s = iptm();
  s.impact->at_rest.reset();
  s.impact->motion_1->v_W_mps = Vec2(5.0 * kMph, 0.0);
  EXPECT_EQ(refusal(s), "");  // moving, and not said to be at rest
}

// The Chevy at rest, the Buick at most 50 mph (the fit's bound): the Chevy leaves the impact at
// most (1 + 0.15)·1703.3/2987.9·50 mph = 32.78 mph and stops within v²/(2·0.1 g) = 109.5 m.
TEST(Validation, RestDistance) {
  scenario::Scenario s = iptm();
  s.evidence.rests[0].cg_displacement_m = 109.0;
  EXPECT_TRUE(warnings(s).empty());
  s.evidence.rests[0].cg_displacement_m = 110.0;
  EXPECT_TRUE(any_contains(warnings(s), "(32.78 mph) at 0.1 g"));
  s.evidence.rests[0].cg_displacement_m = 1000.0;
  EXPECT_EQ(refusal(s), "");
  s.evidence.rests[0].cg_displacement_m = 1000.5;
  EXPECT_NE(refusal(s).find("(the input limit)"), std::string::npos);
}

// A Monte Carlo offset box reaching off the body warns: EDR A lies 16 in inside the left side
// (y = -18 in, the side at -34 in), so ±16 in is within 1 cm and ±16.5 in is not.
TEST(Validation, MonteCarloOffsetsOnTheBody) {
  scenario::Scenario s = iptm();
  for (auto& u : s.uncertainty->inputs) {
    if (u.target == "vehicles.chevy.edrs.A.position") u.lo[1] = -16.0 * kIn, u.hi[1] = 16.0 * kIn;
  }
  EXPECT_TRUE(warnings(s).empty());
  for (auto& u : s.uncertainty->inputs) {
    if (u.target == "vehicles.chevy.edrs.A.position") u.lo[1] = -16.5 * kIn, u.hi[1] = 16.5 * kIn;
  }
  EXPECT_TRUE(any_contains(warnings(s), "take EDR \"A\" up to 0.5 in outside vehicle \"chevy\""));
}

}  // namespace vehicle_validation_impact_test
}  // namespace crashfit::vehicle

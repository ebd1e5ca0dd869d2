#include "vehicle/inertia.h"

#include <gtest/gtest.h>

#include "tests/support/conversions.h"

namespace crashfit::vehicle {
namespace vehicle_inertia_test {

using crashfit::test::kLbf, crashfit::test::kG, crashfit::test::kIn, crashfit::test::kSlugFt2;

// Appendix 2 evaluates I = 0.1478·m·OL·WB in slug and ft and prints 1.837e3 slug·ft² for the Chevy
// and 2.683e3 for the Buick; Table 3 gives 1836.7 and 2683.3.
TEST(Inertia, MacInnisReproducesAppendix2) {
  const double chevy = macinnis_yaw_inertia(2832 * kLbf / kG, 190 * kIn, 107 * kIn) / kSlugFt2;
  const double buick = macinnis_yaw_inertia(3755 * kLbf / kG, 200 * kIn, 112 * kIn) / kSlugFt2;
  EXPECT_NEAR(chevy, 1836.7, 0.05);  // measured 1836.69
  EXPECT_NEAR(buick, 2683.3, 0.05);  // measured 2683.27
}

TEST(Inertia, GivenValueWinsAndSaysSo) {
  scenario::VehicleSpec v;
  v.mass_kg = 1000;
  v.length_m = 4.5;
  v.wheelbase_m = 2.7;
  EXPECT_EQ(yaw_inertia(v).source, InertiaSource::MacInnisEstimate);
  EXPECT_DOUBLE_EQ(yaw_inertia(v).value_kgm2, 0.1478 * 1000 * 4.5 * 2.7);
  v.yaw_inertia_kgm2 = 1234.0;
  EXPECT_EQ(yaw_inertia(v).source, InertiaSource::Given);
  EXPECT_DOUBLE_EQ(yaw_inertia(v).value_kgm2, 1234.0);
}

// The regression is linear in each factor: doubling the mass doubles the inertia (a unit-free
// coefficient, so the same formula holds in SI and in slug-ft).
TEST(Inertia, ScalesLinearly) {
  const double base = macinnis_yaw_inertia(1500, 4.8, 2.8);
  EXPECT_DOUBLE_EQ(macinnis_yaw_inertia(3000, 4.8, 2.8), 2 * base);
  EXPECT_DOUBLE_EQ(macinnis_yaw_inertia(1500, 9.6, 2.8), 2 * base);
}

}  // namespace vehicle_inertia_test
}  // namespace crashfit::vehicle

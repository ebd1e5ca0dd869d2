// The pulse shapes: each integrates to one, and pulse_shape_fraction is that integral.
#include "sim/pulse_shape.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace crashfit::sim {
namespace sim_pulse_shape_test {

// ∫₀ᵀ s dt = 1 for both shapes (midpoint rule), and pulse_shape_fraction is that integral.
TEST(PulseShape, IntegratesToOne) {
  for (PulseShape shape : {PulseShape::Haversine, PulseShape::HalfSine}) {
    const double T = 0.1;
    const int n = 100000;
    double sum = 0.0, worst = 0.0;
    for (int k = 0; k < n; ++k) {
      sum += pulse_shape_rate(shape, (k + 0.5) * T / n, T) * T / n;
      worst = std::max(worst, std::abs(sum - pulse_shape_fraction(shape, (k + 1.0) * T / n, T)));
    }
    EXPECT_NEAR(sum, 1.0, 1e-9) << pulse_shape_name(shape);  // 1 + 3e-15 (haversine), 1 + 4e-11 (half-sine)
    EXPECT_LT(worst, 1e-9);  // 2.6e-11, 4.1e-11
    EXPECT_EQ(pulse_shape_rate(shape, -1e-9, T), 0.0);
    EXPECT_EQ(pulse_shape_rate(shape, T + 1e-9, T), 0.0);
    EXPECT_EQ(pulse_shape_fraction(shape, 2 * T, T), 1.0);
  }
}

}  // namespace sim_pulse_shape_test
}  // namespace crashfit::sim

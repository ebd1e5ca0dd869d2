#pragma once
// Test support for the paper's EDR correction (edr/correction.h): the exact unit factors, the
// Appendix 2 vehicles (1998 Chevy Malibu, 2002 Buick LeSabre) and EDR readings A-D, the closing
// direction of Appendix 2, a check that every number of a result is finite, and portable uniform
// numbers. Shared by tests/edr_correction_test.cpp, edr_correction_appendix1_test.cpp and
// edr_correction_status_test.cpp.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "edr/correction.h"
#include "geom/frames.h"
#include "tests/support/conversions.h"

namespace crashfit::edr::correction_cases {

// Exact conversion factors (the test's edge; the library is SI only).
using crashfit::test::kFt, crashfit::test::kIn, crashfit::test::kMph, crashfit::test::kLbf, crashfit::test::kG, crashfit::test::kSlug, crashfit::test::kPi, crashfit::test::kDeg;  // kg (lbf·s²/ft)

inline double mph(double v_mps) { return v_mps / kMph; }
inline double ft(double x_m) { return x_m / kFt; }

// ---- Appendix 2: 1998 Chevy Malibu (vehicle 1, carries the EDRs), 2002 Buick LeSabre ---------
inline BodyParams chevy() {
  BodyParams b;
  b.mass_kg = 2832.0 * kLbf / kG;
  b.yaw_inertia_kgm2 = 0.1478 * b.mass_kg * (190.0 * kIn) * (107.0 * kIn);
  b.r_P_m = Vec2(-8.2 * kFt, 1.46 * kFt);
  return b;
}
inline BodyParams buick() {
  BodyParams b;
  b.mass_kg = 3755.0 * kLbf / kG;
  b.yaw_inertia_kgm2 = 0.1478 * b.mass_kg * (200.0 * kIn) * (112.0 * kIn);
  b.r_P_m = Vec2(84.56 * kIn, 1.3 * kFt);
  return b;
}
inline constexpr double kTheta2 = -90.0 * kDeg;

inline CorrectionInput appendix2_input(double rx_ft, double ry_ft, double dvx_mph, double dvy_mph) {
  CorrectionInput in;
  in.body_1 = chevy();
  in.body_2 = buick();
  in.heading_2_in_1_rad = kTheta2;
  in.restitution = 0.15;
  in.r_BA_m = Vec2(rx_ft * kFt, ry_ft * kFt);
  in.dv_1A_mps = Vec2(dvx_mph * kMph, dvy_mph * kMph);
  return in;
}
inline CorrectionInput edr_A() { return appendix2_input(-7.8, -1.5, 5.09, -24.19); }
inline CorrectionInput edr_B() { return appendix2_input(-6.98, -1.5, 5.09, -21.01); }
inline CorrectionInput edr_C() { return appendix2_input(-0.67, 0.0, 0.64, -6.37); }
inline CorrectionInput edr_D() { return appendix2_input(0.3, 0.73, 0.0, -5.73); }

// Appendix 2's closing direction in vehicle 1's frame: the Chevy at rest, the Buick moving along
// its heading, so v_rel = v1 − v2 = −|v2|·(cos θ2, sin θ2).
inline Vec2 appendix2_closing_dir() { return Vec2(-std::cos(kTheta2), -std::sin(kTheta2)); }

inline double k_sq(const BodyParams& b) { return b.yaw_inertia_kgm2 / b.mass_kg; }
using geom::cross;
using geom::omega_cross;

using geom::finite;
inline bool all_finite(const CorrectionResult& r) {
  bool ok = finite(r.R(0, 0)) && finite(r.R(0, 1)) && finite(r.R(1, 0)) && finite(r.R(1, 1)) && finite(r.det_R) &&
            finite(r.distance_to_r0_line_m);
  if (r.corrected) {
    const Corrected& c = *r.corrected;
    ok = ok && finite(c.dv_1_mps) && finite(c.dv_1_mag_mps) && finite(c.domega_1_radps) && finite(c.pdof_1_rad) &&
         finite(c.lever_arm_1_m) && finite(c.gamma_1) && finite(c.dv_2_in_1_mps) && finite(c.dv_2_mps) &&
         finite(c.dv_2_mag_mps) && finite(c.domega_2_radps) && finite(c.pdof_2_rad) && finite(c.lever_arm_2_m) &&
         finite(c.gamma_2) && finite(c.closing_speed_pdof_mps) && finite(c.closing_speed_pdof_one_dv_mps) &&
         finite(c.sensitivity);
  }
  return ok;
}

// Portable uniform numbers from a fixed-seed mt19937_64 (std::uniform_real_distribution's
// algorithm differs between standard libraries).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1)
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace crashfit::edr::correction_cases

// Tests of edr/correction: the paper's closed-form correction (Scurlock, Rich & Poe, eqs. 55-125
// and Appendix 2): its defaults, Appendix 2 end to end, Tables 5 and 7, and identities over random
// geometries; Appendix 1 is in edr_correction_appendix1_test.cpp, the R0 line and the statuses in
// edr_correction_status_test.cpp. The paper works in US units; its inputs are converted with exact
// factors (tests/support/correction_cases.h) and every comparison with a printed number uses half
// a unit of the last printed digit. The value this code measured is written beside each tolerance.
#include "edr/correction.h"
#include "geom/angle.h"

#include <gtest/gtest.h>

#include <Eigen/LU>  // Matrix::determinant

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <vector>

#include "tests/support/allocation_counter.h"
#include "tests/support/correction_cases.h"
#include "tests/support/defaults.h"

namespace edr_correction_test {

using namespace crashfit::edr;
using namespace crashfit::edr::correction_cases;

Mat2 frame_1_to_2(double th) {
  Mat2 M;
  M << std::cos(th), std::sin(th), -std::sin(th), std::cos(th);
  return M;
}


// Realistic passenger-car geometries: masses 800-3000 kg, radius of gyration 1.1-1.6 m, impulse
// centroids and EDRs within a 5.4 m x 2 m outline, readings up to 15 m/s per axis.
CorrectionInput random_input(Uniform& U) {
  CorrectionInput in;
  for (BodyParams* b : {&in.body_1, &in.body_2}) {
    b->mass_kg = U(800.0, 3000.0);
    const double k = U(1.1, 1.6);
    b->yaw_inertia_kgm2 = b->mass_kg * k * k;
    b->r_P_m = Vec2(U(-2.7, 2.7), U(-1.0, 1.0));
  }
  in.heading_2_in_1_rad = U(-kPi, kPi);
  in.restitution = U(0.0, 0.5);
  in.r_BA_m = Vec2(U(-2.5, 2.5), U(-0.9, 0.9));
  in.dv_1A_mps = Vec2(U(-15.0, 15.0), U(-15.0, 15.0));
  return in;
}

CorrectionInput mirrored(CorrectionInput in) {
  in.body_1.r_P_m.y() = -in.body_1.r_P_m.y();
  in.body_2.r_P_m.y() = -in.body_2.r_P_m.y();
  in.r_BA_m.y() = -in.r_BA_m.y();
  in.dv_1A_mps.y() = -in.dv_1A_mps.y();
  in.heading_2_in_1_rad = -in.heading_2_in_1_rad;
  return in;
}

// Every default of CorrectionDef is its in-class value and what correction_defaults() returns.
TEST(CorrectionDefaults, InClassValuesAreTheDocumentedDefaults) {
  const CorrectionDef in_class{}, fn = correction_defaults();
  crashfit::test::expect_default(in_class.singular_det_R, fn.singular_det_R, 0.01, "singular_det_R");
  crashfit::test::expect_default(in_class.warn_det_R, fn.warn_det_R, 0.25, "warn_det_R");
}

// ---- 1. Appendix 2 end to end -----------------------------------------------------------------
TEST(EdrCorrectionAppendix2, VehicleDataMatchThePaper) {
  const BodyParams c = chevy(), b = buick();
  EXPECT_NEAR(c.mass_kg / kSlug, 88.021, 0.0005);                        // 88.0213
  EXPECT_NEAR(b.mass_kg / kSlug, 116.709, 0.0005);                       // 116.7091
  EXPECT_NEAR(c.yaw_inertia_kgm2 / (kSlug * kFt * kFt), 1837.0, 0.5);    // 1836.69
  EXPECT_NEAR(b.yaw_inertia_kgm2 / (kSlug * kFt * kFt), 2683.0, 0.5);    // 2683.27
  EXPECT_NEAR(ft(std::sqrt(k_sq(c))), 4.568, 0.0005);                    // 4.56798
  EXPECT_NEAR(ft(std::sqrt(k_sq(b))), 4.795, 0.0005);                    // 4.79490
  EXPECT_NEAR(ft(b.r_P_m.x()), 7.047, 0.0005);                           // 7.04667
}

TEST(EdrCorrectionAppendix2, EdrAEndToEnd) {
  const CorrectionResult r = correct(edr_A(), correction_defaults());
  ASSERT_EQ(r.status, CorrectionStatus::Ok);
  ASSERT_TRUE(r.corrected.has_value());
  const Corrected& c = *r.corrected;

  // Rotation matrix, eqs. (71)/(74) and (79).
  EXPECT_NEAR(r.R(0, 0), 0.895, 0.0005);   // a = 0.895047
  EXPECT_NEAR(r.R(0, 1), -0.589, 0.0005);  // b = -0.589462
  EXPECT_NEAR(r.R(1, 0), 0.546, 0.0005);   // c = 0.545756
  EXPECT_NEAR(r.R(1, 1), 4.065, 0.0005);   // d = 4.065202
  EXPECT_NEAR(r.det_R, 3.960, 0.0005);     // 3.960249
  EXPECT_NEAR(r.det_R, r.R.determinant(), 1e-14);  // eq. (79)'s two forms agree (diff 0)

  // Vehicle 1 at its CG, eqs. (81)-(82) and (67).
  EXPECT_NEAR(mph(c.dv_1_mps.x()), 1.624, 0.0005);    // 1.624341
  EXPECT_NEAR(mph(c.dv_1_mps.y()), -6.169, 0.0005);   // -6.168572
  EXPECT_NEAR(mph(c.dv_1_mag_mps), 6.379, 0.0005);    // 6.378853
  EXPECT_NEAR(c.dv_1_mps.x() / c.dv_1_mag_mps, 0.255, 0.0005);   // 0.254643
  EXPECT_NEAR(c.dv_1_mps.y() / c.dv_1_mag_mps, -0.967, 0.0005);  // -0.967035
  EXPECT_NEAR(c.domega_1_radps, 3.389, 0.0005);               // 3.388645
  EXPECT_NEAR(c.domega_1_radps / kDeg, 194.155, 0.0005);      // 194.155032

  // Vehicle 2 from momentum, eq. (102), in vehicle 1's frame and in its own (Appendix 2's M).
  EXPECT_NEAR(mph(c.dv_2_in_1_mps.x()), -1.225, 0.0005);  // -1.225069
  EXPECT_NEAR(mph(c.dv_2_in_1_mps.y()), 4.652, 0.0005);   // 4.652303
  EXPECT_NEAR(mph(c.dv_2_mps.x()), -4.652, 0.0005);       // -4.652303
  EXPECT_NEAR(mph(c.dv_2_mps.y()), -1.225, 0.0005);       // -1.225069
  EXPECT_NEAR(mph(c.dv_2_mag_mps), 4.811, 0.0005);        // 4.810895
  EXPECT_NEAR(c.domega_2_radps, -0.165, 0.0005);          // -0.164882
  EXPECT_NEAR(c.domega_2_radps / kDeg, -9.447, 0.0005);   // -9.447070

  // Lever arms (eq. 86, signed as Appendix 2 prints them) and γ (eq. 92).
  EXPECT_NEAR(ft(c.lever_arm_1_m), 7.558, 0.0005);   // 7.557903
  EXPECT_NEAR(ft(c.lever_arm_2_m), -0.537, 0.0005);  // -0.537251
  EXPECT_NEAR(c.gamma_1, 0.268, 0.0005);             // 0.267559
  EXPECT_NEAR(c.gamma_2, 0.988, 0.0005);             // 0.987601

  // Closing-velocity component along the PDOF, eqs. (101) and (105).
  EXPECT_NEAR(mph(c.closing_speed_pdof_mps), 24.967, 0.0005);         // 24.967151
  EXPECT_NEAR(mph(c.closing_speed_pdof_one_dv_mps), 24.967, 0.0005);  // 24.967151

  // Closing speed along the known closing direction (Appendix 2): cos φ = -0.967.
  const Vec2 dv_hat = c.dv_1_mps / c.dv_1_mag_mps;
  EXPECT_NEAR(dv_hat.dot(appendix2_closing_dir()), -0.967, 0.0005);  // -0.967035
  const auto vc = closing_speed_along(c.closing_speed_pdof_mps, dv_hat, appendix2_closing_dir());
  ASSERT_TRUE(vc.has_value());
  EXPECT_NEAR(mph(*vc), 25.818, 0.0005);  // 25.818258

  // PDOF: the impulse points −y and slightly +x (from the right-rear): atan2 = −75.25°, 3 o'clock.
  EXPECT_NEAR(c.pdof_1_rad / kDeg, -75.247, 0.0005);  // -75.247470
  EXPECT_EQ(crashfit::geom::pdof_clock(c.pdof_1_rad), 3);

  // eqs. (124)-(125) for EDR A: ((d−b), (a−c))/|R|.
  EXPECT_NEAR(c.sensitivity.x(), (4.065202 + 0.589462) / 3.960249, 1e-6);  // 1.175346
  EXPECT_NEAR(c.sensitivity.y(), (0.895047 - 0.545756) / 3.960249, 1e-6);  // 0.088199
}

// ---- 2. Table 5 and Table 7 -------------------------------------------------------------------
struct TableRow {
  const char* name;
  CorrectionInput in;
  double dvx_mph, dvy_mph, closing_mph;
};

TEST(EdrCorrectionTables, Table5AndTable7BestEstimates) {
  // Table 7 prints 27.07 mph for EDR D, but Table 8 gives a 0.02 mph difference from the true
  // 27 mph, i.e. 27.02; the equations give 27.0189. We test 27.02 (a misprint in Table 7).
  const TableRow rows[] = {
      {"A", edr_A(), 1.62, -6.17, 25.82},  // measured 1.6243, -6.1686, 25.8183
      {"B", edr_B(), 1.83, -5.85, 24.56},  // measured 1.8326, -5.8523, 24.5607
      {"C", edr_C(), 0.64, -5.07, 21.44},  // measured 0.6400, -5.0661, 21.4397
      {"D", edr_D(), 1.76, -6.45, 27.02},  // measured 1.7615, -6.4539, 27.0189
  };
  for (const TableRow& row : rows) {
    SCOPED_TRACE(row.name);
    const CorrectionResult r = correct(row.in, correction_defaults());
    ASSERT_EQ(r.status, CorrectionStatus::Ok);
    ASSERT_TRUE(r.corrected.has_value());
    const Corrected& c = *r.corrected;
    EXPECT_NEAR(mph(c.dv_1_mps.x()), row.dvx_mph, 0.005);
    EXPECT_NEAR(mph(c.dv_1_mps.y()), row.dvy_mph, 0.005);
    const auto vc = closing_speed_along(c.closing_speed_pdof_mps, c.dv_1_mps / c.dv_1_mag_mps,
                                        appendix2_closing_dir());
    ASSERT_TRUE(vc.has_value());
    EXPECT_NEAR(mph(*vc), row.closing_mph, 0.005);
  }
}

// ---- 3. Identities over random geometries ----------------------------------------------------
TEST(EdrCorrectionIdentities, RandomGeometries) {
  Uniform U(20240611);
  const CorrectionDef def = correction_defaults();
  double max_forward = 0, max_eq90 = 0, max_eq93 = 0, max_101_105 = 0, max_round_trip = 0, max_r0_point = 0,
         max_r0_on_line = 0, max_mirror = 0, max_dv2 = 0;
  int computed = 0, singular = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const CorrectionInput in = random_input(U);
    const CorrectionResult r = correct(in, def);
    ASSERT_TRUE(all_finite(r)) << "case " << i;
    if (r.status == CorrectionStatus::Singular) {
      ++singular;
      EXPECT_FALSE(r.corrected.has_value());
      EXPECT_LE(std::abs(r.det_R), def.singular_det_R);
      continue;
    }
    ASSERT_TRUE(r.status == CorrectionStatus::Ok || r.status == CorrectionStatus::NearSingular) << "case " << i;
    EXPECT_EQ(r.status == CorrectionStatus::NearSingular, std::abs(r.det_R) < def.warn_det_R);
    ASSERT_TRUE(r.corrected.has_value());
    ++computed;
    const Corrected& c = *r.corrected;
    const double k1 = k_sq(in.body_1), k2 = k_sq(in.body_2);
    const Vec2& rP1 = in.body_1.r_P_m;
    const Vec2& rP2 = in.body_2.r_P_m;
    const Vec2 dv_hat = c.dv_1_mps / c.dv_1_mag_mps;

    // R·Δv_CG = Δv_A (eqs. 72, 81-82).
    max_forward = std::max(max_forward, (r.R * c.dv_1_mps - in.dv_1A_mps).norm() / in.dv_1A_mps.norm());

    // eq. (90): Δv_P·Δv̂ = |Δv|·(1 + h²/k²), Δv_P = Δv_CG + Δω × r_P (eq. 87).
    const Vec2 dv1_P = c.dv_1_mps + omega_cross(c.domega_1_radps, rP1);
    const double eq90_rhs = c.dv_1_mag_mps * (1.0 + c.lever_arm_1_m * c.lever_arm_1_m / k1);
    max_eq90 = std::max(max_eq90, std::abs(dv1_P.dot(dv_hat) - eq90_rhs) / eq90_rhs);

    // Vehicle 2 is −(m1/m2)·Δv1 (eq. 102), rotated by Appendix 2's M.
    const Mat2 M = frame_1_to_2(in.heading_2_in_1_rad);
    const Vec2 dv2_expected = -(in.body_1.mass_kg / in.body_2.mass_kg) * c.dv_1_mps;
    max_dv2 = std::max(max_dv2, (c.dv_2_in_1_mps - dv2_expected).norm() / dv2_expected.norm());
    max_dv2 = std::max(max_dv2, (M.transpose() * c.dv_2_mps - dv2_expected).norm() / dv2_expected.norm());
    EXPECT_NEAR(c.domega_2_radps, cross(rP2, c.dv_2_mps) / k2, 1e-12 * (1.0 + std::abs(c.domega_2_radps)));

    // eq. (93): (Δv1_P − Δv2_P)·Δv̂1 = |Δv1|/γ1 + |Δv2|/γ2, Δv2_P taken back to vehicle 1's frame.
    const Vec2 dv2_P_in_2 = c.dv_2_mps + omega_cross(c.domega_2_radps, rP2);
    const double eq93_lhs = (dv1_P - M.transpose() * dv2_P_in_2).dot(dv_hat);
    const double eq93_rhs = c.dv_1_mag_mps / c.gamma_1 + c.dv_2_mag_mps / c.gamma_2;
    max_eq93 = std::max(max_eq93, std::abs(eq93_lhs - eq93_rhs) / eq93_rhs);
    EXPECT_GE(eq93_lhs, 0.0);  // the text after eq. (91)
    // eq. (101) and eq. (93)/(1+ε) are the same number.
    EXPECT_NEAR(c.closing_speed_pdof_mps, eq93_rhs / (1.0 + in.restitution), 1e-12 * eq93_rhs);

    // eq. (101) == eq. (105).
    max_101_105 = std::max(max_101_105, std::abs(c.closing_speed_pdof_mps - c.closing_speed_pdof_one_dv_mps) /
                                            c.closing_speed_pdof_mps);

    // Round trip: reading_at (eq. 76) then correct() recovers Δv_CG.
    CorrectionInput again = in;
    again.dv_1A_mps = reading_at(c.dv_1_mps, rP1, in.r_BA_m, k1);
    const CorrectionResult r2 = correct(again, def);
    ASSERT_TRUE(r2.corrected.has_value());
    max_round_trip = std::max(max_round_trip, (r2.corrected->dv_1_mps - c.dv_1_mps).norm() / c.dv_1_mag_mps);

    // The R0 point (eq. 114) has zero Δv and lies on the R0 line (eqs. 106, 117).
    const auto p0 = r0_point(c.dv_1_mps, rP1, k1);
    ASSERT_TRUE(p0.has_value());
    // Relative to ‖R‖·|Δv|: far from the CG (small Δω) R has large entries that cancel.
    const double R0_norm = reading_matrix(rP1, *p0, k1).norm();
    max_r0_point = std::max(max_r0_point, reading_at(c.dv_1_mps, rP1, *p0, k1).norm() / (R0_norm * c.dv_1_mag_mps));
    max_r0_on_line = std::max(max_r0_on_line, std::abs(rP1.dot(*p0) + k1) / (k1 + rP1.norm() * p0->norm()));
    const R0Line line = r0_line(rP1, k1);
    EXPECT_NEAR(cross(line.direction, *p0 - line.point_m), 0.0, 1e-12 * (1.0 + p0->norm()));

    // Mirror symmetry (y → −y, θ2 → −θ2).
    const CorrectionResult m = correct(mirrored(in), def);
    ASSERT_EQ(m.status, r.status);
    ASSERT_TRUE(m.corrected.has_value());
    const Corrected& mc = *m.corrected;
    auto rel = [](double mirrored_value, double expected) {
      return std::abs(mirrored_value - expected) / (1.0 + std::abs(expected));
    };
    for (double e : {rel(m.det_R, r.det_R), rel(mc.dv_1_mps.x(), c.dv_1_mps.x()), rel(mc.dv_1_mps.y(), -c.dv_1_mps.y()),
                     rel(mc.domega_1_radps, -c.domega_1_radps), rel(mc.domega_2_radps, -c.domega_2_radps),
                     rel(mc.pdof_1_rad, -c.pdof_1_rad), rel(mc.pdof_2_rad, -c.pdof_2_rad),
                     rel(mc.lever_arm_1_m, -c.lever_arm_1_m), rel(mc.lever_arm_2_m, -c.lever_arm_2_m),
                     rel(mc.closing_speed_pdof_mps, c.closing_speed_pdof_mps),
                     rel(mc.closing_speed_pdof_one_dv_mps, c.closing_speed_pdof_one_dv_mps),
                     rel(mc.dv_2_mps.x(), c.dv_2_mps.x()), rel(mc.dv_2_mps.y(), -c.dv_2_mps.y())}) {
      max_mirror = std::max(max_mirror, e);
    }
  }
  std::printf("[ measured ] %d computed, %d singular; max rel. errors: R*dv_cg=dv_A %.2e, eq90 %.2e, eq93 %.2e, "
              "eq101-105 %.2e, dv2 %.2e, round trip %.2e, R0 point dv %.2e, R0 point on line %.2e, mirror %.2e\n",
              computed, singular, max_forward, max_eq90, max_eq93, max_101_105, max_dv2, max_round_trip,
              max_r0_point, max_r0_on_line, max_mirror);
  EXPECT_GT(computed, n / 2);
  EXPECT_LE(max_forward, 1e-12);     // measured 1.8e-14 (largest near |R| = 0.01)
  EXPECT_LE(max_eq90, 1e-12);        // measured 6.6e-16
  EXPECT_LE(max_eq93, 1e-12);        // measured 5.6e-16
  EXPECT_LE(max_101_105, 1e-12);     // measured 6.3e-16
  EXPECT_LE(max_dv2, 1e-12);         // measured 4.2e-16
  EXPECT_LE(max_round_trip, 1e-12);  // measured 2.0e-14 (amplified by 1/|R| down to |R| = 0.01)
  EXPECT_LE(max_r0_point, 1e-12);    // measured 4.2e-16
  EXPECT_LE(max_r0_on_line, 1e-12);  // measured 1.9e-16
  EXPECT_LE(max_mirror, 1e-12);      // measured 0 (the mirror is exact in floating point)
}

TEST(EdrCorrectionIdentities, EdrOnTheR0LineIsSingularWithoutNaN) {
  Uniform U(7);
  const CorrectionDef def = correction_defaults();
  double max_abs_det = 0, max_perp = 0, max_distance = 0;
  for (int i = 0; i < 5000; ++i) {
    CorrectionInput in = random_input(U);
    const double k1 = k_sq(in.body_1);
    const Vec2& rP = in.body_1.r_P_m;
    const R0Line line = r0_line(rP, k1);
    EXPECT_NEAR(line.direction.norm(), 1.0, 1e-15);
    EXPECT_NEAR(line.direction.dot(rP), 0.0, 1e-15 * rP.norm());  // perpendicular to r_P
    in.r_BA_m = line.point_m + U(-3.0, 3.0) * line.direction;
    const CorrectionResult r = correct(in, def);
    ASSERT_EQ(r.status, CorrectionStatus::Singular) << "case " << i;
    EXPECT_FALSE(r.corrected.has_value());
    ASSERT_TRUE(all_finite(r));
    max_abs_det = std::max(max_abs_det, std::abs(r.det_R));
    max_distance = std::max(max_distance, r.distance_to_r0_line_m);
    // eq. (112): the reading of an EDR on the R0 line is parallel to r_P, perpendicular to the line.
    const Vec2 dv_cg(U(-15.0, 15.0), U(-15.0, 15.0));
    const Vec2 reading = reading_at(dv_cg, rP, in.r_BA_m, k1);
    max_perp = std::max(max_perp, std::abs(reading.dot(line.direction)) / (dv_cg.norm() * r.R.norm()));
  }
  std::printf("[ measured ] on the R0 line: max |R| %.2e, max distance %.2e m, max |reading . dir| %.2e\n",
              max_abs_det, max_distance, max_perp);
  EXPECT_LE(max_abs_det, 1e-12);   // measured 6.7e-16
  EXPECT_LE(max_distance, 1e-12);  // measured 1.0e-14 m
  EXPECT_LE(max_perp, 1e-12);      // measured 4.3e-16
}

TEST(EdrCorrectionIdentities, SensitivityIsTheResponseToAnOffset) {
  // eqs. (123)-(125) with β = 1: an offset δ on both components moves Δv_CG by δ·sensitivity.
  Uniform U(99);
  double max_err = 0;
  for (int i = 0; i < 1000; ++i) {
    const CorrectionInput in = random_input(U);
    const CorrectionResult r = correct(in, correction_defaults());
    if (!r.corrected) continue;
    CorrectionInput shifted = in;
    const double delta = 0.8;  // m/s, the 2.9 km/h offset of the paper's Δv corridor
    shifted.dv_1A_mps += Vec2(delta, delta);
    const CorrectionResult s = correct(shifted, correction_defaults());
    ASSERT_TRUE(s.corrected.has_value());
    const Vec2 moved = s.corrected->dv_1_mps - r.corrected->dv_1_mps;
    max_err = std::max(max_err, (moved - delta * r.corrected->sensitivity).norm());
  }
  std::printf("[ measured ] offset response vs eqs. (124)-(125): max error %.2e m/s\n", max_err);
  EXPECT_LE(max_err, 1e-11);  // measured 6.6e-14 m/s
}

TEST(EdrCorrectionIdentities, NoHeapAllocationInCorrect) {
  const CorrectionInput inputs[] = {edr_A(), edr_D(), appendix2_input(-7.8, -1.5, 0.0, 0.0)};
  const CorrectionDef def = correction_defaults();
  double sink = 0;
  const long before = crashfit::test::allocations();
  for (const CorrectionInput& in : inputs) {
    const CorrectionResult r = correct(in, def);
    sink += r.det_R;
  }
  const long after = crashfit::test::allocations();
  EXPECT_EQ(after - before, 0);  // measured 0
  EXPECT_TRUE(std::isfinite(sink));
}


// The form the Monte Carlo calls (vehicle 2's frame given, the PDOF angles skipped or asked) is
// the full correction bit for bit: every field but the two angles equal, the angles 0 when skipped
// and equal when asked. Over the random geometries, an EDR on the R0 line, a zero reading and an
// invalid input.
TEST(EdrCorrectionIdentities, GivenFrameAndSkippedAnglesAreTheFullCorrection) {
  Uniform U(20261222);
  const CorrectionDef def = correction_defaults();
  std::vector<CorrectionInput> inputs = {edr_A(), edr_D(), appendix2_input(-7.8, -1.5, 0.0, 0.0)};
  CorrectionInput bad = edr_A();
  bad.body_1.mass_kg = 0.0;
  inputs.push_back(bad);
  for (int i = 0; i < 5000; ++i) inputs.push_back(random_input(U));
  int corrected = 0;
  const long before = crashfit::test::allocations();
  for (const CorrectionInput& in : inputs) {
    const CorrectionResult full = correct(in, def);
    const crashfit::geom::Rot rot = crashfit::geom::rot(in.heading_2_in_1_rad);
    const CorrectionResult asked = correct(in, def, rot, PdofAngles::Compute);
    const CorrectionResult skipped = correct(in, def, rot, PdofAngles::Skip);
    for (const CorrectionResult* r : {&asked, &skipped}) {
      ASSERT_EQ(r->status, full.status);
      EXPECT_EQ(r->R, full.R);
      EXPECT_EQ(r->det_R, full.det_R);
      EXPECT_EQ(r->distance_to_r0_line_m, full.distance_to_r0_line_m);
      EXPECT_EQ(r->has_r0_line, full.has_r0_line);
      ASSERT_EQ(r->corrected.has_value(), full.corrected.has_value());
    }
    if (!full.corrected) continue;
    ++corrected;
    Corrected expected = *full.corrected;
    const Corrected& a = *asked.corrected;
    EXPECT_EQ(a.pdof_1_rad, expected.pdof_1_rad);
    EXPECT_EQ(a.pdof_2_rad, expected.pdof_2_rad);
    expected.pdof_1_rad = 0.0;
    expected.pdof_2_rad = 0.0;
    for (const Corrected* c : {&a, &*skipped.corrected}) {
      EXPECT_EQ(c->dv_1_mps, expected.dv_1_mps);
      EXPECT_EQ(c->dv_1_mag_mps, expected.dv_1_mag_mps);
      EXPECT_EQ(c->domega_1_radps, expected.domega_1_radps);
      EXPECT_EQ(c->lever_arm_1_m, expected.lever_arm_1_m);
      EXPECT_EQ(c->gamma_1, expected.gamma_1);
      EXPECT_EQ(c->dv_2_in_1_mps, expected.dv_2_in_1_mps);
      EXPECT_EQ(c->dv_2_mps, expected.dv_2_mps);
      EXPECT_EQ(c->dv_2_mag_mps, expected.dv_2_mag_mps);
      EXPECT_EQ(c->domega_2_radps, expected.domega_2_radps);
      EXPECT_EQ(c->lever_arm_2_m, expected.lever_arm_2_m);
      EXPECT_EQ(c->gamma_2, expected.gamma_2);
      EXPECT_EQ(c->closing_speed_pdof_mps, expected.closing_speed_pdof_mps);
      EXPECT_EQ(c->closing_speed_pdof_one_dv_mps, expected.closing_speed_pdof_one_dv_mps);
      EXPECT_EQ(c->sensitivity, expected.sensitivity);
    }
    EXPECT_EQ(skipped.corrected->pdof_1_rad, 0.0);
    EXPECT_EQ(skipped.corrected->pdof_2_rad, 0.0);
  }
  EXPECT_EQ(crashfit::test::allocations() - before, 0);  // measured 0
  EXPECT_GT(corrected, 4000);  // the Singular and invalid cases aside
}

}  // namespace edr_correction_test

// Crash pulses: the CSV reader's errors, the CSV round trip, and the continuous-time correction
// (eqs. 49-50) against a rigid body whose motion is known in closed form, beside the instantaneous
// one (eq. 55), whose error vanishes with the rotation during the pulse.
#include "edr/pulse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/defaults.h"
#include "tests/support/conversions.h"

namespace crashfit::edr {
namespace edr_pulse_test {

using V = Vec2;
using crashfit::test::kPi;

V rot(double psi, const V& v) { return V(std::cos(psi) * v.x() - std::sin(psi) * v.y(), std::sin(psi) * v.x() + std::cos(psi) * v.y()); }

// A rigid body over a pulse of duration D: CG acceleration (earth frame) dV·(1 − cos 2πt/D)/D,
// whose integral is dV; yaw rate Ω·(1 − cos πt/D)/2 from 0 to Ω. The sensor at r_A (module yawed
// by mu) measures a_A = a_CG + α × r − ω²·r in its own axes, r = Rot(ψ)·r_A.
Pulse rigid_body_pulse(const V& dV, double Omega, double D, const V& r_A, double mu, int n) {
  Pulse p;
  p.file = "synthetic";
  for (int k = 0; k <= n; ++k) {
    const double t = D * k / n;
    const double omega = Omega * 0.5 * (1 - std::cos(kPi * t / D));
    const double alpha = Omega * 0.5 * kPi / D * std::sin(kPi * t / D);
    const double psi = Omega * 0.5 * (t - D / kPi * std::sin(kPi * t / D));
    const V r = rot(psi, r_A);
    const V a_W = dV * (1 - std::cos(2 * kPi * t / D)) / D + alpha * V(-r.y(), r.x()) - omega * omega * r;
    const V a_M = rot(-mu, rot(-psi, a_W));
    p.t_s.push_back(t);
    p.ax_M_mps2.push_back(a_M.x());
    p.ay_M_mps2.push_back(a_M.y());
    p.yaw_rate_radps.push_back(omega);
  }
  return p;
}

PulseDef no_filter() {
  PulseDef d = pulse_defaults();
  d.cfc_hz = 0.0;
  return d;
}

// The IPTM Chevy's scale: Δv_CG about (0.6, −2.8) m/s, 195 deg/s after a 100 ms pulse (about
// 10° of rotation), EDR A at (−7.8, −1.5) ft in a module mounted along −y.
const V kDv(0.59, -2.75), kRA(-2.377, -0.457);
constexpr double kOmega = 3.40, kMu = -kPi / 2;

// Every default of PulseDef is its in-class value and what pulse_defaults() returns.
TEST(PulseDefaults, InClassValuesAreTheDocumentedDefaults) {
  const PulseDef in_class{}, fn = pulse_defaults();
  test::expect_default(in_class.cfc_hz, fn.cfc_hz, 60.0, "cfc_hz");
}

TEST(Pulse, ContinuousCorrectionRecoversCgDv) {
  const Pulse p = rigid_body_pulse(kDv, kOmega, 0.1, kRA, kMu, 4000);
  const PulseAnalysis a = analyse_pulse(p, kRA, kMu, no_filter());
  ASSERT_TRUE(a.dv_cg_continuous_mps);
  EXPECT_LT((*a.dv_cg_continuous_mps - kDv).norm() / kDv.norm(), 1e-6);  // 1.5e-7 at 40 kHz (6.1e-7 at 20 kHz)
  EXPECT_NEAR(*a.rotation_rad, kOmega * 0.05, 1e-12);                    // 0.17 rad = 9.7°, exact to 6e-17
  EXPECT_NEAR(*a.domega_radps, kOmega, 1e-15);
  // The instantaneous approximation misses by a third at this rotation: the 8 m/s of Δω × r_A turn
  // by up to 9.7° while they build up.
  const double inst = (*a.dv_cg_instantaneous_mps - kDv).norm() / kDv.norm();
  EXPECT_GT(inst, 0.2);  // 0.334
}

// The paper's "rotation correction": a sensor at the CG integrates to the global Δv only with the
// yaw during the pulse removed; the local (vehicle-frame) integral is rotated away from it.
TEST(Pulse, GlobalIntegralOfCgSensorIsCgDv) {
  const Pulse p = rigid_body_pulse(kDv, kOmega, 0.1, V::Zero(), 0.0, 2000);
  const PulseAnalysis a = analyse_pulse(p, V::Zero(), 0.0, no_filter());
  EXPECT_LT((*a.dv_global_mps - kDv).norm(), 1e-7);  // 2.7e-8 m/s
  EXPECT_GT((a.dv_local_mps - kDv).norm(), 0.05);    // 0.110 m/s: the 9.7° the vehicle turned
}

// eq. (55) becomes exact as the pulse (and the rotation during it) shrinks: the error falls in
// proportion to the duration.
TEST(Pulse, InstantaneousErrorVanishesWithDuration) {
  std::vector<double> err;
  for (double D : {0.1, 0.01, 0.001}) {
    const Pulse p = rigid_body_pulse(kDv, kOmega, D, kRA, kMu, 2000);
    const PulseAnalysis a = analyse_pulse(p, kRA, kMu, no_filter());
    err.push_back((*a.dv_cg_instantaneous_mps - kDv).norm() / kDv.norm());  // 0.334, 0.0334, 0.00334
  }
  EXPECT_NEAR(err[1] / err[0], 0.1, 0.005);  // 0.1000
  EXPECT_NEAR(err[2] / err[1], 0.1, 0.005);  // 0.1000
  EXPECT_LT(err[2], 0.005);
}

// The CFC 60 filter smooths the pulse; the correction then recovers Δv_CG to a small fraction
// (the filter moves acceleration in time while the body rotates).
TEST(Pulse, Cfc60KeepsTheCorrectionClose) {
  Pulse p = rigid_body_pulse(kDv, kOmega, 0.1, kRA, kMu, 2000);
  const PulseAnalysis a = analyse_pulse(p, kRA, kMu, pulse_defaults());
  EXPECT_LT((*a.dv_cg_continuous_mps - kDv).norm() / kDv.norm(), 0.01);  // 0.0025
}

TEST(Pulse, CsvRoundTripKeepsEveryDouble) {
  const Pulse p = rigid_body_pulse(kDv, kOmega, 0.1, kRA, kMu, 200);
  const Pulse q = parse_pulse_csv(pulse_csv(p), "round-trip");
  ASSERT_EQ(q.t_s.size(), p.t_s.size());
  for (std::size_t k = 0; k < p.t_s.size(); ++k) {
    EXPECT_EQ(q.t_s[k], p.t_s[k]);
    EXPECT_EQ(q.ax_M_mps2[k], p.ax_M_mps2[k]);
    EXPECT_EQ(q.ay_M_mps2[k], p.ay_M_mps2[k]);
    EXPECT_EQ(q.yaw_rate_radps[k], p.yaw_rate_radps[k]);
  }
}

TEST(Pulse, UnitsInTheHeaderAreApplied) {
  const Pulse p = parse_pulse_csv("# a comment\nay [m/s^2], t [ms], ax [g], yaw_rate [deg/s]\n1, 0, 1, 180\n2, 10, 0.5, 90\n", "f.csv");
  ASSERT_EQ(p.t_s.size(), 2u);
  EXPECT_DOUBLE_EQ(p.t_s[1], 0.01);
  EXPECT_DOUBLE_EQ(p.ax_M_mps2[0], 9.80665);
  EXPECT_DOUBLE_EQ(p.ay_M_mps2[1], 2.0);
  EXPECT_DOUBLE_EQ(p.yaw_rate_radps[0], kPi);
  EXPECT_FALSE(parse_pulse_csv("t [s], ax [g], ay [g]\n0, 0, 0\n0.001, 1, 1\n", "f.csv").has_yaw_rate());
}

// Every bad file names the file and the line.
TEST(Pulse, BadFilesNameTheLine) {
  struct Bad {
    const char* text;
    int line;
    const char* what;
  } bad[] = {
      {"t [s], ax [g]\n0, 0\n", 1, "missing column \"ay\""},
      {"t [s], ax [g], ay [g], az [g]\n", 1, "unknown column"},
      {"t [s], ax, ay [g]\n", 1, "has no unit"},
      {"t [s], ax [mph], ay [g]\n", 1, "is not acceleration"},
      {"t [s], ax [g], ay [g], ax [g]\n", 1, "appears twice"},
      {"t [s], ax [g], ay [g]\n0, 0, 0\n0.001, nan, 0\n", 3, "not a finite number"},
      {"t [s], ax [g], ay [g]\n0, 0, 0\n0.001, 1, x\n", 3, "not a finite number"},
      {"t [s], ax [g], ay [g]\n0, 0, 0\n\n0.002, 1, 1\n0.002, 1, 1\n", 5, "does not increase"},
      {"t [s], ax [g], ay [g]\n0, 0, 0\n0.001, 1\n", 3, "expected 3 comma-separated values"},
      {"t [s], ax [g], ay [g]\n0, 0, 0\n", 2, "at least 2 samples"},
  };
  for (const Bad& b : bad) {
    try {
      parse_pulse_csv(b.text, "pulse.csv");
      ADD_FAILURE() << "accepted: " << b.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "pulse.csv");
      EXPECT_EQ(e.where().line, b.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.what), std::string::npos) << e.what();
    }
  }
}

TEST(Pulse, FilterRefusesUnevenOrCoarseSampling) {
  Pulse p = parse_pulse_csv("t [s], ax [g], ay [g]\n0, 0, 0\n0.001, 1, 1\n0.003, 1, 1\n", "f.csv");
  EXPECT_THROW(analyse_pulse(p, V::Zero(), 0.0, pulse_defaults()), InputError);
  EXPECT_NO_THROW(analyse_pulse(p, V::Zero(), 0.0, no_filter()));
  Pulse q = parse_pulse_csv("t [s], ax [g], ay [g]\n0, 0, 0\n0.01, 1, 1\n0.02, 1, 1\n", "f.csv");  // 100 Hz, CFC 60 needs > 249 Hz
  EXPECT_THROW(analyse_pulse(q, V::Zero(), 0.0, pulse_defaults()), InputError);
}

}  // namespace edr_pulse_test
}  // namespace crashfit::edr

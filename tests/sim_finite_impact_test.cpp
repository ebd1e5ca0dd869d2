// The finite-duration collision: impulse closure, conservation of linear and angular momentum,
// convergence to the instantaneous impulse model as the pulse shortens, the half-sine shape, a
// fixed obstacle and the statuses. The case is IPTM 2018 test 3 (tests/support/iptm_impact.h).
#include "sim/finite_impact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/defaults.h"
#include "tests/support/iptm_impact.h"

namespace crashfit::sim {
namespace sim_finite_impact_test {

using geom::cross;

const test::IptmImpact& iptm() { return test::iptm_impact(); }
FiniteImpactResult run(double duration_s, double sample_period_s = 1e-4) {
  return test::iptm_finite_impact(duration_s, sample_period_s);
}

// Every default of FiniteImpactDef is its in-class value and what finite_impact_defaults() returns.
TEST(FiniteImpactDefaults, InClassValuesAreTheDocumentedDefaults) {
  using test::expect_default;
  const FiniteImpactDef in_class{}, fn = finite_impact_defaults();
  expect_default(in_class.shape, fn.shape, PulseShape::Haversine, "shape");
  expect_default(in_class.duration_s, fn.duration_s, 0.100, "duration_s");
  expect_default(in_class.sample_period_s, fn.sample_period_s, 1e-4, "sample_period_s");
  expect_default(in_class.rtol, fn.rtol, 1e-11, "rtol");
  expect_default(in_class.atol, fn.atol, 1e-11, "atol");
  expect_default(in_class.max_steps, fn.max_steps, 100000L, "max_steps");
}

// The impulse delivered, ∫F dt integrated by CVODE, is the impulse model's P; and each body's
// momentum changes by it.
TEST(FiniteImpact, DeliversTheImpulse) {
  const test::IptmImpact& c = iptm();
  const FiniteImpactResult r = run(0.1);
  ASSERT_EQ(r.status, FiniteImpactStatus::Ok) << r.message;
  const Vec2 P = c.stage.result.impulse_W_ns;  // (929, −3705) N·s on the Chevy
  EXPECT_LT((r.impulse_delivered_W_ns - P).norm() / P.norm(), 1e-9);  // 5.0e-12
  const RigidBodyState &c0 = r.samples.front().body[0], &c1 = r.samples.back().body[0];
  const RigidBodyState &b0 = r.samples.front().body[1], &b1 = r.samples.back().body[1];
  EXPECT_LT((c.input.body_1.mass_kg * (c1.v_W_mps - c0.v_W_mps) - P).norm() / P.norm(), 1e-9);  // 5.0e-12
  EXPECT_LT((c.input.body_2.mass_kg * (b1.v_W_mps - b0.v_W_mps) + P).norm() / P.norm(), 1e-9);  // 5.0e-12
  EXPECT_EQ(r.samples.size(), 1001u);
  EXPECT_EQ(r.samples.back().t_s, 0.1);
  EXPECT_LT(r.steps, 2000);  // 130 steps, 194 right-hand sides
}

// No external force or moment on the pair: m1·v1 + m2·v2 and Σ (m·r × v + I·ω) (about the origin)
// stay what they were, at every sample.
TEST(FiniteImpact, ConservesLinearAndAngularMomentum) {
  const test::IptmImpact& c = iptm();
  const FiniteImpactResult r = run(0.1);
  ASSERT_EQ(r.status, FiniteImpactStatus::Ok) << r.message;
  const double m1 = c.input.body_1.mass_kg, m2 = c.input.body_2.mass_kg;
  const double I1 = c.input.body_1.yaw_inertia_kgm2, I2 = c.input.body_2.yaw_inertia_kgm2;
  const auto p = [&](const FiniteImpactSample& s) { return Vec2(m1 * s.body[0].v_W_mps + m2 * s.body[1].v_W_mps); };
  const auto L = [&](const FiniteImpactSample& s) {
    return m1 * cross(s.body[0].r_W_m, s.body[0].v_W_mps) + I1 * s.body[0].yaw_rate_radps +
           m2 * cross(s.body[1].r_W_m, s.body[1].v_W_mps) + I2 * s.body[1].yaw_rate_radps;
  };
  const Vec2 p0 = p(r.samples.front());
  const double L0 = L(r.samples.front());
  // Scales: |p| = 2.06e4 N·s (the Buick at 27 mph); L about the origin 5.95e4 N·m·s.
  double dp = 0.0, dL = 0.0;
  for (const FiniteImpactSample& s : r.samples) {
    dp = std::max(dp, (p(s) - p0).norm() / p0.norm());
    dL = std::max(dL, std::abs(L(s) - L0) / std::abs(L0));
  }
  EXPECT_LT(dp, 1e-10);  // 7e-16
  EXPECT_LT(dL, 1e-9);   // 2.7e-13
}

// As T → 0 the final state is the instantaneous model's: the CG velocities equal it at any T (the
// impulse is the same), and the yaw rates differ by the rotation of the lever arms during the
// pulse, in proportion to T.
TEST(FiniteImpact, ConvergesToTheInstantaneousModel) {
  const ImpactResult& inst = iptm().stage.result;
  std::vector<double> dw1, dw2;
  for (double T : {0.1, 0.01, 0.001}) {
    const FiniteImpactResult r = run(T, T / 1000);
    ASSERT_EQ(r.status, FiniteImpactStatus::Ok) << r.message;
    const FiniteImpactSample& e = r.samples.back();
    EXPECT_LT((e.body[0].v_W_mps - inst.body_1.v_W_post_mps).norm(), 1e-9);  // 1.5e-11 .. 2.8e-10 m/s
    EXPECT_LT((e.body[1].v_W_mps - inst.body_2.v_W_post_mps).norm(), 1e-9);  // 1.1e-11 .. 2.1e-10 m/s
    dw1.push_back(std::abs(e.body[0].yaw_rate_radps - inst.body_1.yaw_rate_post_radps));
    dw2.push_back(std::abs(e.body[1].yaw_rate_radps - inst.body_2.yaw_rate_post_radps));
  }
  // Chevy: 3.6067, 3.5582, 3.5530 rad/s against 3.5524 (differences 0.054, 0.0058, 0.00058 rad/s);
  // Buick: −0.0281, −0.1337, −0.1440 against −0.1451 rad/s (its lever arm is short, so the point
  // moving with the Chevy changes it by much of itself at 100 ms).
  EXPECT_NEAR(dw1[1] / dw1[0], 0.1, 0.01);  // 0.107
  EXPECT_NEAR(dw1[2] / dw1[1], 0.1, 0.01);  // 0.100
  EXPECT_NEAR(dw2[2] / dw2[1], 0.1, 0.01);  // 0.0997
  EXPECT_LT(dw1[2] / std::abs(inst.body_1.yaw_rate_post_radps), 5e-4);  // 1.6e-4
}

// The half-sine pulse delivers the same impulse, and the final CG velocities do not depend on the
// shape.
TEST(FiniteImpact, HalfSineDeliversTheImpulse) {
  FiniteImpactDef d = finite_impact_defaults();
  d.shape = PulseShape::HalfSine;
  const FiniteImpactResult r = simulate_finite_impact(iptm().input, d);
  ASSERT_EQ(r.status, FiniteImpactStatus::Ok) << r.message;
  const Vec2 P = iptm().stage.result.impulse_W_ns;
  EXPECT_LT((r.impulse_delivered_W_ns - P).norm() / P.norm(), 1e-9);                  // 2.9e-12
  EXPECT_LT((dv_cg_B0(r, 0) - iptm().stage.result.body_1.dv_B_mps).norm(), 1e-9);       // 8.5e-12 m/s
  // Its peak force π·|P|/(2T) at T/2, against the haversine's 2·|P|/T.
  EXPECT_NEAR(r.samples[500].force_W_N.norm(), std::numbers::pi * P.norm() / (2 * 0.1), 1e-9 * P.norm() / 0.1);  // 2e-16 of |P|/T
}

TEST(FiniteImpact, FixedObstacle) {
  FiniteImpactInput in = iptm().input;
  in.body_2.type = BodyType::FixedObstacle;
  in.state_2.v_W_mps = Vec2::Zero();
  in.state_2.yaw_rate_radps = 0.0;
  const FiniteImpactResult r = simulate_finite_impact(in, finite_impact_defaults());
  ASSERT_EQ(r.status, FiniteImpactStatus::Ok) << r.message;
  EXPECT_EQ(r.samples.back().body[1].r_W_m, in.state_2.r_W_m);
  EXPECT_EQ(r.rotation_rad[1], 0.0);
  EXPECT_LT((in.body_1.mass_kg * dv_cg_B0(r, 0) - r.impulse_delivered_W_ns).norm(), 1e-6);  // 2.3e-12 N·s
}

TEST(FiniteImpact, BadInputIsAStatus) {
  FiniteImpactInput in = iptm().input;
  in.body_1.mass_kg = kUnset;
  FiniteImpactResult r = simulate_finite_impact(in, finite_impact_defaults());
  EXPECT_EQ(r.status, FiniteImpactStatus::InvalidInput);
  EXPECT_EQ(r.message, "body 1: the mass must be finite and > 0");
  FiniteImpactDef d = finite_impact_defaults();
  d.duration_s = 0.0;
  r = simulate_finite_impact(iptm().input, d);
  EXPECT_EQ(r.status, FiniteImpactStatus::InvalidInput);
  EXPECT_EQ(r.message, "the pulse duration must be finite and > 0");
  EXPECT_TRUE(r.samples.empty());
}

// A CVODE failure is a status with CVODE's own flag and message.
TEST(FiniteImpact, SolverFailureIsAStatus) {
  FiniteImpactDef d = finite_impact_defaults();
  d.max_steps = 5;
  const FiniteImpactResult r = simulate_finite_impact(iptm().input, d);
  EXPECT_EQ(r.status, FiniteImpactStatus::SolverFailure);
  EXPECT_EQ(r.cvode_flag_name, "CV_TOO_MUCH_WORK");
  EXPECT_NE(r.message.find("mxstep"), std::string::npos) << r.message;
  EXPECT_LE(r.steps, 6);  // 5
}

}  // namespace sim_finite_impact_test
}  // namespace crashfit::sim

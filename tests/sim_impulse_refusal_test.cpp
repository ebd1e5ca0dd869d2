// Refusals of the impulse-momentum impact (sim/impulse.h): each documented status for its cause, no
// NaN or inf anywhere, no heap allocation in a solve, and the status names.
#include "sim/impulse.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <new>

#include "tests/support/allocation_counter.h"
#include "tests/support/impulse_cases.h"

namespace crashfit::sim {
namespace sim_impulse_refusal_test {

using namespace impulse_cases;

TEST(Impulse, RefusesNotClosing) {
  ImpactInput in = iptm_input();
  in.contact.n_W = -in.contact.n_W;  // the Buick would be pulling the Chevy: separating at P
  ImpactResult r = solve_impact(in, full_def());
  EXPECT_EQ(r.status, ImpactStatus::NotClosing);
  EXPECT_TRUE(all_finite(r));
  EXPECT_GT(r.closing_n_mps, 0.0);  // the closing velocity is still reported
  EXPECT_EQ(r.impulse_W_ns, Vec2::Zero());

  in = iptm_input();
  in.state_2.v_W_mps = Vec2(5, 0);  // sliding past along t, v_rel·n = 0 exactly
  r = solve_impact(in, full_def());
  EXPECT_EQ(r.status, ImpactStatus::NotClosing);
  EXPECT_EQ(r.closing_n_mps, 0.0);
  EXPECT_TRUE(all_finite(r));
}

// A given ratio whose tangential impulse would drive P_n negative: nᵀK(n + μt) < 0.
TEST(Impulse, RefusesTensileImpulse) {
  ImpactInput in = iptm_input();
  // With the Chevy's impact point 8.2 ft behind its CG, K_nt ≠ 0; μ = −3·K_nn/K_nt makes the
  // denominator negative.
  const Vec2 r1 = in.contact.p_W_m - in.state_1.r_W_m, r2 = in.contact.p_W_m - in.state_2.r_W_m;
  const double m1 = in.body_1.mass_kg, I1 = in.body_1.yaw_inertia_kgm2;
  const double m2 = in.body_2.mass_kg, I2 = in.body_2.yaw_inertia_kgm2;
  Mat2 K = (1 / m1 + 1 / m2) * Mat2::Identity();
  for (const auto& [r_, I_] : {std::pair{r1, I1}, std::pair{r2, I2}}) {
    Mat2 A;
    A << r_.y() * r_.y(), -r_.x() * r_.y(), -r_.x() * r_.y(), r_.x() * r_.x();
    K += A / I_;
  }
  const Vec2 n = in.contact.n_W, t(-n.y(), n.x());
  ImpactSpec def = full_def();
  def.model = ImpactModel::GivenRatio;
  def.impulse_ratio = -3 * n.dot(K * n) / t.dot(K * n);
  ImpactResult r = solve_impact(in, def);
  EXPECT_EQ(r.status, ImpactStatus::TensileImpulse);
  EXPECT_TRUE(all_finite(r));

  // The isotropic model with a large tangential approach speed of the right sign: K⁻¹·v_rel has a
  // negative normal component.
  def.model = ImpactModel::Isotropic;
  const Mat2 Ki = K.inverse();
  const double sign = (n.dot(Ki * t) > 0) ? 1.0 : -1.0;
  in.state_1.v_W_mps = 200.0 * sign * t;  // v_rel ≈ 200·sign·t − v_2: n·K⁻¹v_rel < 0
  r = solve_impact(in, def);
  EXPECT_EQ(r.status, ImpactStatus::TensileImpulse);
  EXPECT_TRUE(all_finite(r));

  // The same with the uncapped full impact: its P_n is negative too, and there is no sliding
  // solution without a friction cap.
  def.model = ImpactModel::FullImpact;
  r = solve_impact(in, def);
  EXPECT_EQ(r.status, ImpactStatus::TensileImpulse);
  EXPECT_TRUE(all_finite(r));
  EXPECT_FALSE(r.critical_ratio.has_value());
  // With a friction cap the impact slides instead.
  def.friction_cap = 0.5;
  r = solve_impact(in, def);
  EXPECT_EQ(r.status, ImpactStatus::Ok) << status_name(r.status);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(std::abs(r.impulse_ratio), 0.5, 1e-15);
}

TEST(Impulse, RefusesSingularK) {
  // Against a fixed obstacle K = (1/m1)·𝟙 + (1/I1)·r⊥r⊥ᵀ has cond K = 1 + |r1|²/k1²; with
  // k1 = 0.1 µm and |r1| = 2.5 m that is 6e14, beyond the 4e12 that singular_K_rcond = 1e-12 allows.
  ImpactInput in = iptm_input();
  in.body_1.yaw_inertia_kgm2 = 1e-14 * in.body_1.mass_kg;
  in.body_2 = {BodyType::FixedObstacle, kUnset, kUnset};
  in.state_2.v_W_mps = Vec2::Zero();
  in.state_1.v_W_mps = Vec2(0, 10);  // the Chevy slides sideways into it
  const ImpactResult r = solve_impact(in, full_def());
  EXPECT_EQ(r.status, ImpactStatus::SingularK);
  EXPECT_TRUE(all_finite(r));
}

TEST(Impulse, RefusesNonFiniteAndInvalidInput) {
  const ImpactSpec def = full_def();
  const auto status = [&](const ImpactInput& in, const ImpactSpec& d) {
    const ImpactResult r = solve_impact(in, d);
    EXPECT_TRUE(all_finite(r));
    return r.status;
  };
  EXPECT_EQ(status(ImpactInput{}, def), ImpactStatus::NonFiniteInput);  // everything unset
  EXPECT_EQ(status(iptm_input(), impact_defaults()), ImpactStatus::NonFiniteInput);  // e unset

  ImpactInput in = iptm_input();
  in.state_2.v_W_mps.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(status(in, def), ImpactStatus::NonFiniteInput);
  in = iptm_input();
  in.body_1.mass_kg = std::nan("");
  EXPECT_EQ(status(in, def), ImpactStatus::NonFiniteInput);
  ImpactSpec ratio = def;
  ratio.model = ImpactModel::GivenRatio;  // impulse_ratio unset
  EXPECT_EQ(status(iptm_input(), ratio), ImpactStatus::NonFiniteInput);

  in = iptm_input();
  in.body_1.mass_kg = 0;
  EXPECT_EQ(status(in, def), ImpactStatus::InvalidInput);
  in = iptm_input();
  in.body_2.yaw_inertia_kgm2 = -1;
  EXPECT_EQ(status(in, def), ImpactStatus::InvalidInput);
  in = iptm_input();
  in.contact.n_W *= 1.001;
  EXPECT_EQ(status(in, def), ImpactStatus::InvalidInput);
  in = iptm_input();
  in.body_2.type = BodyType::FixedObstacle;  // a fixed obstacle that moves
  EXPECT_EQ(status(in, def), ImpactStatus::InvalidInput);
  in = iptm_input();
  in.body_1.type = BodyType::FixedObstacle;
  EXPECT_EQ(status(in, def), ImpactStatus::InvalidInput);
  for (const double e : {-0.01, 1.01}) {
    ImpactSpec d = def;
    d.restitution = e;
    EXPECT_EQ(status(iptm_input(), d), ImpactStatus::InvalidInput);
  }
  ImpactSpec d = def;
  d.friction_cap = -0.1;
  EXPECT_EQ(status(iptm_input(), d), ImpactStatus::InvalidInput);
  d = def;
  d.energy_share_1 = 1.5;
  EXPECT_EQ(status(iptm_input(), d), ImpactStatus::InvalidInput);
  d = def;
  d.friction_cap = std::nan("");
  EXPECT_EQ(status(iptm_input(), d), ImpactStatus::NonFiniteInput);
}

// A given ratio of the wrong sign (pushing along the slip) creates energy: refused.
TEST(Impulse, RefusesEnergyGain) {
  ImpactInput in = iptm_input();
  in.state_1.v_W_mps = Vec2(10, 0);  // the Chevy moving forward: the Buick slides along it at P
  ImpactSpec def = full_def();
  def.model = ImpactModel::GivenRatio;
  def.impulse_ratio = 0.9;  // P_t along +t = +X, the direction body 1 already slides
  const ImpactResult r = solve_impact(in, def);
  EXPECT_EQ(r.status, ImpactStatus::EnergyGain);
  EXPECT_TRUE(all_finite(r));
  def.impulse_ratio = -0.9;  // against the slip: fine
  EXPECT_EQ(solve_impact(in, def).status, ImpactStatus::Ok);
}

// Overflowing magnitudes give a status, not inf.
TEST(Impulse, NoInfFromHugeInputs) {
  ImpactInput in = iptm_input();
  in.state_2.v_W_mps *= 1e300;
  const ImpactResult r = solve_impact(in, full_def());
  EXPECT_NE(r.status, ImpactStatus::Ok);
  EXPECT_TRUE(all_finite(r));
}

TEST(Impulse, OneSolveAllocatesNothing) {
  const ImpactInput in = iptm_input();
  ImpactSpec def = full_def();
  for (const ImpactModel model : kModels) {
    def.model = model;
    def.impulse_ratio = 0.1;
    const long before = test::allocations();
    const ImpactResult r = solve_impact(in, def);
    const long after = test::allocations();
    EXPECT_EQ(after - before, 0) << model_name(model);
    EXPECT_EQ(r.status, ImpactStatus::Ok);
  }
}

TEST(Impulse, StatusNames) {
  EXPECT_STREQ(status_name(ImpactStatus::Ok), "ok");
  EXPECT_STREQ(status_name(ImpactStatus::NotClosing), "not closing");
  EXPECT_STREQ(status_name(ImpactStatus::EnergyGain), "energy gain");
}

}  // namespace sim_impulse_refusal_test
}  // namespace crashfit::sim

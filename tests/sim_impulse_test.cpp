// Physics checks of the planar impulse-momentum impact (sim/impulse.h): conservation laws,
// restitution, friction limits, energy, symmetries and the fixed-obstacle limit over random
// configurations (tests/support/impulse_cases.h). The round trip through the paper's EDR correction
// and the IPTM 2018 test 3 are in sim_impulse_edr_test.cpp, the refusals in
// sim_impulse_refusal_test.cpp. Every tolerance has the worst value measured over the test's
// configurations beside it.
#include "sim/impulse.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "tests/support/defaults.h"
#include "tests/support/impulse_cases.h"

namespace crashfit::sim {
namespace sim_impulse_test {

using namespace impulse_cases;

Vec2 mirror(const Vec2& v) { return Vec2(v.x(), -v.y()); }

// For kTrials random closing cases of each model: each is solved and must give finite numbers, and
// check(model, case, result) looks at the solved ones (status Ok).
template <class Check>
void for_each_solved(std::mt19937_64& rng, Check check) {
  for (const ImpactModel model : kModels) {
    for (int i = 0; i < kTrials; ++i) {
      Case c = random_case(rng, model);
      make_closing(c);
      const ImpactResult r = solve_impact(c.in, c.def);
      ASSERT_TRUE(all_finite(r));
      if (r.status != ImpactStatus::Ok) continue;
      check(model, c, r);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

// For 5000 random closing cases of each model, the case and its twin (transform(case)) are solved;
// they must end with the same status, and compare(a, b) checks the two results when both are Ok.
template <class Transform, class Compare>
void compare_twins(std::mt19937_64& rng, Transform transform, Compare compare) {
  for (const ImpactModel model : kModels) {
    for (int i = 0; i < 5000; ++i) {
      Case c = random_case(rng, model);
      make_closing(c);
      const ImpactResult a = solve_impact(c.in, c.def);
      const Case twin = transform(c);
      const ImpactResult b = solve_impact(twin.in, twin.def);
      ASSERT_EQ(a.status, b.status);
      if (a.status != ImpactStatus::Ok) continue;
      compare(a, b);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

// Every default of ImpactSpec is its in-class value and what impact_defaults() returns; the
// evidence of the case (restitution, impulse ratio) is unset.
TEST(ImpactDefaults, InClassValuesAreTheDocumentedDefaults) {
  using test::expect_default;
  const ImpactSpec in_class{}, fn = impact_defaults();
  expect_default(in_class.model, fn.model, ImpactModel::FullImpact, "model");
  expect_default(in_class.restitution, fn.restitution, kUnset, "restitution");
  expect_default(in_class.impulse_ratio, fn.impulse_ratio, kUnset, "impulse_ratio");
  expect_default(in_class.friction_cap, fn.friction_cap, std::numeric_limits<double>::infinity(), "friction_cap");
  expect_default(in_class.energy_share_1, fn.energy_share_1, 0.5, "energy_share_1");
  expect_default(in_class.singular_K_rcond, fn.singular_K_rcond, 1e-12, "singular_K_rcond");
}

// Linear momentum and angular momentum about an arbitrary fixed point are conserved by every model
// (the impulse pair is equal, opposite and applied at one point).
TEST(Impulse, ConservesMomentum) {
  std::mt19937_64 rng(20240601);
  Worst p_err, L_err;
  int solved = 0;
  for_each_solved(rng, [&](ImpactModel, const Case& c, const ImpactResult& r) {
    ++solved;
    const Vec2 O(uniform(rng, -50, 50), uniform(rng, -50, 50));
    const Momenta before = momenta(c.in, O, c.in.state_1.v_W_mps, c.in.state_1.yaw_rate_radps,
                                   c.in.state_2.v_W_mps, c.in.state_2.yaw_rate_radps);
    const Momenta after = momenta(c.in, O, r.body_1.v_W_post_mps, r.body_1.yaw_rate_post_radps,
                                  r.body_2.v_W_post_mps, r.body_2.yaw_rate_post_radps);
    const double p_scale = std::max(before.p_scale, after.p_scale);
    const double L_scale = std::max(before.L_scale, after.L_scale);
    p_err.see((after.p - before.p).norm() / p_scale);
    L_err.see(std::abs(after.L - before.L) / L_scale);
  });
  record("linear momentum, relative", p_err.value, 1e-12);
  record("angular momentum about O, relative", L_err.value, 1e-12);
  EXPECT_GT(solved, kTrials);
  EXPECT_LT(p_err.value, 1e-12);  // measured 3.7e-16
  EXPECT_LT(L_err.value, 1e-12);  // measured 5.9e-16
}

// Restitution is met on the normal (models 1a, 1b) or as a vector (isotropic model: eq. 98 in
// every direction); the tangential impulse stays within the friction cap; an uncapped full impact
// leaves no tangential relative velocity. The kinetic-energy loss the solver reports equals the
// difference of the kinetic energies before and after.
TEST(Impulse, RestitutionFrictionAndEnergyBookkeeping) {
  std::mt19937_64 rng(77);
  Worst e_err, iso_err, cap_err, slip_err, energy_err;
  for_each_solved(rng, [&](ImpactModel model, const Case& c, const ImpactResult& r) {
    const double e = c.def.restitution;
    const double speed = r.v_rel_closing_W_mps.norm();
    ASSERT_LT(r.closing_n_mps, 0.0);
    ASSERT_GT(r.impulse_n_ns, 0.0);
    if (model == ImpactModel::Isotropic) {
      iso_err.see((r.v_rel_separation_W_mps + e * r.v_rel_closing_W_mps).norm() / speed);
    } else {
      e_err.see(std::abs(r.separation_n_mps + e * r.closing_n_mps) / speed);
      cap_err.see(std::max(0.0, std::abs(r.impulse_t_ns) - c.def.friction_cap * r.impulse_n_ns) / r.impulse_n_ns);
      EXPECT_EQ(r.sliding, std::abs(r.impulse_ratio) >= c.def.friction_cap * (1 - 1e-12));
      if (model == ImpactModel::FullImpact && !r.sliding) {
        slip_err.see(std::abs(r.separation_t_mps) / speed);
        ASSERT_TRUE(r.critical_ratio.has_value());
        EXPECT_DOUBLE_EQ(*r.critical_ratio, r.impulse_ratio);
      }
    }
    const double T0 = kinetic_energy(c.in, c.in.state_1.v_W_mps, c.in.state_1.yaw_rate_radps,
                                     c.in.state_2.v_W_mps, c.in.state_2.yaw_rate_radps);
    const double T1 = kinetic_energy(c.in, r.body_1.v_W_post_mps, r.body_1.yaw_rate_post_radps,
                                     r.body_2.v_W_post_mps, r.body_2.yaw_rate_post_radps);
    energy_err.see(std::abs((T0 - T1) - r.energy_lost_J) / T0);
    EXPECT_GE(r.energy_lost_J, -1e-9 * std::abs(r.impulse_W_ns.dot(r.v_rel_closing_W_mps)));
  });
  record("normal restitution n.v_f + e n.v_i, rel.", e_err.value, 1e-12);
  record("vector restitution |v_f + e v_i|, rel.", iso_err.value, 1e-12);
  record("friction cap excess (|P_t| - mu P_n)/P_n", cap_err.value, 1e-12);
  record("full impact tangential separation, rel.", slip_err.value, 1e-12);
  record("energy loss vs KE difference, rel. to T", energy_err.value, 1e-12);
  EXPECT_LT(e_err.value, 1e-12);       // measured 1.3e-14
  EXPECT_LT(iso_err.value, 1e-12);     // measured 2.6e-14
  EXPECT_LT(cap_err.value, 1e-12);     // measured 4.5e-16 (P_t = μ_cap·P_n by construction)
  EXPECT_LT(slip_err.value, 1e-12);    // measured 2.4e-14
  EXPECT_LT(energy_err.value, 1e-12);  // measured 1.8e-14
}

// Kinetic energy. The isotropic model loses ½(1−ε²)·v_iᵀK⁻¹v_i >= 0, always. Newton's (kinematic)
// restitution on the normal alone does not guarantee that: the full impact loses
// ½·v_iᵀK⁻¹v_i − ½·e²·(v_i·n)²·nᵀK⁻¹n, which is negative when e² > 1 − K_nt²/(K_nn·K_tt) and the
// tangential approach speed is near the value that minimises v_iᵀK⁻¹v_i (an eccentric impact with
// strong normal–tangential coupling; cf. Stronge, "Impact Mechanics", on kinematic restitution).
// The solver refuses such cases with EnergyGain; here the closed forms are checked and the share
// of refused random cases is recorded.
TEST(Impulse, EnergyNeverGainedAndGainsAreRefused) {
  std::mt19937_64 rng(4242);
  Worst iso_err, full_err;
  int refused[3] = {0, 0, 0}, ok[3] = {0, 0, 0};
  int refused_e0 = 0, capped_e0 = 0, refused_capped_e0 = 0, refused_low_e[3] = {0, 0, 0}, low_e[3] = {0, 0, 0}, full_gain_cases = 0;
  for (int mi = 0; mi < 3; ++mi) {
    const ImpactModel model = kModels[mi];
    for (int i = 0; i < kTrials; ++i) {
      Case c = random_case(rng, model);
      if (i % 4 == 0) c.def.restitution = 0.0;
      if (model == ImpactModel::FullImpact && i % 2 == 1) c.def.friction_cap = std::numeric_limits<double>::infinity();
      make_closing(c);
      const ImpactResult r = solve_impact(c.in, c.def);
      ASSERT_TRUE(all_finite(r));
      const bool gain = r.status == ImpactStatus::EnergyGain;
      refused[mi] += gain;
      ok[mi] += r.status == ImpactStatus::Ok;
      if (c.def.restitution > 0.0 && c.def.restitution <= 0.3) {
        ++low_e[mi];
        refused_low_e[mi] += gain;
      }
      if (r.status != ImpactStatus::Ok && !gain) continue;
      const bool uncapped = !std::isfinite(c.def.friction_cap);
      if (model == ImpactModel::FullImpact && uncapped && c.def.restitution == 0.0) refused_e0 += gain;
      if (model == ImpactModel::FullImpact && !uncapped && c.def.restitution == 0.0) {
        ++capped_e0;
        refused_capped_e0 += gain;
      }

      // Closed forms, from an independent K.
      const Vec2 r1 = c.in.contact.p_W_m - c.in.state_1.r_W_m, r2 = c.in.contact.p_W_m - c.in.state_2.r_W_m;
      const double m1 = c.in.body_1.mass_kg, I1 = c.in.body_1.yaw_inertia_kgm2;
      const double m2 = c.in.body_2.mass_kg, I2 = c.in.body_2.yaw_inertia_kgm2;
      Mat2 K = (1 / m1 + 1 / m2) * Mat2::Identity();
      for (const auto& [r_, I_] : {std::pair{r1, I1}, std::pair{r2, I2}}) {
        Mat2 A;
        A << r_.y() * r_.y(), -r_.x() * r_.y(), -r_.x() * r_.y(), r_.x() * r_.x();
        K += A / I_;
      }
      const Mat2 Ki = K.inverse();
      const Vec2& vi = r.v_rel_closing_W_mps;
      const Vec2& n = c.in.contact.n_W;
      const double e = c.def.restitution;
      const double plastic_loss = 0.5 * vi.dot(Ki * vi);  // the perfectly plastic loss, the largest
      if (model == ImpactModel::Isotropic) {
        ASSERT_EQ(r.status, ImpactStatus::Ok);
        iso_err.see(std::abs(r.energy_lost_J - (1 - e * e) * plastic_loss) / plastic_loss);
      }
      if (model == ImpactModel::FullImpact && uncapped) {
        const double vn = vi.dot(n);
        const double expected = plastic_loss - 0.5 * e * e * vn * vn * n.dot(Ki * n);
        if (gain) {
          ++full_gain_cases;
          EXPECT_LT(expected, 1e-9 * plastic_loss);  // refused only when the closed form is a gain
        } else {
          full_err.see(std::abs(r.energy_lost_J - expected) / plastic_loss);
          EXPECT_GE(expected, -1e-9 * plastic_loss);
        }
        // The coupling condition e² > 1 − K_nt²/(K_nn·K_tt) is necessary for a gain.
        const Vec2 t(-n.y(), n.x());
        const double rho_sq = std::pow(t.dot(K * n), 2) / (n.dot(K * n) * t.dot(K * t));
        if (gain) {
          EXPECT_GT(e * e, 1 - rho_sq - 1e-12);
        }
      }
    }
  }
  for (int mi = 0; mi < 3; ++mi) {
    const std::string key = std::string("energy-gain refusals, ") + model_name(kModels[mi]);
    record(key.c_str(), double(refused[mi]) / kTrials, 1.0);
    std::printf("    (%d of %d refused, %d ok; with 0 < e <= 0.3: %d of %d refused)\n", refused[mi], kTrials, ok[mi],
                refused_low_e[mi], low_e[mi]);
  }
  std::printf("    (uncapped full impact: %d gains, all with a negative closed form)\n", full_gain_cases);
  std::printf("    (sliding-capable full impact with e = 0: %d of %d refused)\n", refused_capped_e0, capped_e0);
  record("isotropic loss vs ½(1-e²)vKv, rel.", iso_err.value, 1e-12);
  record("full-impact loss vs closed form, rel.", full_err.value, 1e-12);
  EXPECT_EQ(refused[2], 0);     // the isotropic model can never gain energy
  EXPECT_EQ(refused_e0, 0);          // with e = 0 the full impact is the perfectly plastic one
  EXPECT_EQ(refused_capped_e0, 0);   // measured 0 of 5000 (sliding cases included)
  EXPECT_LT(iso_err.value, 1e-12);   // measured 2.1e-14
  EXPECT_LT(full_err.value, 1e-12);  // measured 2.1e-14
}

// With e = 0 and the given ratio between 0 and the critical ratio μ0 (the tangential impulse
// removes part of the slip the full impact removes entirely) no energy is gained. This is checked
// empirically here (16741 cases, none gained), not proved.
TEST(Impulse, GivenRatioWithinCriticalLosesEnergy) {
  std::mt19937_64 rng(99);
  int checked = 0;
  for (int i = 0; i < kTrials; ++i) {
    Case c = random_case(rng, ImpactModel::FullImpact);
    c.def.restitution = 0.0;
    c.def.friction_cap = std::numeric_limits<double>::infinity();
    make_closing(c);
    const ImpactResult full = solve_impact(c.in, c.def);
    if (full.status != ImpactStatus::Ok || !full.critical_ratio) continue;
    c.def.model = ImpactModel::GivenRatio;
    c.def.impulse_ratio = uniform(rng, 0, 1) * *full.critical_ratio;
    const ImpactResult r = solve_impact(c.in, c.def);
    ASSERT_TRUE(all_finite(r));
    if (r.status == ImpactStatus::TensileImpulse) continue;
    ASSERT_EQ(r.status, ImpactStatus::Ok) << status_name(r.status);
    EXPECT_GE(r.energy_lost_J, 0.0);
    ++checked;
  }
  RecordProperty("cases_checked", checked);
  std::printf("  given ratio in [0, mu0], e = 0: %d cases, none gained energy\n", checked);
  EXPECT_GT(checked, kTrials / 2);
}

// A head-on central impact along X reduces to the one-dimensional Newton result
// Δv_1 = (1+e)·m_2/(m_1+m_2)·v_c for every model, with no rotation.
TEST(Impulse, CentralImpactIsNewtonsOneDimensionalResult) {
  for (const ImpactModel model : kModels) {
    ImpactInput in;
    in.body_1 = {BodyType::Vehicle, 1500.0, 2500.0};
    in.body_2 = {BodyType::Vehicle, 2200.0, 4100.0};
    in.state_1 = {Vec2(0, 0), 0.0, Vec2(20, 0), 0.0};
    in.state_2 = {Vec2(4.5, 0), kPi, Vec2(-10, 0), 0.0};
    in.contact = {Vec2(2.2, 0), Vec2(-1, 0)};
    ImpactSpec def = impact_defaults();
    def.model = model;
    def.restitution = 0.2;
    def.impulse_ratio = 0.0;
    const ImpactResult r = solve_impact(in, def);
    ASSERT_EQ(r.status, ImpactStatus::Ok) << model_name(model);
    const double expected = -(1.2) * 2200.0 / 3700.0 * 30.0;
    EXPECT_NEAR(r.body_1.dv_W_mps.x(), expected, 1e-12);
    EXPECT_NEAR(r.body_1.dv_W_mps.y(), 0.0, 1e-12);
    EXPECT_NEAR(r.body_1.dyaw_rate_radps, 0.0, 1e-12);
    // Body 2 faces −X, so the +X push on it is along its −x: it is struck from the front.
    EXPECT_NEAR(r.body_2.dv_B_mps.x(), -1.2 * 1500.0 / 3700.0 * 30.0, 1e-12);
    EXPECT_NEAR(r.energy_lost_J, 0.5 * (1 - 0.04) * 1500.0 * 2200.0 / 3700.0 * 900.0, 1e-6);
    EXPECT_EQ(r.body_1.pdof_clock, 12);  // the force on body 1 comes from straight ahead
    EXPECT_EQ(r.body_2.pdof_clock, 12);
  }
}

// Relabelling the bodies (and turning n round, the share of the energy with them) describes the
// same collision: every physical output is the same, attached to the other label.
TEST(Impulse, SwappingTheBodiesGivesTheSamePhysics) {
  std::mt19937_64 rng(5);
  Worst err;
  const auto swapped = [](const Case& c) {
    Case s = c;
    std::swap(s.in.body_1, s.in.body_2);
    std::swap(s.in.state_1, s.in.state_2);
    s.in.contact.n_W = -c.in.contact.n_W;
    s.def.energy_share_1 = 1 - c.def.energy_share_1;
    return s;
  };
  compare_twins(rng, swapped, [&](const ImpactResult& a, const ImpactResult& b) {
    const double P = a.impulse_W_ns.norm();
    const double work = std::abs(a.impulse_W_ns.dot(a.v_rel_closing_W_mps));  // energy scale
    err.see((a.impulse_W_ns + b.impulse_W_ns).norm() / P);
    err.see(std::abs(a.impulse_n_ns - b.impulse_n_ns) / P);
    err.see(std::abs(a.impulse_t_ns - b.impulse_t_ns) / P);
    EXPECT_EQ(a.sliding, b.sliding);
    EXPECT_EQ(a.critical_ratio.has_value(), b.critical_ratio.has_value());
    const BodyImpact* pairs[2][2] = {{&a.body_1, &b.body_2}, {&a.body_2, &b.body_1}};
    for (auto& [x, y] : pairs) {
      const double dv = std::max(x->dv_W_mps.norm(), 1e-300);
      err.see((x->dv_W_mps - y->dv_W_mps).norm() / dv);
      err.see((x->dv_B_mps - y->dv_B_mps).norm() / dv);
      err.see(std::abs(x->dyaw_rate_radps - y->dyaw_rate_radps) / (std::abs(x->dyaw_rate_radps) + dv / 3.0));
      err.see(std::abs(std::remainder(x->pdof_rad - y->pdof_rad, 2 * kPi)));
      err.see(std::abs(x->energy_J - y->energy_J) / work);
    }
    err.see(std::abs(a.energy_lost_J - b.energy_lost_J) / work);
  });
  record("swap: worst relative difference", err.value, 1e-10);
  EXPECT_LT(err.value, 1e-10);  // measured 1.7e-14
}

// Mirroring the plane (y → −y for every vector, every angle and yaw rate negated) mirrors the
// result: Δv mirrored in W and in B, Δω and PDOF negated, P_t and μ negated (t = n turned +90°
// becomes −t), energies unchanged.
TEST(Impulse, MirroringMirrorsTheResult) {
  std::mt19937_64 rng(6);
  Worst err;
  const auto mirrored = [](const Case& c) {
    Case m = c;
    for (auto* s : {&m.in.state_1, &m.in.state_2}) {
      s->r_W_m = mirror(s->r_W_m);
      s->v_W_mps = mirror(s->v_W_mps);
      s->heading_rad = -s->heading_rad;
      s->yaw_rate_radps = -s->yaw_rate_radps;
    }
    m.in.contact.p_W_m = mirror(c.in.contact.p_W_m);
    m.in.contact.n_W = mirror(c.in.contact.n_W);
    m.def.impulse_ratio = -c.def.impulse_ratio;
    return m;
  };
  compare_twins(rng, mirrored, [&](const ImpactResult& a, const ImpactResult& b) {
    const double P = a.impulse_W_ns.norm();
    const double work = std::abs(a.impulse_W_ns.dot(a.v_rel_closing_W_mps));  // energy scale
    err.see((mirror(a.impulse_W_ns) - b.impulse_W_ns).norm() / P);
    err.see(std::abs(a.impulse_t_ns + b.impulse_t_ns) / P);
    err.see(std::abs(a.impulse_ratio + b.impulse_ratio));
    ASSERT_EQ(a.critical_ratio.has_value(), b.critical_ratio.has_value());
    if (a.critical_ratio) err.see(std::abs(*a.critical_ratio + *b.critical_ratio) / (1 + std::abs(*a.critical_ratio)));
    EXPECT_EQ(a.sliding, b.sliding);
    for (auto [x, y] : {std::pair{&a.body_1, &b.body_1}, std::pair{&a.body_2, &b.body_2}}) {
      const double dv = x->dv_W_mps.norm();
      err.see((mirror(x->dv_W_mps) - y->dv_W_mps).norm() / dv);
      err.see((mirror(x->dv_B_mps) - y->dv_B_mps).norm() / dv);
      err.see(std::abs(x->dyaw_rate_radps + y->dyaw_rate_radps) / (std::abs(x->dyaw_rate_radps) + dv / 3.0));
      err.see(std::abs(std::remainder(x->pdof_rad + y->pdof_rad, 2 * kPi)));
      err.see(std::abs(x->ees_mps - y->ees_mps) / (x->ees_mps + dv));
    }
    err.see(std::abs(a.energy_lost_J - b.energy_lost_J) / work);
  });
  record("mirror: worst relative difference", err.value, 1e-10);
  EXPECT_LT(err.value, 1e-10);  // measured 0 (the computation mirrors exactly)
}

// A fixed obstacle is the limit m2, I2 → ∞: compare with a body 2 of 1e9 kg (k2 = 2 m) at rest.
// The difference is first order in δ = (m1/m2)·(1 + |r2|²/k2²), at most ~3e-3 here.
TEST(Impulse, FixedObstacleIsTheInfiniteMassLimit) {
  std::mt19937_64 rng(8);
  Worst err, worst_delta;
  for (const ImpactModel model : kModels) {
    for (int i = 0; i < 5000; ++i) {
      Case c = random_case(rng, model);
      c.in.state_2.v_W_mps = Vec2::Zero();
      c.in.state_2.yaw_rate_radps = 0.0;
      make_closing(c);
      Case heavy = c;
      heavy.in.body_2.mass_kg = 1e9;
      heavy.in.body_2.yaw_inertia_kgm2 = 1e9 * 2.0 * 2.0;
      Case fixed = c;
      fixed.in.body_2 = {BodyType::FixedObstacle, kUnset, kUnset};
      const ImpactResult a = solve_impact(heavy.in, heavy.def);
      const ImpactResult b = solve_impact(fixed.in, fixed.def);
      ASSERT_TRUE(all_finite(b));
      if (a.status != ImpactStatus::Ok || b.status != ImpactStatus::Ok) {
        EXPECT_EQ(a.status, b.status);
        continue;
      }
      // K of the heavy body differs from the fixed one by 1/m2 + |r2|²/I2, which relative to the
      // smallest eigenvalue of body 1's part (>= 1/m1) is δ = (m1/m2)·(1 + |r2|²/k2²).
      const double r2_sq = (c.in.contact.p_W_m - c.in.state_2.r_W_m).squaredNorm();
      const double delta = c.in.body_1.mass_kg / heavy.in.body_2.mass_kg * (1 + r2_sq / 4.0);
      const double dv = a.body_1.dv_W_mps.norm();
      const double work = std::abs(a.impulse_W_ns.dot(a.v_rel_closing_W_mps));
      err.see((a.body_1.dv_W_mps - b.body_1.dv_W_mps).norm() / dv / delta);
      err.see(std::abs(a.body_1.dyaw_rate_radps - b.body_1.dyaw_rate_radps) /
              (std::abs(a.body_1.dyaw_rate_radps) + dv / 3.0) / delta);
      err.see((a.impulse_W_ns - b.impulse_W_ns).norm() / a.impulse_W_ns.norm() / delta);
      err.see(std::abs(a.energy_lost_J - b.energy_lost_J) / work / delta);
      worst_delta.see(delta);
      EXPECT_EQ(b.body_2.dv_W_mps, Vec2::Zero());
      EXPECT_EQ(b.body_2.dyaw_rate_radps, 0.0);
      EXPECT_EQ(b.body_2.ees_mps, 0.0);
      EXPECT_DOUBLE_EQ(b.body_1.energy_J, b.energy_lost_J);
    }
  }
  record("fixed obstacle vs 1e9 kg: largest delta", worst_delta.value, 1.0);
  record("fixed obstacle vs 1e9 kg: worst rel. / delta", err.value, 10.0);
  EXPECT_LT(err.value, 10.0);  // measured 2.6 (largest δ 2.0e-3)

}

// The EES split: E_1 + E_2 = loss, E_1 = share·loss, EES_k = sqrt(2·E_k/m_k).
TEST(Impulse, EnergySplitAndEes) {
  std::mt19937_64 rng(10);
  for (int i = 0; i < 2000; ++i) {
    Case c = random_case(rng, ImpactModel::Isotropic);
    make_closing(c);
    const ImpactResult r = solve_impact(c.in, c.def);
    if (r.status == ImpactStatus::TensileImpulse) continue;
    ASSERT_EQ(r.status, ImpactStatus::Ok);
    EXPECT_NEAR(r.body_1.energy_J + r.body_2.energy_J, r.energy_lost_J, 1e-12 * r.energy_lost_J);
    EXPECT_NEAR(r.body_1.energy_J, c.def.energy_share_1 * r.energy_lost_J, 1e-12 * r.energy_lost_J);
    EXPECT_NEAR(r.body_1.ees_mps, std::sqrt(2 * r.body_1.energy_J / c.in.body_1.mass_kg), 1e-12);
    EXPECT_NEAR(r.body_2.ees_mps, std::sqrt(2 * r.body_2.energy_J / c.in.body_2.mass_kg), 1e-12);
  }
}

}  // namespace sim_impulse_test
}  // namespace crashfit::sim

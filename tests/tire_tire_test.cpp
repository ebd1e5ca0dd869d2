// Physics checks of the tire-road force models (tire/tire.h): the invariants every force must keep
// (friction circle, no energy input, zero without load or friction, mirror and reversing
// symmetry, continuity in the patch velocity), the closed forms of each model far from zero slip
// speed (locked wheel, linear law and its saturation, braking, rolling resistance, the brush
// model's cubic and its combined-slip solution against an independent reference), and the
// regularisation near rest. Every tolerance has the worst value measured beside it.
#include "tire/tire.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>
#include <vector>

#include "tests/support/allocation_counter.h"
#include "tests/support/conversions.h"


namespace crashfit::tire {
namespace tire_tire_test {

using crashfit::test::kPi, crashfit::test::kDeg;
constexpr double kFz = 4000.0;  // N, a passenger-car corner
constexpr double kMu = 0.75;    // dry asphalt skid friction (models.md)

void measured(const char* name, double value, double tolerance) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3g (tolerance %.3g)", value, tolerance);
  ::testing::Test::RecordProperty(name, buf);
  std::printf("[ measured ] %-52s %s\n", name, buf);
}

TireInput input(double vx, double vy, double fz = kFz, double mu = kMu) {
  TireInput in;
  in.v_patch_T_mps = Vec2(vx, vy);
  in.normal_load_N = fz;
  in.mu = mu;
  return in;
}

WheelParams wheel(WheelMode mode, double brake = 0.0, double extra_drag = 0.0) {
  WheelParams w;
  w.mode = mode;
  w.brake_fraction = brake;
  w.extra_drag = extra_drag;
  return w;
}

TireDef def_of(TireModel model) {
  TireDef d = tire_defaults();
  d.model = model;
  return d;
}

constexpr std::array<TireModel, 2> kModels = {TireModel::LinearSaturating, TireModel::Brush};
const char* name_of(TireModel m) { return m == TireModel::Brush ? "Brush" : "LinearSaturating"; }

// ---------------------------------------------------------------------------------------------
// Defaults and helpers

TEST(TireDefaults, DocumentedValuesAndInClassInitialisersAgree) {
  const TireDef d = tire_defaults();
  const TireDef e{};
  EXPECT_EQ(d.model, TireModel::LinearSaturating);
  EXPECT_DOUBLE_EQ(d.alpha_max_rad, 10 * kDeg);
  EXPECT_DOUBLE_EQ(d.cornering_stiffness_per_load, 9.0);
  EXPECT_DOUBLE_EQ(d.rolling_resistance, 0.01);
  EXPECT_DOUBLE_EQ(d.slip_speed_scale_mps, 0.01);
  EXPECT_EQ(e.model, d.model);
  EXPECT_EQ(e.alpha_max_rad, d.alpha_max_rad);
  EXPECT_EQ(e.cornering_stiffness_per_load, d.cornering_stiffness_per_load);
  EXPECT_EQ(e.rolling_resistance, d.rolling_resistance);
  EXPECT_EQ(e.slip_speed_scale_mps, d.slip_speed_scale_mps);
}

// g(s) = s/sqrt(s² + ε²): 1 − g ≈ ε²/(2s²) for s >> ε, g ≈ s/ε for s << ε.
TEST(TireRegularisation, FactorLimits) {
  const double eps = 0.01;
  EXPECT_EQ(regularisation_factor(0.0, eps), 0.0);
  EXPECT_EQ(regularisation_factor(0.0, 0.0), 0.0);
  EXPECT_EQ(regularisation_factor(3.0, 0.0), 1.0);
  const double deficit_1 = 1.0 - regularisation_factor(1.0, eps);
  EXPECT_NEAR(deficit_1 / (eps * eps / 2), 1.0, 1e-4);                      // measured 1 − 7.5e-5
  EXPECT_LT(1.0 - regularisation_factor(10.0, eps), 5.1e-7);                // measured 5.0e-7
  EXPECT_NEAR(regularisation_factor(1e-6, eps) / (1e-6 / eps), 1.0, 1e-8);  // measured 1 − 5e-9
  double last = 0.0;
  for (double s = 1e-6; s < 100; s *= 1.1) {  // increasing, below 1
    const double g = regularisation_factor(s, eps);
    EXPECT_GT(g, last);
    EXPECT_LT(g, 1.0);
    last = g;
  }
}

TEST(TireSlipAngle, DefinitionAndReversing) {
  EXPECT_EQ(slip_angle_rad(Vec2(0, 0)), 0.0);
  EXPECT_NEAR(slip_angle_rad(Vec2(10, 1)), std::atan(0.1), 1e-15);
  EXPECT_NEAR(slip_angle_rad(Vec2(-10, 1)), std::atan(0.1), 1e-15);  // reversing: same α
  EXPECT_NEAR(slip_angle_rad(Vec2(10, -1)), -std::atan(0.1), 1e-15);
  EXPECT_NEAR(slip_angle_rad(Vec2(0, 2)), kPi / 2, 1e-15);
  EXPECT_NEAR(slip_angle_rad(Vec2(0, -2)), -kPi / 2, 1e-15);
}

// The wheel frame is the vehicle frame turned by the steer angle from x towards y (about z down).
TEST(TireFrames, SteerRotationAndRoundTrip) {
  const Vec2 t = body_to_wheel(Vec2(1, 0), kPi / 2);  // wheel steered 90° right, car moving ahead
  EXPECT_NEAR(t.x(), 0.0, 1e-15);
  EXPECT_NEAR(t.y(), -1.0, 1e-15);                      // the patch moves to the wheel's left
  const Vec2 b = wheel_to_body(Vec2(1, 0), 30 * kDeg);  // the wheel's x in B
  EXPECT_NEAR(b.x(), std::cos(30 * kDeg), 1e-15);
  EXPECT_NEAR(b.y(), std::sin(30 * kDeg), 1e-15);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-5, 5);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 a(u(rng), u(rng));
    const double d = u(rng);
    worst = std::max(worst, (wheel_to_body(body_to_wheel(a, d), d) - a).norm() / a.norm());
    EXPECT_NEAR(body_to_wheel(a, d).norm(), a.norm(), 1e-14 * a.norm());
  }
  EXPECT_LT(worst, 1e-15);
  measured("frames: round-trip relative error", worst, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Invariants over random inputs, both models, every wheel mode.

struct Sample {
  TireDef def;
  WheelParams w;
  TireInput in;
};

// Log-uniform speeds from 1e-6 to 50 m/s in any direction (a tenth exactly along an axis), loads
// and friction from 0, parameters spread around the defaults (including ε = 0).
Sample random_sample(std::mt19937_64& rng, TireModel model) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Sample s;
  s.def = def_of(model);
  s.def.alpha_max_rad = (2 + 28 * u01(rng)) * kDeg;
  s.def.cornering_stiffness_per_load = 3 + 17 * u01(rng);
  s.def.rolling_resistance = 0.02 * u01(rng);
  s.def.slip_speed_scale_mps = u01(rng) < 0.1 ? 0.0 : 0.05 * u01(rng);
  const double pick = u01(rng);
  s.w = wheel(pick < 0.3   ? WheelMode::FreeRolling
              : pick < 0.7 ? WheelMode::Braked
              : pick < 0.9 ? WheelMode::Locked
                           : WheelMode::Gone,
              u01(rng) < 0.1 ? 1.0 : u01(rng), u01(rng) < 0.5 ? 0.0 : 0.3 * u01(rng));
  const double speed = std::pow(10.0, -6 + std::log10(50e6) * u01(rng));
  double phi = 2 * kPi * u01(rng);
  if (u01(rng) < 0.1) phi = (kPi / 2) * std::floor(4 * u01(rng));
  s.in = input(speed * std::cos(phi), speed * std::sin(phi), u01(rng) < 0.05 ? 0.0 : 1e4 * u01(rng),
               u01(rng) < 0.05 ? 0.0 : 1.2 * u01(rng));
  if (u01(rng) < 0.05) s.in.v_patch_T_mps = Vec2::Zero();
  return s;
}

TEST(TireInvariants, FrictionCircleNoEnergyInputSymmetryOverRandomInputs) {
  constexpr int kTrials = 200000;
  for (TireModel model : kModels) {
    std::mt19937_64 rng(20240611);
    double worst_circle = 0, worst_power = -1, worst_mirror = 0, worst_reverse = 0;
    int sliding = 0;
    for (int i = 0; i < kTrials; ++i) {
      const Sample s = random_sample(rng, model);
      const Vec2 v = s.in.v_patch_T_mps;
      const double mu_fz = s.in.mu * s.in.normal_load_N;
      const Vec2 f = tire_force(s.def, s.w, s.in);
      ASSERT_TRUE(f.allFinite()) << name_of(model) << " trial " << i;
      // |F| <= μFz·g(|v|) <= μFz (relative rounding allowance 1e-12).
      const double limit = mu_fz * regularisation_factor(v.norm(), s.def.slip_speed_scale_mps);
      if (limit > 0)
        worst_circle = std::max(worst_circle, f.norm() / limit - 1.0);
      else
        EXPECT_EQ(f.norm(), 0.0);
      ASSERT_LE(f.norm(), limit * (1 + 1e-12)) << name_of(model) << " trial " << i;
      // F·v <= 0, and each component opposes its own velocity component.
      ASSERT_LE(f.x() * v.x(), 0.0) << name_of(model) << " trial " << i;
      ASSERT_LE(f.y() * v.y(), 0.0) << name_of(model) << " trial " << i;
      ASSERT_LE(f.dot(v), 0.0) << name_of(model) << " trial " << i;
      if (mu_fz > 0 && v.norm() > 0) worst_power = std::max(worst_power, f.dot(v) / (mu_fz * v.norm()));
      if (f.norm() >= mu_fz * (1 - 1e-9) && mu_fz > 0) ++sliding;
      // Mirror F(v_x, −v_y) = (F_x, −F_y) and reversing F(−v_x, v_y) = (−F_x, F_y).
      TireInput m = s.in;
      m.v_patch_T_mps.y() = -v.y();
      const Vec2 fm = tire_force(s.def, s.w, m);
      TireInput r = s.in;
      r.v_patch_T_mps.x() = -v.x();
      const Vec2 fr = tire_force(s.def, s.w, r);
      const double scale = std::max(mu_fz, 1e-300);
      worst_mirror = std::max(worst_mirror, (fm - Vec2(f.x(), -f.y())).norm() / scale);
      worst_reverse = std::max(worst_reverse, (fr - Vec2(-f.x(), f.y())).norm() / scale);
      // Zero without load or without friction.
      TireInput z = s.in;
      z.normal_load_N = 0;
      ASSERT_EQ(tire_force(s.def, s.w, z).norm(), 0.0);
      z = s.in;
      z.mu = 0;
      ASSERT_EQ(tire_force(s.def, s.w, z).norm(), 0.0);
    }
    EXPECT_LE(worst_circle, 1e-12);    // measured 4.4e-16 (both models)
    EXPECT_LE(worst_mirror, 0.0);      // measured 0 (exactly symmetric)
    EXPECT_LE(worst_reverse, 0.0);     // measured 0
    EXPECT_LE(worst_power, 0.0);       // measured 0 (reached where F = 0: Gone wheels)
    EXPECT_GT(sliding, kTrials / 20);  // the saturated regime was exercised (measured 6.9 %, 7.1 %)
    std::printf("[ measured ] %s: %d trials, %d at the friction limit\n", name_of(model), kTrials, sliding);
    measured(model == TireModel::Brush ? "Brush: max |F|/(mu Fz g) - 1" : "Linear: max |F|/(mu Fz g) - 1",
             worst_circle, 1e-12);
    measured(model == TireModel::Brush ? "Brush: max mirror / reverse asymmetry"
                                       : "Linear: max mirror / reverse asymmetry",
             std::max(worst_mirror, worst_reverse), 0.0);
    measured(model == TireModel::Brush ? "Brush: max F.v/(mu Fz |v|)" : "Linear: max F.v/(mu Fz |v|)",
             worst_power, 0.0);
  }
}

TEST(TireInvariants, GoneWheelHasNoForce) {
  for (TireModel model : kModels) {
    for (double vx : {-10.0, -0.001, 0.0, 0.001, 10.0}) {
      for (double vy : {-3.0, 0.0, 3.0}) {
        const Vec2 f = tire_force(def_of(model), wheel(WheelMode::Gone), input(vx, vy));
        EXPECT_EQ(f.norm(), 0.0);
      }
    }
  }
}

TEST(TireInvariants, NonFiniteInputGivesNonFiniteForce) {
  const double nan = std::nan("");
  for (TireModel model : kModels) {
    for (WheelMode mode : {WheelMode::FreeRolling, WheelMode::Braked, WheelMode::Locked}) {
      EXPECT_FALSE(tire_force(def_of(model), wheel(mode, 0.5), input(nan, 1.0)).allFinite());
      EXPECT_FALSE(tire_force(def_of(model), wheel(mode, 0.5), input(1.0, 1.0, nan)).allFinite());
      EXPECT_FALSE(tire_force(def_of(model), wheel(mode, 0.5), input(1.0, 1.0, kFz, nan)).allFinite());
    }
  }
}

TEST(TireInvariants, AllocatesNothing) {
  const long before = test::allocations();
  Vec2 sum = Vec2::Zero();
  for (TireModel model : kModels) {
    for (WheelMode mode : {WheelMode::FreeRolling, WheelMode::Braked, WheelMode::Locked, WheelMode::Gone}) {
      sum += tire_force(def_of(model), wheel(mode, 0.4), input(7.0, 2.0));
    }
  }
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_TRUE(sum.allFinite());
}

// ---------------------------------------------------------------------------------------------
// Continuity in v: sweeps across every surface where a branch changes (v_x = 0 while sliding
// sideways, α = 0, α = ±α_max, the brush model's partial/full sliding and lock boundaries, v = 0)
// and random segments. Each step whose force change exceeds 1e-4·μFz is bisected 60 times towards
// its larger half: a jump would keep its size, a continuous force shrinks to rounding.

struct ContinuityStats {
  double worst_jump = 0;   // largest |ΔF|/(μFz) left after refining a step, over all steps
  double worst_slope = 0;  // largest |ΔF|/(μFz·|Δv|) over the raw steps, 1/(m/s)
  long steps = 0;
};

void sweep(const TireDef& def, const WheelParams& w, const Vec2& a, const Vec2& b, int n,
           ContinuityStats& st) {
  const double mu_fz = kMu * kFz;
  auto force = [&](const Vec2& v) {
    TireInput in = input(v.x(), v.y());
    return tire_force(def, w, in);
  };
  Vec2 v0 = a, f0 = force(a);
  for (int i = 1; i <= n; ++i) {
    const Vec2 v1 = a + (b - a) * (double(i) / n);
    const Vec2 f1 = force(v1);
    const double df = (f1 - f0).norm() / mu_fz;
    st.worst_slope = std::max(st.worst_slope, df / (v1 - v0).norm());
    ++st.steps;
    if (df > 1e-4) {
      Vec2 lo = v0, hi = v1, flo = f0, fhi = f1;
      for (int k = 0; k < 60; ++k) {
        const Vec2 mid = 0.5 * (lo + hi);
        const Vec2 fmid = force(mid);
        if ((fmid - flo).norm() >= (fhi - fmid).norm()) {
          hi = mid;
          fhi = fmid;
        } else {
          lo = mid;
          flo = fmid;
        }
      }
      st.worst_jump = std::max(st.worst_jump, (fhi - flo).norm() / mu_fz);
    }
    v0 = v1;
    f0 = f1;
  }
}

TEST(TireContinuity, NoJumpAcrossAnyBranchSurface) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (TireModel model : kModels) {
    ContinuityStats st;
    const TireDef def = def_of(model);
    for (const WheelParams& w :
         {wheel(WheelMode::FreeRolling), wheel(WheelMode::FreeRolling, 0, 0.2), wheel(WheelMode::Braked, 0.3),
          wheel(WheelMode::Braked, 0.9), wheel(WheelMode::Braked, 1.0), wheel(WheelMode::Locked)}) {
      // v_x through 0 while sliding sideways, at several lateral speeds.
      for (double vy : {-2.0, 0.3, 0.02, 0.003}) sweep(def, w, Vec2(-1, vy), Vec2(1, vy), 4000, st);
      // v_y through 0 and ±tan(α_max)·v_x, rolling forwards and backwards.
      for (double vx : {5.0, -5.0, 0.05}) sweep(def, w, Vec2(vx, -3), Vec2(vx, 3), 4000, st);
      // Through v = 0 along several directions.
      for (double phi : {0.0, 0.1, 1.0, kPi / 2, 2.5}) {
        const Vec2 d(std::cos(phi), std::sin(phi));
        sweep(def, w, -0.05 * d, 0.05 * d, 4000, st);
      }
      // Every slip angle at 5 m/s and at 0.02 m/s (a full circle).
      for (double r : {5.0, 0.02}) {
        Vec2 prev(r, 0);
        for (int k = 1; k <= 720; ++k) {
          const Vec2 next(r * std::cos(2 * kPi * k / 720), r * std::sin(2 * kPi * k / 720));
          sweep(def, w, prev, next, 10, st);
          prev = next;
        }
      }
      // Random segments.
      for (int k = 0; k < 100; ++k) {
        const double s1 = std::pow(10.0, 1.5 * u(rng)), s2 = std::pow(10.0, 1.5 * u(rng));
        sweep(def, w, s1 * Vec2(u(rng), u(rng)), s2 * Vec2(u(rng), u(rng)), 500, st);
      }
    }
    EXPECT_LT(st.worst_jump, 1e-9);  // measured 7.6e-16 (linear), 1.2e-15 (brush): rounding
    std::printf("[ measured ] %s: %ld steps\n", name_of(model), st.steps);
    measured(model == TireModel::Brush ? "Brush: largest jump after refinement / (mu Fz)"
                                       : "Linear: largest jump after refinement / (mu Fz)",
             st.worst_jump, 1e-9);
    // The steepest slope met, for the record (measured 533 s/m linear, 829 s/m brush): bounded by
    // the slopes near rest, 1/(α_max·ε) = 573 s/m (linear law) and C_α/(μFz·ε) = 1200 s/m (brush).
    measured(model == TireModel::Brush ? "Brush: steepest |dF/dv|/(mu Fz), s/m"
                                       : "Linear: steepest |dF/dv|/(mu Fz), s/m",
             st.worst_slope, 1e9);
  }
}

// ---------------------------------------------------------------------------------------------
// Regularisation near rest.

TEST(TireRegularisation, ForceVanishesWithSlipSpeed) {
  const double eps = tire_defaults().slip_speed_scale_mps;
  double worst = 0;
  for (TireModel model : kModels) {
    for (WheelMode mode : {WheelMode::FreeRolling, WheelMode::Braked, WheelMode::Locked}) {
      for (double phi : {0.0, 0.3, 1.2, kPi / 2, 2.0, 3.1, -1.0}) {
        for (double s : {1e-3, 1e-5, 1e-8, 1e-12}) {
          const Vec2 f =
              tire_force(def_of(model), wheel(mode, 1.0, 0.3), input(s * std::cos(phi), s * std::sin(phi)));
          // |F| <= μFz·|v|/ε near rest (the demand b·μ + d = 1.06·Fz is capped by the circle μFz·g).
          worst = std::max(worst, f.norm() / (kMu * kFz * s / eps));
        }
      }
    }
  }
  // measured 1 + 2.2e-16 (rounding): a wheel at its limit μFz·g with g = |v|/ε·(1 − ε⁻²|v|²/2 …)
  EXPECT_LE(worst, 1.0 + 1e-12);
  std::printf("[ measured ] max |F| / (mu Fz |v|/eps) for |v| <= 1e-3 m/s: 1 %+.2e\n", worst - 1);
}

// Far from rest the regularised force equals the unregularised model's (ε = 0) to 1 − g.
TEST(TireRegularisation, NegligibleFarFromRest) {
  double worst = 0;
  for (TireModel model : kModels) {
    TireDef exact = def_of(model);
    exact.slip_speed_scale_mps = 0;
    for (WheelMode mode : {WheelMode::FreeRolling, WheelMode::Braked, WheelMode::Locked}) {
      for (double phi : {0.0, 0.05, 0.3, 1.2, 2.0, 3.1, -1.0}) {
        const TireInput in = input(10 * std::cos(phi), 10 * std::sin(phi));
        const Vec2 f = tire_force(def_of(model), wheel(mode, 0.5), in);
        const Vec2 f0 = tire_force(exact, wheel(mode, 0.5), in);
        worst = std::max(worst, (f - f0).norm() / f0.norm());
      }
    }
  }
  // measured 1.43e-6: the longitudinal sign_ε(v_x) at v_x = 3.6 m/s (φ = 1.2) falls short by
  // ε²/(2v_x²) = 3.8e-6, the rest by ε²/(2|v|²) = 5.0e-7.
  EXPECT_LT(worst, 5e-6);
  measured("relative effect of eps = 0.01 m/s at |v| = 10 m/s", worst, 5e-6);
}

// ---------------------------------------------------------------------------------------------
// Locked wheel: F = −μFz·v̂ (times g), for every direction, forwards and reversing.

TEST(TireLocked, SlidesAgainstPatchVelocity) {
  double worst = 0;
  for (TireModel model : kModels) {
    const TireDef def = def_of(model);
    for (int k = 0; k < 360; ++k) {
      const double phi = 2 * kPi * (k + 0.5) / 360;
      for (double s : {0.5, 3.0, 25.0}) {
        const Vec2 v(s * std::cos(phi), s * std::sin(phi));
        const Vec2 f = tire_force(def, wheel(WheelMode::Locked), input(v.x(), v.y()));
        const double g = regularisation_factor(s, def.slip_speed_scale_mps);
        const Vec2 expected = -kMu * kFz * g * v.normalized();
        worst = std::max(worst, (f - expected).norm() / (kMu * kFz));
      }
    }
  }
  EXPECT_LT(worst, 1e-9);  // measured 3.8e-16
  measured("locked: max |F + mu Fz g v_hat| / (mu Fz)", worst, 1e-9);
  // The pitfall of models.md: a reversing locked wheel is pushed forwards (F_x > 0), one rolling
  // forwards is pushed backwards.
  for (TireModel model : kModels) {
    EXPECT_GT(tire_force(def_of(model), wheel(WheelMode::Locked), input(-8, 1)).x(),
              0.99 * kMu * kFz * 8 / std::hypot(8, 1));
    EXPECT_LT(tire_force(def_of(model), wheel(WheelMode::Locked), input(8, 1)).x(),
              -0.99 * kMu * kFz * 8 / std::hypot(8, 1));
  }
}

// ---------------------------------------------------------------------------------------------
// LinearSaturating (Steffan & Moser, SAE 960886).

TEST(TireLinear, LateralForceProportionalToSlipAngleThenSaturated) {
  TireDef def = def_of(TireModel::LinearSaturating);
  const double speed = 20.0;
  const double g = regularisation_factor(speed, def.slip_speed_scale_mps);
  double worst_linear = 0, worst_sat = 0;
  for (double f_r : {0.0, 0.01}) {
    def.rolling_resistance = f_r;
    for (double reverse : {1.0, -1.0}) {
      for (double a_deg : {-9.5, -5.0, -1.0, -0.01, 0.01, 0.5, 2.0, 7.0, 9.0}) {
        const double a = a_deg * kDeg;
        const Vec2 f = tire_force(def, wheel(WheelMode::FreeRolling),
                                  input(reverse * speed * std::cos(a), speed * std::sin(a)));
        worst_linear = std::max(worst_linear, std::abs(f.y() / (-kMu * kFz * g * a / def.alpha_max_rad) - 1));
      }
      for (double a_deg : {10.5, 15.0, 45.0, 89.0, -30.0}) {
        const double a = a_deg * kDeg;
        const Vec2 v(reverse * speed * std::cos(a), speed * std::sin(a));
        const Vec2 f = tire_force(def, wheel(WheelMode::FreeRolling), input(v.x(), v.y()));
        // Beyond α_max: |F_y| = μFz·g, and with rolling resistance the circle scales (F_x, F_y) to μFz.
        const double fx = -f_r * kFz * v.x() / std::hypot(v.x(), def.slip_speed_scale_mps);
        const double fy = -std::copysign(kMu * kFz * g, a);
        const double n = std::hypot(fx, fy);
        const double scale = n > kMu * kFz * g ? kMu * kFz * g / n : 1.0;
        worst_sat = std::max(worst_sat, (f - scale * Vec2(fx, fy)).norm() / (kMu * kFz));
        if (f_r == 0) {
          EXPECT_NEAR(std::abs(f.y()), kMu * kFz * g, 1e-12 * kMu * kFz);
        }
      }
    }
  }
  EXPECT_LT(worst_linear, 1e-12);  // measured 3.3e-16
  EXPECT_LT(worst_sat, 1e-12);     // measured 1.5e-16
  measured("linear: F_y vs -mu Fz g alpha/alpha_max, rel.", worst_linear, 1e-12);
  measured("linear: saturated force vs closed form / (mu Fz)", worst_sat, 1e-12);
  // The lateral law depends on the slip angle only: the same α at 2 and at 30 m/s gives the same
  // force (apart from g).
  const Vec2 f2 =
      tire_force(def, wheel(WheelMode::FreeRolling), input(2 * std::cos(0.05), 2 * std::sin(0.05)));
  const Vec2 f30 =
      tire_force(def, wheel(WheelMode::FreeRolling), input(30 * std::cos(0.05), 30 * std::sin(0.05)));
  EXPECT_NEAR(f2.y() / regularisation_factor(2, 0.01), f30.y() / regularisation_factor(30, 0.01), 1e-9 * kFz);
}

TEST(TireLinear, CombinedSlipScalesTheVectorToTheCircle) {
  const TireDef def = def_of(TireModel::LinearSaturating);
  // Braked at b = 0.8 and α = 8° (80 % of α_max): uncombined (−(0.8μ + f_r)Fz, −0.8μFz) is longer
  // than μFz, so it is scaled down keeping its direction.
  const double a = 8 * kDeg, speed = 15;
  const Vec2 v(speed * std::cos(a), speed * std::sin(a));
  const Vec2 f = tire_force(def, wheel(WheelMode::Braked, 0.8), input(v.x(), v.y()));
  const double g = regularisation_factor(speed, def.slip_speed_scale_mps);
  const Vec2 raw(-(0.8 * kMu + 0.01) * kFz * v.x() / std::hypot(v.x(), 0.01),
                 -kMu * kFz * g * a / def.alpha_max_rad);
  const Vec2 expected = raw * (kMu * kFz * g / raw.norm());      // the circle's radius is μFz·g
  EXPECT_NEAR((f - expected).norm() / (kMu * kFz), 0.0, 1e-12);  // measured 0
  EXPECT_NEAR(f.norm(), kMu * kFz * g, 1e-12 * kMu * kFz);
  // Within the circle nothing is scaled: b = 0.3, α = 3°.
  const Vec2 v2(speed * std::cos(3 * kDeg), speed * std::sin(3 * kDeg));
  const Vec2 f2 = tire_force(def, wheel(WheelMode::Braked, 0.3), input(v2.x(), v2.y()));
  EXPECT_NEAR(f2.x(), -(0.3 * kMu + 0.01) * kFz * v2.x() / std::hypot(v2.x(), 0.01), 1e-9 * kFz);
  EXPECT_NEAR(f2.y(), -kMu * kFz * g * 0.3, 1e-9 * kFz);
}

// ---------------------------------------------------------------------------------------------
// Braking and rolling resistance (both models).

TEST(TireBraking, BrakeFractionWithoutLateralSlip) {
  double worst = 0;
  for (TireModel model : kModels) {
    TireDef def = def_of(model);
    for (double f_r : {0.0, 0.01}) {
      def.rolling_resistance = f_r;
      for (double b : {0.0, 0.1, 0.5, 0.9, 0.97}) {
        for (double vx : {12.0, -12.0, 0.8}) {
          const Vec2 f = tire_force(def, wheel(WheelMode::Braked, b), input(vx, 0));
          const double sgn = vx / std::hypot(vx, def.slip_speed_scale_mps);
          worst = std::max(worst, std::abs(f.x() + (b * kMu + f_r) * kFz * sgn) / (kMu * kFz));
          EXPECT_EQ(f.y(), 0.0);
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-12);  // measured 1.5e-16 (linear: closed form; brush: the brake slip's root)
  measured("braked, no side slip: |F_x| vs (b mu + f_r) Fz / (mu Fz)", worst, 1e-12);
}

TEST(TireRolling, RollingResistanceAndExtraDrag) {
  for (TireModel model : kModels) {
    const TireDef def = def_of(model);
    const double sgn = 10 / std::hypot(10, 0.01);
    const Vec2 f = tire_force(def, wheel(WheelMode::FreeRolling), input(10, 0));
    EXPECT_NEAR(f.x(), -0.01 * kFz * sgn, 1e-12 * kFz);  // f_r·Fz = 40 N
    EXPECT_EQ(f.y(), 0.0);
    const Vec2 fd = tire_force(def, wheel(WheelMode::FreeRolling, 0, 0.2), input(-10, 0));
    EXPECT_NEAR(fd.x(), 0.21 * kFz * sgn, 1e-12 * kFz);  // reversing: pushed forwards
    // A locked wheel has no rolling resistance on top of sliding: |F| = μFz·g exactly.
    const Vec2 fl = tire_force(def, wheel(WheelMode::Locked, 0, 0.2), input(10, 0));
    EXPECT_NEAR(fl.x(), -kMu * kFz * regularisation_factor(10, 0.01), 1e-12 * kFz);
  }
}

// ---------------------------------------------------------------------------------------------
// Brush model (Fiala; Pacejka ch. 3).

// Pure side slip: F_y = μFz·f(θ tan α), f(u) = 3u − 3u² + u³, θ = C_α/(3μFz); so F_y/(C_α tan α) =
// 1 − u + u²/3 and the small-slip cornering force is C_α·α to a relative θα.
TEST(TireBrush, SmallSlipCorneringStiffnessAndCubic) {
  TireDef def = def_of(TireModel::Brush);
  def.rolling_resistance = 0;  // pure side slip (rolling resistance adds a longitudinal slip)
  const double speed = 20, g = regularisation_factor(speed, def.slip_speed_scale_mps);
  const double c_alpha = def.cornering_stiffness_per_load * kFz;
  const double theta = def.cornering_stiffness_per_load / (3 * kMu);  // 4.0
  auto fy_at = [&](double a) {
    return -tire_force(def, wheel(WheelMode::FreeRolling), input(speed * std::cos(a), speed * std::sin(a)))
                .y() /
           g;
  };
  const double rel_1e4 = fy_at(1e-4) / (c_alpha * 1e-4) - 1;
  const double rel_1e3 = fy_at(1e-3) / (c_alpha * 1e-3) - 1;
  EXPECT_LT(std::abs(rel_1e4), 1e-3);         // measured −4.0e-4 = −θα
  EXPECT_NEAR(rel_1e3, -theta * 1e-3, 2e-5);  // measured −4.0e-3 (θα; 1 − u + u²/3)
  measured("brush: F_y/(C_alpha alpha) - 1 at alpha = 1e-4", rel_1e4, 1e-3);
  measured("brush: F_y/(C_alpha alpha) - 1 at alpha = 1e-3", rel_1e3, 2e-5);
  double worst = 0;
  for (double a_deg : {0.01, 0.3, 1.0, 3.0, 6.0, 10.0, 13.5}) {
    const double a = a_deg * kDeg, u = theta * std::tan(a);
    ASSERT_LT(u, 1.0);
    worst = std::max(worst, std::abs(fy_at(a) / (kMu * kFz * (3 * u - 3 * u * u + u * u * u)) - 1));
  }
  EXPECT_LT(worst, 1e-12);  // measured 2.2e-16
  measured("brush: pure side slip vs Fiala cubic, rel.", worst, 1e-12);
  // Saturation: μFz from tan α = 1/θ (14.04°) on.
  for (double a_deg : {14.1, 20.0, 45.0, 80.0, 90.0, 135.0}) {
    EXPECT_NEAR(fy_at(a_deg * kDeg), kMu * kFz, 1e-12 * kMu * kFz) << a_deg;
  }
  // Increasing up to saturation.
  double last = 0;
  for (double a_deg = 0.1; a_deg < 14; a_deg += 0.1) {
    EXPECT_GT(fy_at(a_deg * kDeg), last);
    last = fy_at(a_deg * kDeg);
  }
}

// Independent reference for the braked brush wheel: Pacejka's theoretical slip
// σ = (κ, tan α)/(1 − κ) with the brake slip κ found by plain bisection on [0, 1) so that the
// longitudinal force is b·μFz; the force from the generic combined formula μFz·f(θ|σ|)·σ/|σ|.
// Returns magnitudes per unit μFz; locked when no κ delivers b.
Vec2 reference_braked(double alpha, double b, double theta) {
  const double t = std::tan(alpha);
  auto force = [&](double kappa) {
    const Vec2 sigma = Vec2(kappa, t) / (1 - kappa);
    const double u = theta * sigma.norm();
    const double f = u < 1 ? 3 * u - 3 * u * u + u * u * u : 1.0;
    return Vec2(f * sigma / sigma.norm());
  };
  if (b >= std::cos(alpha)) return Vec2(std::cos(alpha), std::sin(alpha));
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (force(mid).x() < b ? lo : hi) = mid;
  }
  return force(0.5 * (lo + hi));
}

TEST(TireBrush, BrakedWheelMatchesIndependentCombinedSlipSolution) {
  TireDef def = def_of(TireModel::Brush);
  def.rolling_resistance = 0;
  const double speed = 15, g = regularisation_factor(speed, def.slip_speed_scale_mps);
  const double theta = def.cornering_stiffness_per_load / (3 * kMu);
  double worst = 0;
  int partial = 0, full = 0, locked = 0;
  for (double b : {0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0}) {
    for (double a_deg : {0.0, 0.2, 1.0, 3.0, 5.0, 8.0, 12.0, 16.0, 25.0, 45.0, 70.0, 85.0}) {
      const double a = a_deg * kDeg;
      const Vec2 ref = reference_braked(a, b, theta);
      const Vec2 f =
          tire_force(def, wheel(WheelMode::Braked, b), input(speed * std::cos(a), speed * std::sin(a)));
      const Vec2 mag(-f.x() / (kMu * kFz * g), -f.y() / (kMu * kFz * g));
      worst = std::max(worst, (mag - ref).norm());
      const double n = ref.norm();
      (b >= std::cos(a) ? locked : n > 1 - 1e-12 ? full : partial) += 1;
    }
  }
  EXPECT_LT(worst, 1e-9);  // measured 7.0e-16
  EXPECT_GT(partial, 10);
  EXPECT_GT(full, 10);
  EXPECT_GT(locked, 5);
  std::printf("[ measured ] brush braked cases: %d partial sliding, %d full sliding, %d locked\n", partial,
              full, locked);
  measured("brush braked vs independent bisection, per mu Fz", worst, 1e-9);
}

// Braking takes cornering force away (combined slip), and the braked wheel meets the locked wheel's
// force as the demand reaches μFz·cos α. At small slip angles light braking first raises F_y a
// little: the theoretical side slip tan α/(1 − κ) grows as the brake slip κ slows the rolling
// speed (a property of the brush model with Pacejka's theoretical slip, not of the code).
TEST(TireBrush, BrakingReducesCorneringForceAndMeetsTheLockedWheel) {
  const TireDef def = def_of(TireModel::Brush);
  double worst_rise = 0, worst_lock = 0, rise_b = 0, rise_a = 0;
  for (double a_deg : {2.0, 6.0, 20.0}) {
    const double a = a_deg * kDeg;
    const TireInput in = input(10 * std::cos(a), 10 * std::sin(a));
    const double fy_free = -tire_force(def, wheel(WheelMode::FreeRolling), in).y();
    double last = 1e300;
    for (double b = 0; b <= 1.0; b += 0.01) {
      const double fy = -tire_force(def, wheel(WheelMode::Braked, b), in).y();
      if (fy / fy_free - 1 > worst_rise) {
        worst_rise = fy / fy_free - 1;
        rise_b = b;
        rise_a = a_deg;
      }
      if (b >= 0.1) {
        EXPECT_LE(fy, last * (1 + 1e-12)) << a_deg << " " << b;
      }
      last = fy;
    }
    // Half and hard braking cost cornering force: F_y/F_y,free measured 0.918, 0.930, 0.858 at
    // b = 0.5 and 0.673, 0.505, 0.407 at b = 0.9 (α = 2°, 6°, 20°; at 20° the tire slides fully and
    // the ratio is the friction ellipse's sqrt(1 − b_eff²)/sqrt(1 − (f_r/μ)²)).
    EXPECT_LT(-tire_force(def, wheel(WheelMode::Braked, 0.5), in).y(), 0.95 * fy_free) << a_deg;
    EXPECT_LT(-tire_force(def, wheel(WheelMode::Braked, 0.9), in).y(), 0.70 * fy_free) << a_deg;
    const double b_lock = std::cos(a) - 0.01 / kMu;  // the demand (b μ + f_r) equals μ cos α
    const Vec2 near = tire_force(def, wheel(WheelMode::Braked, b_lock - 1e-9), in);
    const Vec2 lock = tire_force(def, wheel(WheelMode::Locked), in);
    worst_lock = std::max(worst_lock, (near - lock).norm() / (kMu * kFz));
  }
  std::printf("[ measured ] largest rise at alpha = %g deg, b = %g\n", rise_a, rise_b);
  EXPECT_LT(worst_lock, 1e-6);  // measured 2.9e-8 (b only 1e-9 below the lock)
  measured("brush: braked just below lock vs locked / (mu Fz)", worst_lock, 1e-6);
  EXPECT_LT(worst_rise, 0.01);  // measured 0.0023 (at α = 6°, b = 0.08)
  measured("brush: largest rise of F_y with light braking, rel.", worst_rise, 0.01);
}

}  // namespace tire_tire_test
}  // namespace crashfit::tire

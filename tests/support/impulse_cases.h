#pragma once
// Test support for the impulse-momentum impact (sim/impulse.h): random closing configurations, the
// conservation bookkeeping recomputed from the inputs and the post-impact state, the IPTM 2018
// test 3 input, the names of the models, and the worst-error report the tests print beside their
// tolerances. Shared by tests/sim_impulse_test.cpp, sim_impulse_edr_test.cpp,
// sim_impulse_refusal_test.cpp and (the names of the models) sim_impulse_property_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "geom/frames.h"
#include "sim/impulse.h"
#include "tests/support/conversions.h"

namespace crashfit::sim::impulse_cases {

using crashfit::test::kFt, crashfit::test::kIn, crashfit::test::kMph, crashfit::test::kLbf, crashfit::test::kG;
inline constexpr double kSlug = 14.593902937;
using crashfit::test::kPi, crashfit::test::kDeg;

using geom::finite;
inline bool all_finite(const BodyImpact& b) {
  return finite(b.impulse_W_ns) && finite(b.impulse_B_ns) && finite(b.dv_W_mps) && finite(b.dv_B_mps) &&
         finite(b.dyaw_rate_radps) && finite(b.pdof_rad) && finite(b.v_W_post_mps) &&
         finite(b.yaw_rate_post_radps) && finite(b.energy_J) && finite(b.ees_mps);
}
inline bool all_finite(const ImpactResult& r) {
  return finite(r.impulse_W_ns) && finite(r.impulse_n_ns) && finite(r.impulse_t_ns) && finite(r.impulse_ratio) &&
         (!r.critical_ratio || finite(*r.critical_ratio)) && finite(r.v_rel_closing_W_mps) &&
         finite(r.closing_n_mps) && finite(r.closing_t_mps) && finite(r.v_rel_separation_W_mps) &&
         finite(r.separation_n_mps) && finite(r.separation_t_mps) && finite(r.energy_lost_J) &&
         all_finite(r.body_1) && all_finite(r.body_2);
}

// Largest value seen of some error, reported at the end of a test beside its tolerance.
struct Worst {
  double value = 0;
  void see(double v) { value = std::max(value, v); }
};
inline void record(const char* name, double measured, double tolerance) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3g (tolerance %.3g)", measured, tolerance);
  ::testing::Test::RecordProperty(name, buf);
  std::printf("  %-44s %s\n", name, buf);
}

// ---------------------------------------------------------------------------------------------
// Random configurations.

struct Case {
  ImpactInput in;
  ImpactSpec def;
};

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Passenger cars to heavy trucks; radius of gyration 0.8-3 m; CGs and the contact point within
// ±6 m of the origin; headings anywhere; speeds up to 40 m/s; yaw rates up to 3 rad/s.
inline Case random_case(std::mt19937_64& rng, ImpactModel model) {
  Case c;
  for (auto* b : {&c.in.body_1, &c.in.body_2}) {
    b->type = BodyType::Vehicle;
    b->mass_kg = std::exp(uniform(rng, std::log(500.0), std::log(40000.0)));
    const double k = uniform(rng, 0.8, 3.0);
    b->yaw_inertia_kgm2 = b->mass_kg * k * k;
  }
  for (auto* s : {&c.in.state_1, &c.in.state_2}) {
    s->r_W_m = Vec2(uniform(rng, -6, 6), uniform(rng, -6, 6));
    s->heading_rad = uniform(rng, -kPi, kPi);
    s->v_W_mps = Vec2(uniform(rng, -40, 40), uniform(rng, -40, 40));
    s->yaw_rate_radps = uniform(rng, -3, 3);
  }
  c.in.contact.p_W_m = Vec2(uniform(rng, -6, 6), uniform(rng, -6, 6));
  const double a = uniform(rng, -kPi, kPi);
  c.in.contact.n_W = Vec2(std::cos(a), std::sin(a));
  c.def = impact_defaults();
  c.def.model = model;
  c.def.restitution = uniform(rng, 0, 1);
  c.def.impulse_ratio = uniform(rng, -1, 1);
  c.def.friction_cap = uniform(rng, 0.1, 1.0);
  c.def.energy_share_1 = uniform(rng, 0, 1);
  return c;
}

// Turn the normal round when the pair is separating, so that every case is a closing contact.
inline void make_closing(Case& c) {
  const ImpactResult r = solve_impact(c.in, c.def);
  if (r.status == ImpactStatus::NotClosing) c.in.contact.n_W = -c.in.contact.n_W;
}

inline double kinetic_energy(const ImpactInput& in, const Vec2& v1, double w1, const Vec2& v2, double w2) {
  const double m1 = in.body_1.mass_kg, I1 = in.body_1.yaw_inertia_kgm2;
  const double m2 = in.body_2.mass_kg, I2 = in.body_2.yaw_inertia_kgm2;
  return 0.5 * (m1 * v1.squaredNorm() + I1 * w1 * w1 + m2 * v2.squaredNorm() + I2 * w2 * w2);
}

// Linear momentum and angular momentum about O (z down: L = I·ω + m·(r − O) × v).
struct Momenta {
  Vec2 p;
  double L;
  double p_scale;  // Σ|m·v|, the magnitude the relative error is taken against
  double L_scale;
};
inline Momenta momenta(const ImpactInput& in, const Vec2& O, const Vec2& v1, double w1, const Vec2& v2, double w2) {
  const double m1 = in.body_1.mass_kg, I1 = in.body_1.yaw_inertia_kgm2;
  const double m2 = in.body_2.mass_kg, I2 = in.body_2.yaw_inertia_kgm2;
  const Vec2 d1 = in.state_1.r_W_m - O, d2 = in.state_2.r_W_m - O;
  Momenta M;
  M.p = m1 * v1 + m2 * v2;
  M.L = I1 * w1 + m1 * geom::cross(d1, v1) + I2 * w2 + m2 * geom::cross(d2, v2);
  M.p_scale = m1 * v1.norm() + m2 * v2.norm();
  M.L_scale = std::abs(I1 * w1) + m1 * d1.norm() * v1.norm() + std::abs(I2 * w2) + m2 * d2.norm() * v2.norm();
  return M;
}

inline const ImpactModel kModels[] = {ImpactModel::GivenRatio, ImpactModel::FullImpact, ImpactModel::Isotropic};
inline const char* model_name(ImpactModel m) {
  switch (m) {
    case ImpactModel::GivenRatio: return "given ratio";
    case ImpactModel::FullImpact: return "full impact";
    case ImpactModel::Isotropic: return "isotropic";
  }
  return "?";
}

inline constexpr int kTrials = 20000;

// ---------------------------------------------------------------------------------------------
// IPTM 2018 crash test 3 (the paper's demonstration; models.md "Check: IPTM 2018 test 3").

inline ImpactInput iptm_input() {
  ImpactInput in;
  in.body_1 = {BodyType::Vehicle, 2832 * kLbf / kG, 1836.7 * kSlug * kFt * kFt};  // Chevy
  in.body_2 = {BodyType::Vehicle, 3755 * kLbf / kG, 2683.3 * kSlug * kFt * kFt};  // Buick
  const double psi1 = 0.0, psi2 = -90 * kDeg;
  const Vec2 r_1P_B(-8.2 * kFt, 1.46 * kFt);       // Table 3, Chevy frame
  const Vec2 r_2P_B(84.56 * kIn, 1.3 * kFt);       // Appendix 2, Buick frame
  in.state_1 = {Vec2::Zero(), psi1, Vec2::Zero(), 0.0};
  in.contact.p_W_m = in.state_1.r_W_m + geom::to_W(psi1, r_1P_B);
  in.state_2 = {in.contact.p_W_m - geom::to_W(psi2, r_2P_B), psi2, geom::to_W(psi2, Vec2(27 * kMph, 0)), 0.0};
  in.contact.n_W = geom::to_W(psi1, Vec2(0, -1));  // the Buick pushes the Chevy towards its −y
  return in;
}

// The defaults with the IPTM test's restitution 0.15.
inline ImpactSpec full_def() {
  ImpactSpec def = impact_defaults();
  def.restitution = 0.15;
  return def;
}

}  // namespace crashfit::sim::impulse_cases

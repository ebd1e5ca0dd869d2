// Property tests (rapidcheck) of the planar impulse-momentum impact (sim/impulse.h) over random
// masses, yaw inertias, geometries, restitutions and friction caps, for all three models and for a
// fixed obstacle as body 2. Each property is a conservation law or a defining equation of the
// model, checked against quantities recomputed here from the inputs and the post-impact state (not
// against the solver's own bookkeeping alone):
//   - linear momentum and angular momentum about the impact point are conserved;
//   - no kinetic energy is gained when the solver says Ok, and energy_lost_J is the difference;
//   - the restitution law holds at the impact point (Newton's on the normal, or eq. 98 as a vector);
//   - the tangential impulse stays within the friction cap, and a full impact that does not slide
//     leaves no tangential relative velocity;
//   - the paper's EDR correction (edr::correct, eqs. 67-105) recovers the impulse model's Δv and Δω
//     from an ideal off-axis EDR reading, and eq. (101) gives the isotropic model's closing speed.
// rapidcheck shrinks a failing case to a small one and prints it. The seed is fixed (reproducible
// runs); RC_PARAMS="seed=N" overrides it. Every tolerance has the worst value measured beside it.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "edr/correction.h"
#include "sim/impulse.h"
#include "geom/frames.h"
#include "tests/support/impulse_cases.h"
#include "tests/support/property.h"
#include "tests/support/conversions.h"

namespace crashfit::sim {
namespace sim_impulse_property_test {

using crashfit::test::kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

using test_support::check_property;
using test_support::draw;
using test_support::draw_log;
using test_support::expect_share;
using test_support::Share;
using test_support::Worst;
using geom::cross;
using geom::omega_cross;  // eq. (63)
using impulse_cases::model_name;
// The end points of a closed range come up often: they are where models change behaviour.
double draw_with_ends(double lo, double hi) {
  switch (*rc::gen::inRange(0, 8)) {
    case 0: return lo;
    case 1: return hi;
    default: return draw(lo, hi);
  }
}


struct Case {
  ImpactInput in;
  ImpactSpec def;
  bool obstacle = false;
};

// Motorcycles to heavy trucks (100-40000 kg, log-uniform), radius of gyration 0.3-3 m, CGs and the
// impact point within ±6 m of the origin, any headings and normal direction, speeds up to 45 m/s
// per component, yaw rates up to 4 rad/s; e in [0, 1] and μ_cap in [0, 1.5] or none (+inf), each
// with its end points favoured; in one case in eight body 2 is a fixed obstacle. The normal is
// turned round when the pair would separate, so every case is a closing contact.
Case draw_case() {
  Case c;
  c.obstacle = *rc::gen::inRange(0, 8) == 0;
  for (auto* b : {&c.in.body_1, &c.in.body_2}) {
    b->type = BodyType::Vehicle;
    b->mass_kg = draw_log(100.0, 40000.0);
    const double k = draw(0.3, 3.0);
    b->yaw_inertia_kgm2 = b->mass_kg * k * k;
  }
  for (auto* s : {&c.in.state_1, &c.in.state_2}) {
    s->r_W_m = Vec2(draw(-6, 6), draw(-6, 6));
    s->heading_rad = draw(-kPi, kPi);
    s->v_W_mps = Vec2(draw(-45, 45), draw(-45, 45));
    s->yaw_rate_radps = draw(-4, 4);
  }
  if (c.obstacle) {
    c.in.body_2.type = BodyType::FixedObstacle;
    c.in.state_2.v_W_mps = Vec2::Zero();
    c.in.state_2.yaw_rate_radps = 0.0;
  }
  c.in.contact.p_W_m = Vec2(draw(-6, 6), draw(-6, 6));
  const double a = draw(-kPi, kPi);
  c.in.contact.n_W = Vec2(std::cos(a), std::sin(a));
  c.def = impact_defaults();
  c.def.model = *rc::gen::element(ImpactModel::GivenRatio, ImpactModel::FullImpact, ImpactModel::Isotropic);
  c.def.restitution = draw_with_ends(0.0, 1.0);
  c.def.impulse_ratio = draw(-1.0, 1.0);
  c.def.friction_cap = *rc::gen::inRange(0, 6) == 0 ? kInf : draw_with_ends(0.0, 1.5);
  c.def.energy_share_1 = draw_with_ends(0.0, 1.0);
  // Turn the normal round when the bodies separate along it (v_rel·n >= 0, eq. 95).
  const Vec2 v_rel = c.in.state_1.v_W_mps + omega_cross(c.in.state_1.yaw_rate_radps, c.in.contact.p_W_m - c.in.state_1.r_W_m) -
                     c.in.state_2.v_W_mps -
                     omega_cross(c.in.state_2.yaw_rate_radps, c.in.contact.p_W_m - c.in.state_2.r_W_m);
  if (v_rel.dot(c.in.contact.n_W) >= 0.0) c.in.contact.n_W = -c.in.contact.n_W;
  return c;
}

// Velocity of the material point of a body at P, W (eq. 63).
Vec2 point_velocity(const BodyState& s, const Vec2& v_W, double w, const Vec2& p_W) {
  return v_W + omega_cross(w, p_W - s.r_W_m);
}

// Draws a case, solves it and tags the case with its model, body 2 and status (the distribution
// rapidcheck prints). Returns the result; the refusals are documented statuses, never a crash.
ImpactResult solve_tagged(const Case& c) {
  const ImpactResult r = solve_impact(c.in, c.def);
  RC_TAG(model_name(c.def.model), c.obstacle ? "obstacle" : "vehicle", status_name(r.status));
  RC_ASSERT(r.status != ImpactStatus::NonFiniteInput);
  RC_ASSERT(r.status != ImpactStatus::InvalidInput);
  RC_ASSERT(r.status != ImpactStatus::NotClosing);
  if (r.status != ImpactStatus::Ok) RC_ASSERT(r.impulse_W_ns == Vec2::Zero());
  return r;
}

// The solved cases (status Ok).
bool solved(const Case&, const ImpactResult& r) { return r.status == ImpactStatus::Ok; }

// Runs a property over 10000 drawn cases: each is solved (solve_tagged), counted in `share` as
// reaching the checks when reached(case, result), and then checked by check(case, result).
template <class Reached, class Check>
void check_reached(Share& share, Reached reached, Check check) {
  check_property(
      [&] {
        const Case c = draw_case();
        const ImpactResult r = solve_tagged(c);
        const bool reach = reached(c, r);
        share.see(reach);
        if (reach) check(c, r);
      },
      10000);
}

// Linear momentum of the two vehicles, and the angular momentum of each body about the impact
// point P, are unchanged: the impulse pair is equal and opposite and acts at P, so it has no
// moment about P (eqs. 57, 61). The latter holds for a body hit by a fixed obstacle too.
TEST(ImpulseProperty, MomentumIsConserved) {
  Worst linear{"linear momentum, relative to sum |m v| + |P|", 1e-12};
  Worst angular{"angular momentum about P, relative", 1e-12};
  Share ok{"momentum: Ok cases (design: all)", 0.5};
  check_reached(ok, solved, [&](const Case& c, const ImpactResult& r) {
    const auto& in = c.in;
    const double m1 = in.body_1.mass_kg, I1 = in.body_1.yaw_inertia_kgm2;
    const Vec2 dp1 = m1 * (r.body_1.v_W_post_mps - in.state_1.v_W_mps);
    const Vec2 d1 = in.state_1.r_W_m - in.contact.p_W_m;
    const double dL1 = I1 * (r.body_1.yaw_rate_post_radps - in.state_1.yaw_rate_radps) + cross(d1, dp1);
    const double L1_scale = std::abs(I1 * in.state_1.yaw_rate_radps) + d1.norm() * (m1 * in.state_1.v_W_mps.norm() + r.impulse_W_ns.norm());
    angular.see(std::abs(dL1) / L1_scale);
    RC_ASSERT(std::abs(dL1) <= 1e-12 * L1_scale);  // measured 1.9e-16
    if (c.obstacle) return;
    const double m2 = in.body_2.mass_kg, I2 = in.body_2.yaw_inertia_kgm2;
    const Vec2 dp2 = m2 * (r.body_2.v_W_post_mps - in.state_2.v_W_mps);
    const double p_scale = m1 * in.state_1.v_W_mps.norm() + m2 * in.state_2.v_W_mps.norm() + r.impulse_W_ns.norm();
    linear.see((dp1 + dp2).norm() / p_scale);
    RC_ASSERT((dp1 + dp2).norm() <= 1e-12 * p_scale);  // measured 1.3e-16
    const Vec2 d2 = in.state_2.r_W_m - in.contact.p_W_m;
    const double dL2 = I2 * (r.body_2.yaw_rate_post_radps - in.state_2.yaw_rate_radps) + cross(d2, dp2);
    const double L2_scale = std::abs(I2 * in.state_2.yaw_rate_radps) + d2.norm() * (m2 * in.state_2.v_W_mps.norm() + r.impulse_W_ns.norm());
    angular.see(std::abs(dL2) / L2_scale);
    RC_ASSERT(std::abs(dL2) <= 1e-12 * L2_scale);  // measured 1.9e-16
  });
  expect_share(ok);  // measured 0.790
}

double kinetic_energy(const BodyParams& b, const Vec2& v, double w) {
  if (b.type == BodyType::FixedObstacle) return 0.0;
  return 0.5 * b.mass_kg * v.squaredNorm() + 0.5 * b.yaw_inertia_kgm2 * w * w;
}

// When the solver says Ok, the kinetic energy after the impact, recomputed from the post-impact
// velocities, is not above the energy before, and energy_lost_J is their difference, split into the
// two bodies' shares. (Kinematic restitution can gain energy in an eccentric impact; the solver
// must refuse those as EnergyGain rather than return them.)
TEST(ImpulseProperty, NoEnergyIsGainedWhenOk) {
  Worst gain{"energy gained, relative to KE before", 1e-12};
  Worst books{"energy_lost_J vs KE difference, relative", 1e-9};
  Share ok{"energy: Ok cases (design: all)", 0.5};
  check_reached(ok, solved, [&](const Case& c, const ImpactResult& r) {
    const double before = kinetic_energy(c.in.body_1, c.in.state_1.v_W_mps, c.in.state_1.yaw_rate_radps) +
                          kinetic_energy(c.in.body_2, c.in.state_2.v_W_mps, c.in.state_2.yaw_rate_radps);
    const double after = kinetic_energy(c.in.body_1, r.body_1.v_W_post_mps, r.body_1.yaw_rate_post_radps) +
                         kinetic_energy(c.in.body_2, r.body_2.v_W_post_mps, r.body_2.yaw_rate_post_radps);
    gain.see(std::max(0.0, after - before) / before);
    RC_ASSERT(after <= before * (1.0 + 1e-12));  // measured 2.0e-14 (rounding)
    books.see(std::abs(r.energy_lost_J - (before - after)) / before);
    RC_ASSERT(std::abs(r.energy_lost_J - (before - after)) <= 1e-9 * before);  // measured 5.9e-14
    RC_ASSERT(std::abs(r.body_1.energy_J + r.body_2.energy_J - r.energy_lost_J) <= 1e-12 * before);
  });
  expect_share(ok);  // measured 0.790
}

// The restitution law at P, from the post-impact velocities: Newton's kinematic restitution on the
// normal, n·v_rel,f = −e·n·v_rel,i (models "ratio" and "full"), or the paper's isotropic
// v_rel,f = −ε·v_rel,i as a vector (eq. 98).
TEST(ImpulseProperty, RestitutionIsMet) {
  Worst err{"restitution residual, relative to |v_rel,i|", 1e-10};
  Share ok{"restitution: Ok cases (design: all)", 0.5};
  check_reached(ok, solved, [&](const Case& c, const ImpactResult& r) {
    const Vec2& p = c.in.contact.p_W_m;
    const Vec2& n = c.in.contact.n_W;
    const Vec2 v_rel_i = point_velocity(c.in.state_1, c.in.state_1.v_W_mps, c.in.state_1.yaw_rate_radps, p) -
                         point_velocity(c.in.state_2, c.in.state_2.v_W_mps, c.in.state_2.yaw_rate_radps, p);
    const Vec2 v_rel_f = point_velocity(c.in.state_1, r.body_1.v_W_post_mps, r.body_1.yaw_rate_post_radps, p) -
                         point_velocity(c.in.state_2, r.body_2.v_W_post_mps, r.body_2.yaw_rate_post_radps, p);
    const double e = c.def.restitution;
    const double residual = c.def.model == ImpactModel::Isotropic ? (v_rel_f + e * v_rel_i).norm()
                                                                  : std::abs(v_rel_f.dot(n) + e * v_rel_i.dot(n));
    err.see(residual / v_rel_i.norm());
    RC_ASSERT(residual <= 1e-10 * v_rel_i.norm());  // measured 9.8e-14
    RC_ASSERT(std::abs(r.separation_n_mps - v_rel_f.dot(n)) <= 1e-10 * v_rel_i.norm());
  });
  expect_share(ok);  // measured 0.790
}

// Models "ratio" and "full": the tangential impulse never exceeds μ_cap times the (compressive)
// normal impulse; a sliding impact sits on the cap; a full impact that does not slide leaves no
// tangential relative velocity at P; a given ratio within the cap is applied as given.
TEST(ImpulseProperty, FrictionCapHolds) {
  Worst over{"|P_t| above mu_cap P_n, relative to P_n", 1e-12};
  Worst slip{"full impact: tangential separation / |v_rel,i|", 1e-10};
  Share ok{"friction: Ok cases of ratio and full (design: 2/3)", 1.0 / 3.0};
  const auto solved_with_friction = [](const Case& c, const ImpactResult& r) {
    return r.status == ImpactStatus::Ok && c.def.model != ImpactModel::Isotropic;
  };
  check_reached(ok, solved_with_friction, [&](const Case& c, const ImpactResult& r) {
    const double cap = c.def.friction_cap;
    RC_ASSERT(r.impulse_n_ns > 0.0);
    // P_t is the projection P·t, so it carries rounding of order 1e-16·|P| even on a cap of 0.
    const double excess = std::abs(r.impulse_t_ns) - cap * r.impulse_n_ns;
    over.see(std::max(0.0, excess) / r.impulse_n_ns);
    RC_ASSERT(excess <= 1e-12 * r.impulse_n_ns);  // measured 6.5e-16
    if (r.sliding) {
      RC_ASSERT(std::abs(std::abs(r.impulse_t_ns) - cap * r.impulse_n_ns) <= 1e-12 * r.impulse_n_ns);
    } else if (c.def.model == ImpactModel::FullImpact) {
      const double v_scale = std::hypot(r.closing_n_mps, r.closing_t_mps);
      slip.see(std::abs(r.separation_t_mps) / v_scale);
      RC_ASSERT(std::abs(r.separation_t_mps) <= 1e-10 * v_scale);  // measured 2.0e-14
    } else {
      RC_ASSERT(std::abs(r.impulse_ratio - c.def.impulse_ratio) <= 1e-12);
    }
  });
  expect_share(ok);  // measured 0.505
}

// The EDR round trip: an ideal EDR at a random point A of vehicle 1 records
// Δv_A = Δv_CG + Δω × r_A (rigid-body kinematics, eqs. 55 and 63); the paper's correction
// (edr::correct, eqs. 67-84 and 102) must give back the impulse model's Δv and Δω of vehicle 1 and
// the Δv of vehicle 2, and for the isotropic model eqs. (101) and (105) its closing speed along the
// PDOF. An EDR within |R| <= 0.01 of the R0 line has no correction (status Singular) and is tagged.
TEST(ImpulseProperty, EdrRoundTripCloses) {
  Worst dv1{"edr: dv_1 at the CG, relative", 1e-9};
  Worst dw1{"edr: domega_1, relative to |dw| + |dv|/1 m", 1e-9};
  Worst dv2{"edr: dv_2 (eq. 102), relative", 1e-9};
  Worst closing{"edr: eq. 101/105 closing speed, relative", 1e-9};
  Share ok{"edr: Ok cases of two vehicles, corrected (design: 7/8)", 7.0 / 16.0};
  check_property(
      [&] {
        const Case c = draw_case();
        const ImpactResult r = solve_tagged(c);
        bool checked = false;
        struct Count {
          Share& share;
          bool& checked;
          ~Count() { share.see(checked); }
        } count{ok, checked};
        if (r.status != ImpactStatus::Ok || c.obstacle) return;
        const double psi1 = c.in.state_1.heading_rad, psi2 = c.in.state_2.heading_rad;
        edr::CorrectionInput ci;
        ci.body_1 = {c.in.body_1.mass_kg, c.in.body_1.yaw_inertia_kgm2, geom::to_B(psi1, c.in.contact.p_W_m - c.in.state_1.r_W_m)};
        ci.body_2 = {c.in.body_2.mass_kg, c.in.body_2.yaw_inertia_kgm2, geom::to_B(psi2, c.in.contact.p_W_m - c.in.state_2.r_W_m)};
        ci.heading_2_in_1_rad = psi2 - psi1;
        ci.restitution = c.def.restitution;
        ci.r_BA_m = Vec2(draw(-3, 3), draw(-1.2, 1.2));
        const Vec2& dv = r.body_1.dv_B_mps;
        const double dw = r.body_1.dyaw_rate_radps;
        ci.dv_1A_mps = dv + omega_cross(dw, ci.r_BA_m);
        const edr::CorrectionResult cr = edr::correct(ci, edr::correction_defaults());
        if (!cr.corrected) {
          RC_TAG("EDR on the R0 line");
          RC_ASSERT(cr.status == edr::CorrectionStatus::Singular);
          return;
        }
        const edr::Corrected& x = *cr.corrected;
        checked = true;
        // Rounding in the reading is amplified by up to ~1/|R| <= 100 (eqs. 124-125).
        dv1.see((x.dv_1_mps - dv).norm() / dv.norm());
        RC_ASSERT((x.dv_1_mps - dv).norm() <= 1e-9 * dv.norm());  // measured 4.9e-13
        const double dw_scale = std::abs(dw) + dv.norm() / 1.0;
        dw1.see(std::abs(x.domega_1_radps - dw) / dw_scale);
        RC_ASSERT(std::abs(x.domega_1_radps - dw) <= 1e-9 * dw_scale);  // measured 1.4e-12
        const Vec2& dv_2 = r.body_2.dv_B_mps;
        dv2.see((x.dv_2_mps - dv_2).norm() / dv_2.norm());
        RC_ASSERT((x.dv_2_mps - dv_2).norm() <= 1e-9 * dv_2.norm());  // measured 4.9e-13
        if (c.def.model == ImpactModel::Isotropic) {
          const double simulated = std::abs(r.v_rel_closing_W_mps.dot(r.body_1.dv_W_mps.normalized()));
          const double err = std::max(std::abs(x.closing_speed_pdof_mps - simulated),
                                      std::abs(x.closing_speed_pdof_one_dv_mps - simulated));
          closing.see(err / simulated);
          RC_ASSERT(err <= 1e-9 * simulated);  // measured 1.4e-13
        }
      },
      10000);
  expect_share(ok);  // measured 0.557
}

}  // namespace sim_impulse_property_test
}  // namespace crashfit::sim

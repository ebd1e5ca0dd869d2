// Planar impulse-momentum impact (Brach, "Mechanical Impact Dynamics" and SAE 2003-01-0488; the
// Kudlich–Slibar form of PC-Crash, Steffan & Moser SAE 960886; the isotropic restitution of the
// reference paper, eqs. 56-101). Signs and frames: see impulse.h and CONVENTIONS.md.
//
// Derivation used throughout. An impulse P on body 1 at P (−P on body 2) changes the CG
// velocities by Δv_1 = P/m_1, Δv_2 = −P/m_2 (eq. 57) and the yaw rates by Δω_1 = (r_1 × P)/I_1,
// Δω_2 = −(r_2 × P)/I_2 (eqs. 60-61), r_k from CG k to P. The velocity of body k's material point
// at P is v_k + ω_k × r_k, and (Δω × r) = (r × P)/I·(−r_y, r_x), so the relative velocity
// v_rel = v_1,P − v_2,P (eq. 95) changes by Δv_rel = K·P with
//   K = (1/m_1 + 1/m_2)·𝟙 + Σ_k (1/I_k)·[[r_ky², −r_kx·r_ky], [−r_kx·r_ky, r_kx²]],
// symmetric and positive definite whenever one body has finite mass and inertia.
#include "sim/impulse.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/angle.h"

namespace crashfit::sim {
namespace {

using geom::cross;        // eq. (66)
using geom::omega_cross;  // eq. (63)

using geom::finite;

// A kinetic-energy "loss" more negative than this fraction of |P·v_rel,i| is a real gain, not
// rounding: for e = 1 the exact loss is 0 and the computed one is a few ulp of P·v_rel,i.
constexpr double kEnergyGainTolerance = 1e-9;

bool inputs_finite(const ImpactInput& in, const ImpactSpec& def) {
  const auto state_finite = [](const BodyState& s) {
    return finite(s.r_W_m) && finite(s.heading_rad) && finite(s.v_W_mps) && finite(s.yaw_rate_radps);
  };
  const auto body_finite = [](const BodyParams& b) {
    return b.type == BodyType::FixedObstacle || (finite(b.mass_kg) && finite(b.yaw_inertia_kgm2));
  };
  return state_finite(in.state_1) && state_finite(in.state_2) && body_finite(in.body_1) &&
         body_finite(in.body_2) && finite(in.contact.p_W_m) && finite(in.contact.n_W) &&
         finite(def.restitution) && !std::isnan(def.friction_cap) && finite(def.energy_share_1) &&
         finite(def.singular_K_rcond) && (def.model != ImpactModel::GivenRatio || finite(def.impulse_ratio));
}

bool inputs_valid(const ImpactInput& in, const ImpactSpec& def) {
  const auto vehicle_valid = [](const BodyParams& b) { return b.mass_kg > 0.0 && b.yaw_inertia_kgm2 > 0.0; };
  if (in.body_1.type != BodyType::Vehicle || !vehicle_valid(in.body_1)) return false;
  if (in.body_2.type == BodyType::Vehicle && !vehicle_valid(in.body_2)) return false;
  if (in.body_2.type == BodyType::FixedObstacle &&
      (in.state_2.v_W_mps.x() != 0.0 || in.state_2.v_W_mps.y() != 0.0 || in.state_2.yaw_rate_radps != 0.0)) {
    return false;
  }
  if (!(std::abs(in.contact.n_W.squaredNorm() - 1.0) <= kUnitNormalTolerance)) return false;
  return def.restitution >= 0.0 && def.restitution <= 1.0 && def.friction_cap >= 0.0 &&
         def.energy_share_1 >= 0.0 && def.energy_share_1 <= 1.0 && def.singular_K_rcond >= 0.0;
}

bool body_finite(const BodyImpact& b) {
  return finite(b.impulse_W_ns) && finite(b.impulse_B_ns) && finite(b.dv_W_mps) && finite(b.dv_B_mps) &&
         finite(b.dyaw_rate_radps) && finite(b.pdof_rad) && finite(b.v_W_post_mps) &&
         finite(b.yaw_rate_post_radps) && finite(b.energy_J) && finite(b.ees_mps);
}

bool result_finite(const ImpactResult& r) {
  return finite(r.impulse_W_ns) && finite(r.impulse_n_ns) && finite(r.impulse_t_ns) && finite(r.impulse_ratio) &&
         (!r.critical_ratio || finite(*r.critical_ratio)) && finite(r.v_rel_closing_W_mps) &&
         finite(r.closing_n_mps) && finite(r.closing_t_mps) && finite(r.v_rel_separation_W_mps) &&
         finite(r.separation_n_mps) && finite(r.separation_t_mps) && finite(r.energy_lost_J) &&
         body_finite(r.body_1) && body_finite(r.body_2);
}

// A refusal: everything zero except the status and, when known, the closing velocity.
ImpactResult refuse(ImpactStatus status, const ImpactResult* closing = nullptr) {
  ImpactResult r;
  r.status = status;
  if (closing != nullptr) {
    r.v_rel_closing_W_mps = closing->v_rel_closing_W_mps;
    r.closing_n_mps = closing->closing_n_mps;
    r.closing_t_mps = closing->closing_t_mps;
  }
  return r;
}

// One body's outputs from the impulse J acting on it (J = P for body 1, −P for body 2).
BodyImpact body_outcome(const Vec2& J_W, const Vec2& r_P_W, double inv_mass, double inv_inertia,
                        const BodyState& s) {
  const geom::Rot R = geom::rot(s.heading_rad);  // B components = Rot(ψ)ᵀ·(W components)
  BodyImpact b;
  b.impulse_W_ns = J_W;
  b.impulse_B_ns = geom::unrotate(R, J_W);
  b.dv_W_mps = inv_mass * J_W;                      // eq. (57)
  b.dv_B_mps = geom::unrotate(R, b.dv_W_mps);
  b.dyaw_rate_radps = inv_inertia * cross(r_P_W, J_W);  // eqs. (60)-(61)
  b.pdof_rad = std::atan2(b.impulse_B_ns.y(), b.impulse_B_ns.x());  // eq. (84)
  b.pdof_clock = geom::pdof_clock(b.pdof_rad);
  b.v_W_post_mps = s.v_W_mps + b.dv_W_mps;
  b.yaw_rate_post_radps = s.yaw_rate_radps + b.dyaw_rate_radps;
  return b;
}

}  // namespace

ImpactSpec impact_defaults() { return ImpactSpec{}; }

const char* status_name(ImpactStatus s) {
  switch (s) {
    case ImpactStatus::Ok: return "ok";
    case ImpactStatus::NonFiniteInput: return "non-finite input";
    case ImpactStatus::InvalidInput: return "invalid input";
    case ImpactStatus::NotClosing: return "not closing";
    case ImpactStatus::TensileImpulse: return "tensile impulse";
    case ImpactStatus::SingularK: return "singular K";
    case ImpactStatus::EnergyGain: return "energy gain";
    case ImpactStatus::Overflow: return "overflow";
  }
  return "unknown";
}

ImpactResult solve_impact(const ImpactInput& in, const ImpactSpec& def) {
  if (!inputs_finite(in, def)) return refuse(ImpactStatus::NonFiniteInput);
  if (!inputs_valid(in, def)) return refuse(ImpactStatus::InvalidInput);

  const bool fixed_2 = in.body_2.type == BodyType::FixedObstacle;
  const double inv_m1 = 1.0 / in.body_1.mass_kg;
  const double inv_I1 = 1.0 / in.body_1.yaw_inertia_kgm2;
  const double inv_m2 = fixed_2 ? 0.0 : 1.0 / in.body_2.mass_kg;
  const double inv_I2 = fixed_2 ? 0.0 : 1.0 / in.body_2.yaw_inertia_kgm2;

  const Vec2& n = in.contact.n_W;
  const Vec2 t(-n.y(), n.x());
  const Vec2 r1 = in.contact.p_W_m - in.state_1.r_W_m;  // CG 1 → P, W
  const Vec2 r2 = in.contact.p_W_m - in.state_2.r_W_m;  // CG 2 → P, W

  // K = (1/m1 + 1/m2)·𝟙 + Σ (1/I_k)·[[r_ky², −r_kx·r_ky], [−r_kx·r_ky, r_kx²]] (file comment).
  const double inv_m = inv_m1 + inv_m2;
  Mat2 K;
  K(0, 0) = inv_m + inv_I1 * r1.y() * r1.y() + inv_I2 * r2.y() * r2.y();
  K(1, 1) = inv_m + inv_I1 * r1.x() * r1.x() + inv_I2 * r2.x() * r2.x();
  K(0, 1) = -inv_I1 * r1.x() * r1.y() - inv_I2 * r2.x() * r2.y();
  K(1, 0) = K(0, 1);

  // eq. (95): v_rel,i = (v1 + ω1 × r1) − (v2 + ω2 × r2).
  ImpactResult out;
  out.v_rel_closing_W_mps = (in.state_1.v_W_mps + omega_cross(in.state_1.yaw_rate_radps, r1)) -
                            (in.state_2.v_W_mps + omega_cross(in.state_2.yaw_rate_radps, r2));
  const Vec2& v_i = out.v_rel_closing_W_mps;
  out.closing_n_mps = v_i.dot(n);
  out.closing_t_mps = v_i.dot(t);
  const double v_n = out.closing_n_mps;
  const double v_t = out.closing_t_mps;
  if (!finite(v_i) || !finite(K(0, 0)) || !finite(K(1, 1)) || !finite(K(0, 1))) {
    return refuse(ImpactStatus::Overflow);
  }
  // n points from body 2 into body 1, so body 1 approaches body 2 when v_rel·n < 0.
  if (!(v_n < 0.0)) return refuse(ImpactStatus::NotClosing, &out);

  // 4·det/tr² = 4·λ1·λ2/(λ1+λ2)² ∈ (0, 1] measures how far K is from singular, independent of the
  // units of mass and length.
  const double det = K(0, 0) * K(1, 1) - K(0, 1) * K(0, 1);
  const double tr = K(0, 0) + K(1, 1);
  if (!(4.0 * det > def.singular_K_rcond * tr * tr) || !finite(det)) {
    return refuse(ImpactStatus::SingularK, &out);
  }
  Mat2 K_inv;
  K_inv << K(1, 1), -K(0, 1), -K(1, 0), K(0, 0);
  K_inv /= det;

  const double e = def.restitution;
  const double one_plus_e = 1.0 + e;

  // Brach's full impact: separation with n·v_rel,f = −e·(n·v_rel,i) and t·v_rel,f = 0, i.e.
  //   K·P = −(1+e)·(v_rel·n)·n − (v_rel·t)·t,
  // whose ratio μ0 = P_t/P_n is the critical impulse ratio.
  const Vec2 P_full = K_inv * (-one_plus_e * v_n * n - v_t * t);
  const double Pn_full = P_full.dot(n);
  const double Pt_full = P_full.dot(t);
  if (Pn_full > 0.0) out.critical_ratio = Pt_full / Pn_full;

  // With P = P_n·(n + μ·t) the normal restitution condition alone, n·(v_rel,i + K·P) = −e·n·v_rel,i,
  // gives P_n = −(1+e)·(n·v_rel,i)/(nᵀK(n + μ·t)). The numerator is > 0 for a closing contact, so
  // a compressive impulse exists iff the denominator is > 0.
  const Vec2 Kn = K * n;
  const auto restitution_impulse = [&](double mu, Vec2& P) {
    const double denom = n.dot(Kn) + mu * t.dot(Kn);
    if (!(denom > 0.0)) return false;
    P = (-one_plus_e * v_n / denom) * (n + mu * t);
    return true;
  };

  Vec2 P = Vec2::Zero();
  switch (def.model) {
    case ImpactModel::GivenRatio: {
      double mu = def.impulse_ratio;
      if (std::abs(mu) > def.friction_cap) {
        mu = std::copysign(def.friction_cap, mu);
        out.sliding = true;
      }
      if (!restitution_impulse(mu, P)) return refuse(ImpactStatus::TensileImpulse, &out);
      break;
    }
    case ImpactModel::FullImpact: {
      if (Pn_full > 0.0 && std::abs(Pt_full) <= def.friction_cap * Pn_full) {
        P = P_full;  // |μ0| <= μ_cap: the contact sticks
        break;
      }
      // Sliding impact (Brach; Kudlich–Slibar): |μ0| > μ_cap, so P_t = μ_cap·sign(μ0)·P_n with P_n
      // from the normal restitution condition. When the full-impact solution is itself tensile
      // (P_n <= 0: μ0 has passed through ±∞) the sign is that of its P_t, which is sign(μ0) on the
      // compressive side and continuous across P_n = 0. With no friction cap there is no sliding
      // solution to fall back on.
      if (!finite(def.friction_cap)) return refuse(ImpactStatus::TensileImpulse, &out);
      out.sliding = true;
      if (!restitution_impulse(std::copysign(def.friction_cap, Pt_full), P)) {
        return refuse(ImpactStatus::TensileImpulse, &out);
      }
      break;
    }
    case ImpactModel::Isotropic: {
      // The paper's restitution (eq. 98) along every direction: v_rel,f = −ε·v_rel,i, so
      // K·P = v_rel,f − v_rel,i = −(1+ε)·v_rel,i.
      P = -one_plus_e * (K_inv * v_i);
      if (!(P.dot(n) > 0.0)) return refuse(ImpactStatus::TensileImpulse, &out);
      break;
    }
  }

  out.impulse_W_ns = P;
  out.impulse_n_ns = P.dot(n);
  out.impulse_t_ns = P.dot(t);
  if (!(out.impulse_n_ns > 0.0)) return refuse(ImpactStatus::TensileImpulse, &out);
  out.impulse_ratio = out.impulse_t_ns / out.impulse_n_ns;

  // eq. (96): v_rel,f = v_rel,i + K·P.
  out.v_rel_separation_W_mps = v_i + K * P;
  out.separation_n_mps = out.v_rel_separation_W_mps.dot(n);
  out.separation_t_mps = out.v_rel_separation_W_mps.dot(t);

  // Kinetic-energy change. Body 1: ΔT_1 = m_1·v_1·Δv_1 + ½m_1|Δv_1|² + I_1·ω_1·Δω_1 + ½I_1·Δω_1²
  // = (v_1 + ω_1 × r_1)·P + ½·Pᵀ K_1 P, using ω·(r × P) = (ω × r)·P; body 2 likewise with −P.
  // The sum is ΔT = v_rel,i·P + ½·Pᵀ K P = P·(v_rel,i + v_rel,f)/2. This is exact and does not
  // difference large kinetic energies (which depend on the frame; the loss does not).
  out.energy_lost_J = -0.5 * P.dot(v_i + out.v_rel_separation_W_mps);
  if (out.energy_lost_J < -kEnergyGainTolerance * std::abs(P.dot(v_i))) {
    return refuse(ImpactStatus::EnergyGain, &out);
  }

  out.body_1 = body_outcome(P, r1, inv_m1, inv_I1, in.state_1);
  out.body_2 = body_outcome(-P, r2, inv_m2, inv_I2, in.state_2);

  // EES split (impulse.h): equal force through linear crush springs in series, E_1/E_2 = k_2/k_1.
  const double loss = std::max(out.energy_lost_J, 0.0);  // a rounding-level negative loss is zero
  if (fixed_2) {
    out.body_1.energy_J = loss;
    out.body_2.energy_J = 0.0;
  } else {
    out.body_1.energy_J = def.energy_share_1 * loss;
    out.body_2.energy_J = (1.0 - def.energy_share_1) * loss;
    out.body_2.ees_mps = std::sqrt(2.0 * out.body_2.energy_J * inv_m2);
  }
  out.body_1.ees_mps = std::sqrt(2.0 * out.body_1.energy_J * inv_m1);

  if (!result_finite(out)) return refuse(ImpactStatus::Overflow);
  return out;
}

}  // namespace crashfit::sim

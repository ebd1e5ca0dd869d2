#pragma once
// Planar rigid-body impulse-momentum collision of two vehicles, or of a vehicle and a fixed
// obstacle: the instantaneous-impact model of Brach ("Mechanical Impact Dynamics", Wiley 1991;
// planar impact mechanics, SAE 2003-01-0488), in the Kudlich–Slibar form that PC-Crash uses
// (Steffan & Moser, SAE 960886), plus the isotropic restitution of the reference paper
// (Scurlock, Rich & Poe, eqs. 56-101 and 98). Plain data in, plain data out, SI units, the
// frames and signs of CONVENTIONS.md:
//   - earth frame W: X, Y horizontal, Z down; heading ψ from X towards Y; yaw rate ω positive
//     clockwise seen from above;
//   - vehicle frame B: origin at the CG, x forward, y right; a vector in B is Rot(ψ)ᵀ times the
//     same vector in W, Rot(ψ) = [[cos ψ, −sin ψ], [sin ψ, cos ψ]];
//   - planar cross product a × b = a_x·b_y − a_y·b_x, and ω × r = ω·(−r_y, r_x) (eqs. 63, 66).
//
// Contact sign convention. The contact normal n points from body 2 into body 1: it is the
// direction of the normal impulse on body 1. The tangent is t = (−n_y, n_x) (n turned +90°, from
// X towards Y). The impulse on body 1 is P = P_n·n + P_t·t and body 2 receives −P. With
// v_rel = v_1,P − v_2,P (eq. 95) the bodies approach when v_rel·n < 0, and a compressive impulse
// has P_n > 0.
//
// solve_impact() allocates nothing (fixed-size Eigen types only), never throws, and never returns
// inf or NaN: a physical or numerical refusal is a status.
#include <limits>
#include <optional>

#include "geom/frames.h"
#include "scenario/choices.h"

namespace crashfit::sim {

using geom::Mat2;
using geom::Vec2;
// The value of a field that has no default and must be given (geom/frames.h): a NaN, so a field
// left unset is refused (status NonFiniteInput) rather than silently taken as some number.
using geom::kUnset;

// How far |n| may be from 1 (|n|² − 1, dimensionless) before the normal is refused. The solver
// does not normalise the normal itself: a wrong vector is the caller's error to see.
inline constexpr double kUnitNormalTolerance = 1e-9;

enum class BodyType {
  Vehicle,        // finite mass and yaw inertia
  FixedObstacle,  // infinite mass and inertia: 1/m = 1/I = 0, at rest; only body 2 may be one
};

// Physical parameters of one body. Mass and inertia have no default (kUnset); a fixed obstacle
// ignores them.
struct BodyParams {
  BodyType type = BodyType::Vehicle;
  double mass_kg = kUnset;           // m > 0
  double yaw_inertia_kgm2 = kUnset;  // I > 0, about the vertical axis through the CG
};

// State of one body at the instant of impact. No defaults. A fixed obstacle must have v_W = 0 and
// ω = 0; its position and heading only place its frame B (for the outputs in B).
struct BodyState {
  Vec2 r_W_m = Vec2::Constant(kUnset);    // CG position, W
  double heading_rad = kUnset;            // ψ, from X towards Y
  Vec2 v_W_mps = Vec2::Constant(kUnset);  // CG velocity, W
  double yaw_rate_radps = kUnset;         // ω, positive clockwise seen from above
};

// The contact: impact point (impulse centroid) and normal, both in W. No defaults.
struct Contact {
  Vec2 p_W_m = Vec2::Constant(kUnset);  // impact point P, W
  Vec2 n_W = Vec2::Constant(kUnset);    // unit normal from body 2 into body 1, W
};

struct ImpactInput {
  BodyParams body_1;
  BodyState state_1;
  BodyParams body_2;  // may be a fixed obstacle
  BodyState state_2;
  Contact contact;
};

// The impulse models (the enumeration is the scenario's choice, scenario/choices.h):
//   GivenRatio (1a): Brach / Kudlich–Slibar with a given impulse ratio μ = P_t/P_n: Newton's
//     (kinematic) restitution e on the normal, n·v_rel,f = −e·n·v_rel,i, fixes P_n. |μ| is limited
//     to μ_cap.
//   FullImpact (1b): Brach / Kudlich–Slibar full impact: the ratio is the critical one, μ0, that
//     leaves no tangential relative velocity at separation; when |μ0| > μ_cap the impact slides
//     with μ = ±μ_cap (the sign of the full-impact P_t) and P_n from the normal restitution alone.
//     Kinematic restitution does not guarantee an energy loss when the impact is eccentric: the
//     full impact loses ½·v_iᵀK⁻¹v_i − ½·e²·(v_i·n)²·nᵀK⁻¹n, which can be negative for a large e
//     with strong normal–tangential coupling in K. Such an impact is refused (EnergyGain).
//   Isotropic: the paper's isotropic restitution: v_rel,f = −ε·v_rel,i as a vector, so eq. (98)
//     holds along any direction, in particular along Δv̂1, and eq. (101) holds. No friction limit
//     applies.
using scenario::ImpactModel;

// Model parameters (not physical data of the bodies).
struct ImpactSpec {
  ImpactModel model = ImpactModel::FullImpact;
  double restitution = kUnset;    // e (models 1a, 1b) or ε (isotropic), in [0, 1]
  double impulse_ratio = kUnset;  // μ = P_t/P_n, signed (GivenRatio only; ignored otherwise)
  // Inter-vehicle friction μ_cap >= 0 (may be +inf). Models 1a and 1b: when the ratio exceeds it,
  // P_t = μ_cap·sign·P_n and the impact is "sliding". Ignored by the isotropic model.
  double friction_cap = std::numeric_limits<double>::infinity();
  // Share of the kinetic-energy loss assigned to body 1's deformation, in [0, 1] (EES split rule,
  // see ImpactResult). Ignored with a fixed obstacle (body 1 then takes all of it).
  double energy_share_1 = 0.5;
  // K is refused as singular when 4·det K/(tr K)² (= 4·λ1·λ2/(λ1+λ2)², about 4/cond K) is at or
  // below this. Dimensionless.
  double singular_K_rcond = 1e-12;
};

// The defaults, each with its unit:
//   model = FullImpact (Brach's full impact: no tangential slip at separation unless the
//     friction cap limits the tangential impulse);
//   restitution: no default (kUnset) — it is evidence of the case (the paper uses 5-25 % from
//     staged tests of similar severity), dimensionless;
//   impulse_ratio: no default (kUnset), dimensionless; only GivenRatio reads it;
//   friction_cap = +inf (dimensionless): no cap, Brach's full impact as published;
//   energy_share_1 = 0.5 (dimensionless): equal crush stiffness of the two bodies;
//   singular_K_rcond = 1e-12 (dimensionless): with cond K above ~4e12 fewer than ~4 significant
//     digits of the impulse survive double-precision rounding.
// They are the in-class values: ImpactSpec{} equals impact_defaults() (the unset fields are NaN).
ImpactSpec impact_defaults();

enum class ImpactStatus {
  Ok,
  NonFiniteInput,  // a NaN or inf among the inputs that are read (kUnset included)
  InvalidInput,    // m or I <= 0, |n| ≠ 1, e ∉ [0, 1], μ_cap < 0, share ∉ [0, 1], body 1 fixed,
                   // a fixed obstacle that moves
  NotClosing,      // v_rel·n >= 0: the bodies are not approaching at P
  TensileImpulse,  // the model's normal impulse is P_n <= 0 (no compressive solution)
  SingularK,       // K too ill-conditioned to invert (ImpactSpec::singular_K_rcond)
  EnergyGain,      // the impulse would create kinetic energy: a given ratio μ of the wrong sign
                   // or size, or kinematic restitution with a large e (see ImpactModel)
  Overflow,        // a result was not finite (only reachable with absurd magnitudes)
};

// A short lower-case name for reports and logs, e.g. "not closing".
const char* status_name(ImpactStatus s);

// One body's share of the outcome.
struct BodyImpact {
  Vec2 impulse_W_ns = Vec2::Zero();  // impulse acting on this body, W (P for body 1, −P for 2)
  Vec2 impulse_B_ns = Vec2::Zero();  // the same in the body's own frame B
  Vec2 dv_W_mps = Vec2::Zero();      // Δv of the CG, W (eq. 57: Δv = J/m)
  Vec2 dv_B_mps = Vec2::Zero();      // the same in B
  double dyaw_rate_radps = 0;        // Δω (eq. 61: Δω = (r × J)/I)
  // PDOF: direction of the impulse on this body in its own frame, from +x towards +y, atan2,
  // in (−π, π] (eq. 84).
  double pdof_rad = 0;
  int pdof_clock = 0;                    // the same as a clock hour 1..12 (geom::pdof_clock)
  Vec2 v_W_post_mps = Vec2::Zero();      // CG velocity after the impact, W
  double yaw_rate_post_radps = 0;        // ω after the impact
  double energy_J = 0;                   // the share of the energy loss assigned to this body
  double ees_mps = 0;                    // EES = sqrt(2·energy_J/m); 0 for a fixed obstacle
};

// The outcome. When status is not Ok every field keeps its zero default, except the closing
// velocity (v_rel_closing_W_mps, closing_n_mps, closing_t_mps), which is filled whenever the
// inputs were valid.
struct ImpactResult {
  ImpactStatus status = ImpactStatus::Ok;
  Vec2 impulse_W_ns = Vec2::Zero();  // P, the impulse on body 1, W
  double impulse_n_ns = 0;           // P_n = P·n (> 0 when Ok)
  double impulse_t_ns = 0;           // P_t = P·t
  double impulse_ratio = 0;          // P_t/P_n as applied
  // μ0, the ratio of Brach's full impact with the same e: the K·P = −(1+e)·(v_rel·n)·n −
  // (v_rel·t)·t solution. Computed for every model; nullopt when that solution has P_n <= 0.
  std::optional<double> critical_ratio;
  bool sliding = false;  // models 1a, 1b: the ratio was limited to ±friction_cap
  // Relative velocity at P of body 1 with respect to body 2 (eqs. 95-96), W, and its components
  // along n and t. Closing: before the impact (closing_n_mps < 0); separation: after.
  Vec2 v_rel_closing_W_mps = Vec2::Zero();
  double closing_n_mps = 0;
  double closing_t_mps = 0;
  Vec2 v_rel_separation_W_mps = Vec2::Zero();
  double separation_n_mps = 0;
  double separation_t_mps = 0;
  // Kinetic energy lost (translational and yaw), J: −P·(v_rel,i + v_rel,f)/2. It includes what
  // inter-vehicle sliding dissipates; the EES split below attributes all of it to deformation.
  double energy_lost_J = 0;
  // EES split rule: equal force through linear crush springs in series, the two-mass spring model
  // of a collision (Emori, "Analytical Approach to Automobile Collisions", SAE 680016). The same
  // contact force F acts on both bodies (Newton's third law), so at maximum crush each stores
  // E_k = F²/(2·k_k), and E_1/E_2 = k_2/k_1 (for the energy lost too if both unload alike):
  // energy_share_1 = k_2/(k_1 + k_2), 0.5 for equal stiffness. With a fixed obstacle body 1 takes
  // all of the loss (the EES definition: the speed of a rigid-barrier impact that absorbs the same
  // energy). EES_k = sqrt(2·E_k/m_k).
  BodyImpact body_1;
  BodyImpact body_2;
};

// One impact. See the file comment for signs; see ImpactModel for the physics of each model.
ImpactResult solve_impact(const ImpactInput& in, const ImpactSpec& def);

}  // namespace crashfit::sim

#pragma once
// Planar motion of one vehicle from its post-impact state to rest under tire forces, integrated
// by CVODE (SUNDIALS), in the style of EDSMAC (McHenry) and PC-Crash (Steffan & Moser, SAE
// 960886): a rigid body in the road plane with four wheels, each pushed by the road with the
// force of tire::tire_force at its contact patch.
//
// Model/data split (as MuJoCo's mjModel/mjData): TrajectoryModel holds the parameters and does
// not change during a run; the continuous state is a TrajectoryState vector; the only discrete
// state is the friction coefficient at each wheel (WheelMu), which changes only at a root of the
// zone-boundary functions. trajectory_rhs() is a pure function of (model, wheel μ, state): no
// globals, no heap allocation, never NaN for finite input, and no exception of its own.
// simulate_trajectory() never throws for a numerical failure: it returns a status.
//
// Frames and signs (CONVENTIONS.md): earth frame W (X, Y, Z down), heading ψ from X towards Y,
// yaw rate ω positive clockwise seen from above; vehicle frame B at the CG, x forward, y right;
// Rot(ψ) = [[cos ψ, −sin ψ], [sin ψ, cos ψ]] takes B components to W components.
//
// State choice. The state is y = (X, Y, ψ, v_X, v_Y, ω, s): CG position and velocity in the EARTH
// frame, heading, yaw rate, and the CG path length s (ds/dt = |v|, integrated with the motion so
// that the reported length has the integrator's accuracy). With earth-frame velocities the
// equations are m·dv_W/dt = Rot(ψ)·F_B, I·dω/dt = M_z (Newton–Euler about the CG, no Coriolis
// terms), positions integrate velocities directly, and the speed that the rest test looks at is
// |v_W|, the same in any frame. ψ is not wrapped, so ψ(t) − ψ(0) is the total (unwrapped)
// rotation. (Inside simulate_trajectory CVODE integrates the same state expressed in the start
// frame — positions from the initial CG position, velocities in the initial vehicle axes, ψ − ψ0
// — so that its relative tolerance acts on distance travelled and rotation, not on wherever the
// scene's origin happens to be; see sim/src/trajectory.cpp.)
#include <Eigen/Core>
#include <array>
#include <numbers>
#include <string>
#include <vector>

#include "geom/frames.h"
#include "tire/tire.h"
#include "vehicle/wheels.h"

namespace crashfit::sim {

using geom::kUnset;
using geom::Vec2;

inline constexpr int kTrajectoryStateSize = 7;
using TrajectoryState = Eigen::Matrix<double, kTrajectoryStateSize, 1>;
// Indices into TrajectoryState.
enum TrajectoryStateIndex : int {
  kStateX = 0,        // X of the CG, m
  kStateY = 1,        // Y of the CG, m
  kStateHeading = 2,  // ψ, rad, unwrapped
  kStateVX = 3,       // v_X, m/s
  kStateVY = 4,       // v_Y, m/s
  kStateYawRate = 5,  // ω, rad/s
  kStatePath = 6,     // s, CG path length since t = 0, m
};

// The friction coefficient at each wheel's contact patch (vehicle::Wheel order).
using WheelMu = std::array<double, vehicle::kWheelCount>;

// A patch of road with its own friction: a simple polygon (convex or not, either winding, not
// self-intersecting, at least 3 vertices) in W. A wheel uses the μ of the zone its contact point
// lies in; where zones overlap, the one listed last wins; outside all zones, Road::mu.
struct FrictionZone {
  std::string name;  // for messages and reports, e.g. "grass verge"
  std::vector<Vec2> polygon_W_m;
  double mu = kUnset;  // no default: evidence of the case
};

struct Road {
  double mu = kUnset;  // the road's friction coefficient outside every zone; no default
  std::vector<FrictionZone> zones;
};

enum class TrajectoryMethod {
  // Variable-order Adams–Moulton (orders 1-12) with fixed-point (functional) iteration: no
  // Jacobian. The default, because the problem is not stiff where it is integrated: the fast
  // time scales are the tire regularisation ε/(μ·g) ≈ 1.4 ms, reached only at slip speeds near
  // ε, below the rest threshold where the run stops, and the turning of the slip direction,
  // |v_patch|/(μ·g), which the solution itself has to resolve. On three spin-outs at the default
  // tolerances Adams took 10-25 % fewer RHS evaluations and 15-35 % fewer steps than BDF, with no
  // Jacobian or linear solve per step, at similar accuracy. The exception is a wheel that stops
  // sliding while the body still turns about it: its patch speed stays below ε and the problem is
  // stiff there. The IPTM Chevy with all wheels locked pivots so for 0.35 s of its 0.93 s, and
  // BDF takes 273 steps against Adams' 483 (but Adams is faster on the bundled wheels, the Buick
  // and the spin-outs; docs/performance.md, "Trajectory").
  Adams,
  // Variable-order BDF (orders 1-5), Newton iteration with a dense 7x7 linear solver and a
  // difference-quotient Jacobian. For stiff settings (a very small tire slip-speed scale).
  Bdf,
};
// The method's name as the reports print it ("Adams", "BDF") and as JSON records it ("adams", "bdf").
const char* method_title(TrajectoryMethod m);
const char* method_name(TrajectoryMethod m);

// Solver and model options (not physical data). The defaults are trajectory_defaults().
struct TrajectoryDef {
  double rtol = 1e-8;
  double atol = 1e-8;
  double t_max_s = 30.0;
  double output_interval_s = 0.01;
  double max_step_s = 0.02;
  double rest_speed_mps = 0.02;
  double rest_yaw_rate_radps = 0.2 * std::numbers::pi / 180.0;
  long max_steps = 20000;
  TrajectoryMethod method = TrajectoryMethod::Adams;
  int max_order = 0;  // CVODE's maximum order; 0 = CVODE's own (12 for Adams, 5 for BDF)
  bool record_steps = false;
  bool record_path = true;
  vehicle::LoadTransfer load_transfer = vehicle::LoadTransfer::Static;
  double load_transfer_tolerance = 1e-9;
  int load_transfer_max_iterations = 30;
};

// The defaults, each with its unit and reason:
//   rtol = 1e-8 (dimensionless), atol = 1e-8 (m, rad, m/s, rad/s and m for the seven state
//     components alike): CVODE's local error test. The linear-saturating tire is only continuous,
//     not smooth, for rolling wheels (kinks at α = α_max, at the friction circle and at v_x = 0),
//     and a multistep method's error estimate sees a kink late; with rolling wheels the rest
//     position then converges slowly and unevenly in the tolerance (measured on a spin-out with
//     free-rolling rear wheels: 1.8 mm at rtol 1e-6, 0.27 mm at 1e-7, 3 µm at 1e-8). With all
//     wheels locked the right-hand side is smooth and 1e-8 gives 0.1 µm. rtol 1e-8 costs about
//     40 % more steps than 1e-6, and keeps the integration noise of the rest pose far below what
//     an optimiser's finite differences or a Monte Carlo spread resolve;
//   t_max_s = 30 s: a spin-out on a dry road stops within a few seconds (a 100 km/h locked slide
//     at μ = 0.7 takes 4 s), so 30 s means the vehicle coasts on free-rolling wheels; reaching it
//     is status TimeLimit, not an error;
//   output_interval_s = 0.01 s: path samples for pictures and the comparison with video, taken
//     from CVODE's interpolant; the integrator's steps do not depend on it;
//   max_step_s = 0.02 s, used only when the road has friction zones: the zone-boundary roots are
//     looked for at the ends of each internal step, so a wheel could cross a zone and leave it
//     again unseen within one step; at 30 m/s a 0.02 s step is 0.6 m, narrower than any friction
//     zone of interest (a verge, a patch of gravel). 0 = no limit;
//   rest_speed_mps = 0.02 m/s and rest_yaw_rate_radps = 0.2 deg/s: the vehicle is declared at rest
//     (and held there) when both |v| and |ω| are below them. They sit at twice the tire's
//     regularisation scale (tire_defaults().slip_speed_scale_mps = 0.01 m/s: below it the forces
//     fade to zero with the slip speed, so the regularised model would only creep towards rest
//     forever; at 2ε a sliding tire still gives 89 % of μ·Fz), while what is left at the threshold
//     is negligible: a locked slide at μ·g = 7.4 m/s² has v²/(2μg) = 0.03 mm and v/(μg) = 2.7 ms to
//     go; 0.2 deg/s at 1.5 m from the CG is 5 mm/s of patch speed, and I·ω²/(2M) of a car is
//     below 0.0001 deg. A model with a larger tire.slip_speed_scale_mps needs larger thresholds;
//   max_steps = 20000: the budget of CVODE internal steps for the whole trajectory (a spin-out
//     to rest takes 100-500); when it is used up CVODE itself is asked for one more step with its
//     per-call limit set to 1, and stops with CV_TOO_MUCH_WORK (status SolverFailure) unless that
//     step reaches rest or t_max;
//   method = Adams (see TrajectoryMethod); max_order = 0 (CVODE's own);
//   record_steps = false: TrajectoryResult::step_samples stays empty unless asked for (it holds
//     the state at every internal step, for checking the integrator, not for reports);
//   record_path = true: the output samples (TrajectoryResult::path) for pictures, the secondary
//     contacts and the targets on the path. A caller that needs only the end (a rest pose) sets
//     it false: the run then takes no samples, and after the first run on a thread it allocates
//     nothing. The steps, and so the end, do not depend on it;
//   load_transfer = Static (the CG height is often unknown; QuasiStatic needs it);
//   load_transfer_tolerance = 1e-9 (dimensionless, of m·g) and load_transfer_max_iterations = 30:
//     the quasi-static loads are the fixed point of loads -> tire forces -> CG acceleration ->
//     loads (see trajectory_forces()); it contracts with a factor of about μ·h/track or less
//     (0.15 measured on a car sliding at 20 m/s), so 1e-9 takes some 10-12 iterations, and 30 is
//     only reached if it does not converge.
TrajectoryDef trajectory_defaults();

// Everything a trajectory depends on except the initial state.
struct TrajectoryModel {
  double mass_kg = kUnset;           // m > 0; must equal wheels.mass_kg
  double yaw_inertia_kgm2 = kUnset;  // I > 0, about the vertical axis through the CG
  // Contact points in B, static loads and the geometry the load transfer uses.
  vehicle::WheelLayout wheels;
  // What each wheel does (vehicle::Wheel order). A Gone wheel gives no tire force; its static
  // load is not moved to the other three here (the layout's static_load_N is used as given, so a
  // caller that wants the corner carried elsewhere sets those loads).
  std::array<tire::WheelParams, vehicle::kWheelCount> wheel_params{};
  tire::TireDef tire = tire::tire_defaults();
  Road road;
  TrajectoryDef def = trajectory_defaults();
};

// The state from a pose and a velocity given in the vehicle frame (as the impulse model and the
// EDR give it): v_W = Rot(ψ)·v_B. Path length 0.
TrajectoryState initial_state(const Vec2& r_W_m, double heading_rad, const Vec2& v_B_mps, double yaw_rate_radps);

// What the road does to the vehicle in a state: per-wheel normal loads, patch velocities and
// forces (all in B), their resultant and moment, and the CG acceleration. No allocation.
struct TrajectoryForces {
  std::array<double, vehicle::kWheelCount> normal_load_N{};
  std::array<Vec2, vehicle::kWheelCount> v_patch_B_mps{};  // v_B + ω × r_BT
  std::array<Vec2, vehicle::kWheelCount> force_B_N{};      // road on wheel, B
  Vec2 total_force_B_N = Vec2::Zero();
  double moment_Nm = 0.0;  // Σ r_BT × F (z down: positive clockwise seen from above)
  Vec2 a_B_mps2 = Vec2::Zero();
  int load_iterations = 0;  // fixed-point iterations of the quasi-static loads (0 for Static)
};

// The forces. Each patch velocity is v_B + ω × r_BT (eq. 63 of the paper: ω × r = ω·(−r_y, r_x)),
// turned into the wheel frame T by the wheel's steer angle; tire::tire_force gives the road's
// force on the wheel in T, turned back to B. With LoadTransfer::QuasiStatic the normal loads are
// the fixed point Fz = wheel_loads(a_B(Fz)), a_B(Fz) = ΣF(Fz)/m, by iteration from the static
// loads (an algebraic, quasi-static step: the loads follow the acceleration of the same instant,
// not a lagged one, so the right-hand side stays a function of the state alone).
TrajectoryForces trajectory_forces(const TrajectoryModel& model, const WheelMu& mu, const TrajectoryState& y);

// dy/dt: (v_X, v_Y, ω, Rot(ψ)·F_B/m, M/I, |v|). No allocation; throws nothing of its own (an
// exception from tire::tire_force passes through, and simulate_trajectory() turns it into a
// SolverFailure).
TrajectoryState trajectory_rhs(const TrajectoryModel& model, const WheelMu& mu, const TrajectoryState& y);

// The rest function: max(|v|/rest_speed, |ω|/rest_yaw_rate) − 1. Continuous; it falls through 0
// when speed and yaw rate are both below their thresholds.
double rest_function(const TrajectoryDef& def, const TrajectoryState& y) noexcept;

// Contact point of wheel i in W in state y.
Vec2 wheel_contact_W(const TrajectoryModel& model, int wheel, const TrajectoryState& y) noexcept;

// The μ under each wheel in state y, by point-in-polygon (geom::signed_distance <= 0: a point on a
// boundary counts as inside).
// simulate_trajectory() uses it at the start only, and afterwards switches μ at the roots; a
// fixed-step integrator may call it every step.
WheelMu wheel_mu(const TrajectoryModel& model, const TrajectoryState& y) noexcept;

enum class TrajectoryStatus {
  AtRest,         // the rest root was reached; the vehicle is held at rest from then on
  TimeLimit,      // t_max_s was reached while still moving
  SolverFailure,  // CVODE returned an error flag (TrajectoryResult::cvode_flag and its name)
  InvalidInput,   // the model or initial state is not usable (TrajectoryResult::message says why)
};

// "at rest", "time limit", "solver failure", "invalid input".
const char* status_name(TrajectoryStatus s);

struct PathSample {
  double t_s = 0.0;
  Vec2 r_W_m = Vec2::Zero();  // CG
  double heading_rad = 0.0;   // unwrapped
  Vec2 v_W_mps = Vec2::Zero();
  double yaw_rate_radps = 0.0;
  double path_length_m = 0.0;  // CG path length since t = 0
};

struct TrajectoryResult {
  TrajectoryStatus status = TrajectoryStatus::InvalidInput;
  // For SolverFailure: CVODE's return flag (e.g. −1), its name from CVodeGetReturnFlagName (e.g.
  // "CV_TOO_MUCH_WORK") and CVODE's own error message. Otherwise 0 and empty.
  int cvode_flag = 0;
  std::string cvode_flag_name;
  std::string message;
  // Samples at t = 0, Δt, 2Δt, ... (Δt = def.output_interval_s) up to the end, and one at the
  // end itself (rest, time limit or failure) unless it falls on an output time. Empty when
  // def.record_path is false.
  std::vector<PathSample> path;
  // With def.record_steps: the state at the end of every internal CVODE step and at every root
  // (zone crossing, rest), in time order. Empty otherwise.
  std::vector<PathSample> step_samples;
  // The last state: at rest (velocities zero) for AtRest; the state reached for the others.
  PathSample end;
  double time_to_rest_s = 0.0;  // the time of `end`
  Vec2 rest_position_W_m = Vec2::Zero();
  double rest_heading_rad = 0.0;     // unwrapped
  double path_length_m = 0.0;        // CG path length
  double total_rotation_rad = 0.0;   // ψ(end) − ψ(0), unwrapped, positive clockwise from above
  double cg_displacement_m = 0.0;    // |r(end) − r(0)|
  long rhs_evaluations = 0;          // every call of the right-hand side (difference-quotient
                                     // Jacobians included)
  long steps = 0;                    // CVODE internal steps
  int zone_crossings = 0;            // wheel entries into and exits from friction zones
  int solver_restarts = 0;           // CVodeReInit calls (one per zone-boundary root)
};

// Integrates from `initial` (a state with path length 0, e.g. from initial_state()) to rest, the
// time limit or a solver failure. Never throws for a numerical failure and never returns NaN: a
// failure is a status, with the last finite state in `end`. Each thread keeps its CVODE objects
// from one run to the next (re-initialised, with the same results as new ones), so runs on
// different threads are independent and a run's result does not depend on the runs before it.
TrajectoryResult simulate_trajectory(const TrajectoryModel& model, const TrajectoryState& initial);

}  // namespace crashfit::sim

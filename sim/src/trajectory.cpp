// The trajectory to rest: Newton–Euler equations of a rigid vehicle in the road plane under the
// four tire forces (McHenry's EDSMAC; Steffan & Moser, SAE 960886, as in PC-Crash), integrated by
// CVODE with root finding for rest and for the friction-zone boundaries. See trajectory.h for the
// frames, the state and the defaults.
//
// Equations (earth-frame velocities, so no Coriolis terms):
//   dr_W/dt = v_W,  dψ/dt = ω,  m·dv_W/dt = Rot(ψ)·Σ F_B,i,  I·dω/dt = Σ r_BT,i × F_B,i,
//   ds/dt = |v_W|,
// with the planar cross product a × b = a_x·b_y − a_y·b_x (z down, eq. 66 of the paper).
#include "sim/trajectory.h"

#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "geom/polygon.h"
#include "cvode_session.h"
#include "fast_nvector.h"

namespace crashfit::sim {
namespace {

using vehicle::kWheelCount;

using geom::cross;
using geom::omega_cross;  // eq. (63) of the paper
using geom::Rot;
using geom::rotate;
using geom::unrotate;

constexpr double kG = geom::kStandardGravity_mps2;

using geom::finite;

// The forces for given normal loads (one pass of the load fixed point).
void forces_for_loads(const TrajectoryModel& model, const WheelMu& mu, TrajectoryForces& f) {
  f.total_force_B_N = Vec2::Zero();
  f.moment_Nm = 0.0;
  for (int i = 0; i < kWheelCount; ++i) {
    const tire::WheelParams& w = model.wheel_params[i];
    // The wheel frame T is B turned by the steer angle δ: v_T = Rot(δ)ᵀ·v_B, F_B = Rot(δ)·F_T.
    const Rot steer = w.steer_rad == 0.0 ? Rot{} : geom::rot(w.steer_rad);
    tire::TireInput in;
    in.v_patch_T_mps = unrotate(steer, f.v_patch_B_mps[i]);
    in.normal_load_N = f.normal_load_N[i];
    in.mu = mu[i];
    const Vec2 F_B = rotate(steer, tire::tire_force(model.tire, w, in));
    f.force_B_N[i] = F_B;
    f.total_force_B_N += F_B;
    f.moment_Nm += cross(model.wheels.r_BT_m[i], F_B);
  }
  f.a_B_mps2 = f.total_force_B_N / model.mass_kg;
}


// State vector <-> N_Vector, without copies.
Eigen::Map<TrajectoryState> as_state(N_Vector v) { return Eigen::Map<TrajectoryState>(N_VGetArrayPointer(v)); }

PathSample sample_of(double t, const TrajectoryState& y, double s0) {
  PathSample p;
  p.t_s = t;
  p.r_W_m = Vec2(y[kStateX], y[kStateY]);
  p.heading_rad = y[kStateHeading];
  p.v_W_mps = Vec2(y[kStateVX], y[kStateVY]);
  p.yaw_rate_radps = y[kStateYawRate];
  p.path_length_m = y[kStatePath] - s0;
  return p;
}

// What the CVODE callbacks see (CVodeSetUserData).
//
// CVODE integrates the state in the start frame S: the earth frame moved to the initial CG
// position and turned to the initial heading, r_W = r0_W + Rot(ψ0)·r_S, v_W = Rot(ψ0)·v_S,
// ψ = ψ0 + ψ_S. Its error test weighs each component with 1/(rtol·|y_i| + atol), so in W the
// relative tolerance would act on |X|, |Y| and |ψ|, which depend on where the scene's origin and
// axes happen to be; in S it acts on the distance travelled and the rotation so far, and the
// accuracy of a run does not change when the scene is moved or turned.
struct Integration {
  const TrajectoryModel* model = nullptr;
  WheelMu mu{};
  int zone_count = 0;
  long rhs_evaluations = 0;
  Vec2 r0_W = Vec2::Zero();   // initial CG position
  double psi0 = 0.0;          // initial heading
  Rot R0;                     // Rot(ψ0)

  TrajectoryState to_world(const TrajectoryState& y_S) const {
    TrajectoryState y;
    const Vec2 r = r0_W + rotate(R0, y_S.head<2>());
    const Vec2 v = rotate(R0, y_S.segment<2>(kStateVX));
    y << r.x(), r.y(), psi0 + y_S[kStateHeading], v.x(), v.y(), y_S[kStateYawRate], y_S[kStatePath];
    return y;
  }
  TrajectoryState to_start(const TrajectoryState& y_W) const {
    TrajectoryState y;
    const Vec2 r = unrotate(R0, y_W.head<2>() - r0_W);
    const Vec2 v = unrotate(R0, y_W.segment<2>(kStateVX));
    y << r.x(), r.y(), y_W[kStateHeading] - psi0, v.x(), v.y(), y_W[kStateYawRate], y_W[kStatePath];
    return y;
  }
  // A time derivative of the W state in S: the vectors turned by −ψ0, the rest unchanged.
  TrajectoryState rate_to_start(const TrajectoryState& d_W) const {
    TrajectoryState d = d_W;
    d.head<2>() = unrotate(R0, d_W.head<2>());
    d.segment<2>(kStateVX) = unrotate(R0, d_W.segment<2>(kStateVX));
    return d;
  }
};

int rhs_callback(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  auto* run = static_cast<Integration*>(user_data);
  ++run->rhs_evaluations;
  try {
    const TrajectoryState d = run->rate_to_start(trajectory_rhs(*run->model, run->mu, run->to_world(as_state(y))));
    // A non-finite derivative is a recoverable failure: CVODE retries with a smaller step, and
    // gives up with CV_REPTD_RHSFUNC_ERR or CV_RHSFUNC_FAIL rather than carrying a NaN on.
    if (!d.allFinite()) return 1;
    as_state(ydot) = d;
    return 0;
  } catch (...) {
    return -1;  // unrecoverable: CVODE returns CV_RHSFUNC_FAIL
  }
}

// g[0]: the rest function; g[1 + w·n + z]: signed distance of wheel w's contact point to zone z.
int root_callback(sunrealtype /*t*/, N_Vector y, sunrealtype* g, void* user_data) {
  const auto* run = static_cast<const Integration*>(user_data);
  const TrajectoryModel& m = *run->model;
  const TrajectoryState ys = run->to_world(as_state(y));
  g[0] = rest_function(m.def, ys);
  if (run->zone_count == 0) return 0;
  for (int w = 0; w < kWheelCount; ++w) {
    const Vec2 p = wheel_contact_W(m, w, ys);
    for (int z = 0; z < run->zone_count; ++z) {
      g[1 + w * run->zone_count + z] = geom::signed_distance(m.road.zones[z].polygon_W_m, p);
    }
  }
  return 0;
}



// Why a model or initial state cannot be integrated, or "" when it can.
std::string invalid_reason(const TrajectoryModel& m, const TrajectoryState& y0) {
  const TrajectoryDef& d = m.def;
  if (!finite(m.mass_kg) || !(m.mass_kg > 0.0)) return "the mass must be finite and > 0";
  if (!finite(m.yaw_inertia_kgm2) || !(m.yaw_inertia_kgm2 > 0.0)) return "the yaw inertia must be finite and > 0";
  if (!(std::abs(m.wheels.mass_kg - m.mass_kg) <= 1e-9 * m.mass_kg)) {
    return "the mass differs from the mass of the wheel layout";
  }
  double load_sum = 0.0;
  for (int i = 0; i < kWheelCount; ++i) {
    if (!finite(m.wheels.r_BT_m[i])) return std::string("the ") + vehicle::wheel_name(i) + " wheel position is not finite";
    if (!finite(m.wheels.static_load_N[i]) || m.wheels.static_load_N[i] < 0.0) {
      return std::string("the ") + vehicle::wheel_name(i) + " static load must be finite and >= 0";
    }
    load_sum += m.wheels.static_load_N[i];
  }
  if (!(std::abs(load_sum - m.mass_kg * kG) <= 1e-6 * m.mass_kg * kG)) return "the static wheel loads do not sum to m*g";
  if (!finite(m.road.mu) || m.road.mu < 0.0) return "the road friction coefficient must be finite and >= 0";
  for (const FrictionZone& z : m.road.zones) {
    if (!finite(z.mu) || z.mu < 0.0) return "friction zone \"" + z.name + "\": mu must be finite and >= 0";
    if (z.polygon_W_m.size() < 3) return "friction zone \"" + z.name + "\": a polygon needs at least 3 vertices";
    for (const Vec2& p : z.polygon_W_m) {
      if (!finite(p)) return "friction zone \"" + z.name + "\": a vertex is not finite";
    }
  }
  if (!(d.rtol > 0.0) || !(d.atol > 0.0) || !finite(d.rtol) || !finite(d.atol)) return "rtol and atol must be > 0";
  if (!(d.t_max_s > 0.0) || !finite(d.t_max_s)) return "t_max must be finite and > 0";
  if (!(d.output_interval_s > 0.0) || !finite(d.output_interval_s)) return "the output interval must be > 0";
  if (!(d.max_step_s >= 0.0)) return "max_step must be >= 0 (0: no limit)";
  if (!(d.rest_speed_mps > 0.0) || !(d.rest_yaw_rate_radps > 0.0)) return "the rest thresholds must be > 0";
  if (d.max_steps < 1) return "max_steps must be >= 1";
  if (d.load_transfer == vehicle::LoadTransfer::QuasiStatic) {
    if (!finite(m.wheels.cg_height_m) || !(m.wheels.cg_height_m > 0.0)) {
      return "the quasi-static load transfer needs a CG height > 0";
    }
    if (!(d.load_transfer_tolerance > 0.0) || d.load_transfer_max_iterations < 1) {
      return "the load transfer needs a tolerance > 0 and at least one iteration";
    }
  }
  if (!y0.allFinite()) return "the initial state is not finite";
  return "";
}

}  // namespace

TrajectoryDef trajectory_defaults() { return TrajectoryDef{}; }

TrajectoryState initial_state(const Vec2& r_W_m, double heading_rad, const Vec2& v_B_mps, double yaw_rate_radps) {
  const Vec2 v_W = geom::to_W(heading_rad, v_B_mps);
  TrajectoryState y;
  y << r_W_m.x(), r_W_m.y(), heading_rad, v_W.x(), v_W.y(), yaw_rate_radps, 0.0;
  return y;
}

namespace {

// trajectory_forces() given c = cos ψ and s = sin ψ.
TrajectoryForces forces_at(const TrajectoryModel& model, const WheelMu& mu, const TrajectoryState& y, const Rot& R) {
  TrajectoryForces f;
  const Vec2 v_B = unrotate(R, Vec2(y[kStateVX], y[kStateVY]));
  const double omega = y[kStateYawRate];
  for (int i = 0; i < kWheelCount; ++i) f.v_patch_B_mps[i] = v_B + omega_cross(omega, model.wheels.r_BT_m[i]);
  f.normal_load_N = model.wheels.static_load_N;
  if (model.def.load_transfer == vehicle::LoadTransfer::Static) {
    forces_for_loads(model, mu, f);
    return f;
  }
  // Quasi-static loads: the fixed point Fz = wheel_loads(ΣF(Fz)/m), iterated from the static
  // loads. The map contracts with a factor of about μ·h/track (a load change ΔFz changes the
  // friction forces by at most μ·ΔFz, hence the acceleration by μ·ΔFz/m, hence the loads by
  // μ·ΔFz·h/track); the clamp at Fz = 0 and the renormalisation keep every iterate bounded.
  const double tolerance = model.def.load_transfer_tolerance * model.mass_kg * kG;
  for (int k = 1;; ++k) {
    forces_for_loads(model, mu, f);
    f.load_iterations = k;
    const std::array<double, kWheelCount> next = vehicle::wheel_loads(model.wheels, f.a_B_mps2);
    double change = 0.0;
    for (int i = 0; i < kWheelCount; ++i) change = std::max(change, std::abs(next[i] - f.normal_load_N[i]));
    if (change <= tolerance || k >= model.def.load_transfer_max_iterations) break;
    f.normal_load_N = next;
  }
  return f;
}

}  // namespace

TrajectoryForces trajectory_forces(const TrajectoryModel& model, const WheelMu& mu, const TrajectoryState& y) {
  return forces_at(model, mu, y, geom::rot(y[kStateHeading]));
}

TrajectoryState trajectory_rhs(const TrajectoryModel& model, const WheelMu& mu, const TrajectoryState& y) {
  const Rot R = geom::rot(y[kStateHeading]);
  const TrajectoryForces f = forces_at(model, mu, y, R);
  const Vec2 a_W = rotate(R, f.a_B_mps2);
  TrajectoryState d;
  d << y[kStateVX], y[kStateVY], y[kStateYawRate], a_W.x(), a_W.y(), f.moment_Nm / model.yaw_inertia_kgm2,
      std::hypot(y[kStateVX], y[kStateVY]);
  return d;
}

double rest_function(const TrajectoryDef& def, const TrajectoryState& y) noexcept {
  const double speed = std::hypot(y[kStateVX], y[kStateVY]);
  return std::max(speed / def.rest_speed_mps, std::abs(y[kStateYawRate]) / def.rest_yaw_rate_radps) - 1.0;
}

Vec2 wheel_contact_W(const TrajectoryModel& model, int wheel, const TrajectoryState& y) noexcept {
  return geom::point_to_W(model.wheels.r_BT_m[wheel], Vec2(y[kStateX], y[kStateY]), y[kStateHeading]);
}

WheelMu wheel_mu(const TrajectoryModel& model, const TrajectoryState& y) noexcept {
  WheelMu mu;
  for (int w = 0; w < kWheelCount; ++w) {
    const Vec2 p = wheel_contact_W(model, w, y);
    mu[w] = model.road.mu;
    for (const FrictionZone& z : model.road.zones) {
      if (geom::signed_distance(z.polygon_W_m, p) <= 0.0) mu[w] = z.mu;
    }
  }
  return mu;
}

const char* method_title(TrajectoryMethod m) {
  switch (m) {
    case TrajectoryMethod::Adams:
      return "Adams";
    case TrajectoryMethod::Bdf:
      return "BDF";
  }
  return "?";
}

const char* method_name(TrajectoryMethod m) {
  switch (m) {
    case TrajectoryMethod::Adams:
      return "adams";
    case TrajectoryMethod::Bdf:
      return "bdf";
  }
  return "?";
}

const char* status_name(TrajectoryStatus s) {
  switch (s) {
    case TrajectoryStatus::AtRest:
      return "at rest";
    case TrajectoryStatus::TimeLimit:
      return "time limit";
    case TrajectoryStatus::SolverFailure:
      return "solver failure";
    case TrajectoryStatus::InvalidInput:
      return "invalid input";
  }
  return "?";
}

namespace {

// The CVODE objects of one thread, kept from one trajectory to the next: a run re-initialises them
// (CVodeReInit) and sets every option it uses again, instead of creating and freeing the SUNDIALS
// context, the CVODE memory, its ~20 vectors and the nonlinear or linear solver for every
// trajectory. A run of the other method (Adams or BDF) or a failed run starts from new objects. The
// zone and root buffers are kept too, so that a run after the first on a thread allocates nothing
// of its own (TrajectoryDef::record_path = false). A fresh CVodeInit and CVodeReInit start the same
// way (step counters, order 1, the initial step from CVODE's own estimate, the first root check),
// so the results are the same bit for bit (`Trajectory.ReusedSessionGivesTheSameResult`).
struct TrajectorySession {
  CvodeSession cv;
  TrajectoryMethod method = TrajectoryMethod::Adams;  // of cv.mem
  int root_count = 0;                                 // given to CVodeRootInit; 0 = not yet
  std::vector<std::uint8_t> inside;
  std::vector<int> roots_found;
  std::vector<int> root_direction;

  void reset() {
    cv.release();
    root_count = 0;
  }
};

TrajectorySession& thread_session() {
  thread_local TrajectorySession session;
  return session;
}

// One run of simulate_trajectory, in named steps: start (the path's first sample, or rest at once),
// set up the zones and CVODE, integrate step by step (output samples, zone crossings, rest), and
// finish (the end sample and the totals) or fail (a CVODE flag). It holds CVODE's user data, so it
// stays where it was made.
struct Simulation {
  const TrajectoryModel& model;
  const TrajectoryDef& def;
  const TrajectoryState& initial;
  const double s0;  // the initial path length
  TrajectoryResult r;
  Integration run;
  TrajectorySession& session;
  CvodeSession& cv;
  // inside[w·n + z]: wheel w is in zone z. From point-in-polygon at the start, then switched by the
  // direction of each boundary root (the signed distance falls through 0 on entry).
  std::vector<std::uint8_t>& inside;
  int root_count = 1;
  std::vector<int>& roots_found;
  long steps_before_restart = 0;  // CVodeReInit resets CVODE's counters
  long next_output = 1;           // the index of the next output sample, at next_output·Δt

  Simulation(const TrajectoryModel& m, const TrajectoryState& y0, TrajectorySession& ts)
      : model(m),
        def(m.def),
        initial(y0),
        s0(y0[kStatePath]),
        session(ts),
        cv(ts.cv),
        inside(ts.inside),
        roots_found(ts.roots_found) {}

  // The end of the run: its sample replaces an output sample at the same time.
  void finish(TrajectoryStatus status, const PathSample& end) {
    r.status = status;
    r.end = end;
    if (def.record_path) {
      if (!r.path.empty() && r.path.back().t_s == end.t_s) r.path.pop_back();  // the end replaces it
      r.path.push_back(end);
    }
    r.time_to_rest_s = end.t_s;
    r.rest_position_W_m = end.r_W_m;
    r.rest_heading_rad = end.heading_rad;
    r.path_length_m = end.path_length_m;
    r.total_rotation_rad = end.heading_rad - initial[kStateHeading];
    r.cg_displacement_m = (end.r_W_m - Vec2(initial[kStateX], initial[kStateY])).norm();
  }

  PathSample at_rest(double t, const TrajectoryState& y) const {
    PathSample p = sample_of(t, y, s0);
    p.v_W_mps = Vec2::Zero();  // held at rest: no creeping under the regularised forces
    p.yaw_rate_radps = 0.0;
    return p;
  }

  void count_work() {
    long nst = 0;
    if (cv.mem) CVodeGetNumSteps(cv.mem, &nst);
    r.steps = steps_before_restart + nst;
    r.rhs_evaluations = run.rhs_evaluations;
  }

  // A CVODE failure: its flag, name and message, and the last finite state as the end.
  void fail(int flag, const TrajectoryState& y, double t) {
    r.cvode_flag = flag;
    r.cvode_flag_name = cvode_flag_name(flag);
    r.message = cv.error_message.empty() ? "CVODE failed" : cv.error_message;
    count_work();
    const PathSample last = y.allFinite() ? sample_of(t, y, s0) : (r.path.empty() ? r.end : r.path.back());
    finish(TrajectoryStatus::SolverFailure, last);
    session.reset();  // the next run starts from new objects, whatever state this one left
  }

  // The first sample; true when the vehicle is at rest already (and the run has finished).
  bool start() {
    if (def.record_path) {
      // A few seconds of samples; longer runs grow the vector as usual.
      r.path.reserve(static_cast<std::size_t>(std::min(def.t_max_s / def.output_interval_s, 1022.0)) + 2);
      r.path.push_back(sample_of(0.0, initial, s0));
    }
    if (rest_function(def, initial) > 0.0) return false;
    finish(TrajectoryStatus::AtRest, at_rest(0.0, initial));
    return true;
  }

  // The start frame, the μ under each wheel and its zone membership.
  void set_up_zones() {
    run.model = &model;
    run.mu = wheel_mu(model, initial);
    run.zone_count = static_cast<int>(model.road.zones.size());
    run.r0_W = Vec2(initial[kStateX], initial[kStateY]);
    run.psi0 = initial[kStateHeading];
    run.R0 = geom::rot(run.psi0);
    inside.assign(static_cast<std::size_t>(kWheelCount * run.zone_count), 0);
    for (int w = 0; w < kWheelCount; ++w) {
      const Vec2 p = wheel_contact_W(model, w, initial);
      for (int z = 0; z < run.zone_count; ++z) {
        inside[w * run.zone_count + z] = geom::signed_distance(model.road.zones[z].polygon_W_m, p) <= 0.0;
      }
    }
    root_count = 1 + kWheelCount * run.zone_count;
    roots_found.assign(static_cast<std::size_t>(root_count), 0);
  }

  // μ from the zone membership: the last listed zone a wheel is in wins.
  void update_mu() {
    for (int w = 0; w < kWheelCount; ++w) {
      run.mu[w] = model.road.mu;
      for (int z = 0; z < run.zone_count; ++z) {
        if (inside[w * run.zone_count + z]) run.mu[w] = model.road.zones[z].mu;  // the last listed wins
      }
    }
  }

  // The SUNDIALS objects, made on the thread's first run (or after a failure or a change of method):
  // the context, the state vector with the fast operations, the CVODE memory with the rhs, the
  // error handler and the nonlinear (Adams) or linear (BDF) solver. CV_SUCCESS or the flag that
  // failed.
  int create_cvode() {
    if (SUNContext_Create(nullptr, &cv.ctx) != 0) return CV_MEM_FAIL;
    cv.y = N_VNew_Serial(kTrajectoryStateSize, cv.ctx);
    if (!cv.y) return CV_MEM_FAIL;
    install_fast_nvector_ops(cv.y);  // before CVodeInit: every clone copies the ops table
    as_state(cv.y) = run.to_start(initial);
    const bool adams = def.method == TrajectoryMethod::Adams;
    cv.mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, cv.ctx);
    if (!cv.mem) return CV_MEM_FAIL;
    session.method = def.method;
    int flag = cv.capture_errors();
    if (flag == CV_SUCCESS) flag = CVodeInit(cv.mem, rhs_callback, 0.0, cv.y);
    if (flag == CV_SUCCESS) {
      if (adams) {
        // Functional (fixed-point) iteration: no Jacobian for a non-stiff problem.
        cv.NLS = SUNNonlinSol_FixedPoint(cv.y, 0, cv.ctx);
        flag = cv.NLS ? CVodeSetNonlinearSolver(cv.mem, cv.NLS) : CV_MEM_FAIL;
      } else {
        // Newton iteration with a dense direct solver and CVODE's difference-quotient Jacobian.
        cv.A = SUNDenseMatrix(kTrajectoryStateSize, kTrajectoryStateSize, cv.ctx);
        cv.LS = cv.A ? SUNLinSol_Dense(cv.y, cv.A, cv.ctx) : nullptr;
        flag = cv.LS ? CVodeSetLinearSolver(cv.mem, cv.LS, cv.A) : CV_MEM_FAIL;
      }
    }
    if (flag == CV_SUCCESS) flag = CVodeSetNoInactiveRootWarn(cv.mem);
    if (flag != CV_SUCCESS) return flag;
    cv.y_out = N_VClone(cv.y);
    return cv.y_out ? CV_SUCCESS : CV_MEM_FAIL;
  }

  // CVODE ready for this run: the thread's objects re-initialised at the initial state (or new
  // ones), and every option this run depends on set again, since the previous run may have set
  // another value. CV_SUCCESS or the flag that failed; after a failure the objects are dropped.
  int set_up_cvode() {
    if (cv.mem && session.method != def.method) session.reset();
    cv.error_message.clear();
    int flag = CV_SUCCESS;
    if (!cv.mem) {
      flag = create_cvode();
    } else {
      as_state(cv.y) = run.to_start(initial);
      flag = CVodeReInit(cv.mem, 0.0, cv.y);
    }
    const bool adams = def.method == TrajectoryMethod::Adams;
    if (flag == CV_SUCCESS) flag = CVodeSetUserData(cv.mem, &run);
    if (flag == CV_SUCCESS) flag = CVodeSStolerances(cv.mem, def.rtol, def.atol);
    // 0: CVODE's own maximum order, 12 for Adams and 5 for BDF (the orders its memory was made for).
    if (flag == CV_SUCCESS) flag = CVodeSetMaxOrd(cv.mem, def.max_order > 0 ? def.max_order : (adams ? 12 : 5));
    if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(cv.mem, 0);  // CVODE's default; integrate() may lower it
    if (flag == CV_SUCCESS) flag = CVodeSetStopTime(cv.mem, def.t_max_s);
    // The step limit is there for the zone-boundary roots only (see TrajectoryDef::max_step_s);
    // 0 is no limit.
    const bool limit_step = def.max_step_s > 0.0 && run.zone_count > 0;
    if (flag == CV_SUCCESS) flag = CVodeSetMaxStep(cv.mem, limit_step ? def.max_step_s : 0.0);
    if (flag == CV_SUCCESS && session.root_count != root_count) {
      flag = CVodeRootInit(cv.mem, root_count, root_callback);
      if (flag == CV_SUCCESS) session.root_count = root_count;
    }
    session.root_direction.assign(static_cast<std::size_t>(root_count), 0);  // zones: both ways
    session.root_direction[0] = -1;  // rest: only as |v| and |ω| fall below their thresholds
    if (flag == CV_SUCCESS) flag = CVodeSetRootDirection(cv.mem, session.root_direction.data());
    if (flag != CV_SUCCESS) session.reset();
    return flag;
  }

  // The output samples of the times reached so far: CVODE's own interpolant (CVodeGetDky, valid
  // over the last step [t_n − h, t_n], which covers everything since the previous return).
  void samples_up_to(double t_reached) {
    if (!def.record_path) return;
    for (;; ++next_output) {
      const double t_k = static_cast<double>(next_output) * def.output_interval_s;
      if (t_k > t_reached || t_k > def.t_max_s) break;
      if (CVodeGetDky(cv.mem, t_k, 0, cv.y_out) != CV_SUCCESS) break;
      r.path.push_back(sample_of(t_k, run.to_world(as_state(cv.y_out)), s0));
    }
  }

  // A root that is not rest: the wheels that crossed a zone boundary, μ, and a restart of the
  // multistep history from the crossing (μ jumps there, so no step straddles the discontinuity).
  // CV_SUCCESS or the flag of CVodeReInit.
  int cross_zones(double t) {
    for (int i = 1; i < root_count; ++i) {
      if (roots_found[i] == 0) continue;
      inside[i - 1] = roots_found[i] < 0;  // falling signed distance: entering the zone
      ++r.zone_crossings;
    }
    update_mu();
    long nst = 0;
    CVodeGetNumSteps(cv.mem, &nst);
    steps_before_restart += nst;
    const int flag = CVodeReInit(cv.mem, t, cv.y);
    if (flag == CV_SUCCESS) ++r.solver_restarts;
    return flag;
  }

  // One internal step per call (CV_ONE_STEP), towards t_max, which is also CVODE's stop time.
  // The steps therefore do not depend on the output interval (CVODE sizes its first step from the
  // distance to tout, here t_max). The step budget: once max_steps steps are taken, one more call
  // is made in CV_NORMAL mode with CVODE's own per-call limit set to 1 step, so that CVODE itself
  // stops with CV_TOO_MUCH_WORK (after at most one more step) unless it reaches rest or t_max.
  //
  // Without path samples or step records nothing is done between the steps, so CVODE is called in
  // CV_NORMAL mode towards t_max with its per-call limit set to the steps left in the budget plus
  // one: it takes the same steps (the first step is sized from the same tout, and the stop time
  // and the root checks act after each step alike), returns only at a root, at t_max or on a
  // failure (CV_TOO_MUCH_WORK after the same number of steps), and saves a call per step.
  void integrate() {
    double t = 0.0;
    const bool between_steps = def.record_path || def.record_steps;
    for (;;) {
      long nst = 0;
      CVodeGetNumSteps(cv.mem, &nst);
      int flag = 0;
      if (!between_steps) {
        // At least 1: after the budget, one step a call, as below.
        CVodeSetMaxNumSteps(cv.mem, std::max(1L, def.max_steps + 1 - (steps_before_restart + nst)));
        flag = CVode(cv.mem, def.t_max_s, cv.y, &t, CV_NORMAL);
      } else if (steps_before_restart + nst >= def.max_steps) {
        CVodeSetMaxNumSteps(cv.mem, 1);
        flag = CVode(cv.mem, def.t_max_s, cv.y, &t, CV_NORMAL);
      } else {
        flag = CVode(cv.mem, def.t_max_s, cv.y, &t, CV_ONE_STEP);
      }
      samples_up_to(t);
      if (flag < 0) return fail(flag, run.to_world(as_state(cv.y)), t);
      const TrajectoryState y = run.to_world(as_state(cv.y));
      if (def.record_steps) r.step_samples.push_back(sample_of(t, y, s0));
      if (flag == CV_ROOT_RETURN) {
        CVodeGetRootInfo(cv.mem, roots_found.data());
        if (roots_found[0] != 0) {
          finish(TrajectoryStatus::AtRest, at_rest(t, y));
          break;
        }
        flag = cross_zones(t);
        if (flag != CV_SUCCESS) return fail(flag, y, t);
        continue;
      }
      if (flag == CV_TSTOP_RETURN || t >= def.t_max_s) {
        finish(TrajectoryStatus::TimeLimit, sample_of(t, y, s0));
        break;
      }
    }
    count_work();
  }
};

}  // namespace

TrajectoryResult simulate_trajectory(const TrajectoryModel& model, const TrajectoryState& initial) {
  Simulation sim(model, initial, thread_session());
  TrajectoryResult& r = sim.r;
  r.end = sample_of(0.0, initial.allFinite() ? initial : TrajectoryState::Zero(), sim.s0);
  r.message = invalid_reason(model, initial);
  if (!r.message.empty()) {
    r.status = TrajectoryStatus::InvalidInput;
    return std::move(r);
  }
  if (sim.start()) return std::move(r);
  sim.set_up_zones();
  const int flag = sim.set_up_cvode();
  if (flag != CV_SUCCESS) {
    sim.fail(flag, initial, 0.0);
    return std::move(r);
  }
  sim.integrate();
  return std::move(r);
}

}  // namespace crashfit::sim

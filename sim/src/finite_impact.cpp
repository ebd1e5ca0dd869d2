// The finite-duration collision: the impulse model's impulse spread over a pulse of force and both
// rigid bodies integrated through it with CVODE (see finite_impact.h for the model, the point of
// application and the defaults). The CVODE set-up follows sim/src/trajectory.cpp
// and shares its session (sim/src/cvode_session.h).
#include "sim/finite_impact.h"

#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cassert>
#include <cmath>

#include "cvode_session.h"

namespace crashfit::sim {
namespace {

// The state: per body k (offset 6k) the CG displacement since t = 0 (2), the heading change (1),
// the CG velocity (2) and the yaw rate (1), all in W; then the impulse delivered so far (2).
// Storing displacements, not positions, makes CVODE's relative tolerance act on the motion during
// the pulse rather than on where the scene's origin is (as sim/src/trajectory.cpp does).
constexpr int kStateSize = 14;
constexpr int kImpulse = 12;
using State = Eigen::Matrix<double, kStateSize, 1>;

// Samples beyond this many are refused: 10^7 samples of a 100 ms pulse is a 10 ps period, and the
// samples would take gigabytes.
constexpr double kMaxSamples = 1e7;

using geom::finite;

using geom::cross;
using geom::to_B;
using geom::to_W;

// Everything the right-hand side reads; built once, read only.
struct Model {
  std::array<double, 2> inv_mass{};     // 1/m_k (0 for a fixed obstacle)
  std::array<double, 2> inv_inertia{};  // 1/I_k
  std::array<Vec2, 2> r0_W{};           // CG positions at t = 0
  std::array<double, 2> psi0{};         // headings at t = 0
  std::array<Vec2, 2> v0_W{};
  std::array<double, 2> omega0{};
  Vec2 r_1P_B = Vec2::Zero();  // the point of application in B1 (fixed there)
  Vec2 impulse_W = Vec2::Zero();
  PulseShape shape = PulseShape::Haversine;
  double duration = 0.0;
};

struct Derived {
  Vec2 p_W = Vec2::Zero();
  Vec2 force_W = Vec2::Zero();
  std::array<Vec2, 2> a_W{};
  std::array<double, 2> alpha{};
};

Vec2 position(const Model& m, const State& y, int k) { return m.r0_W[k] + Vec2(y[6 * k], y[6 * k + 1]); }
double heading(const Model& m, const State& y, int k) { return m.psi0[k] + y[6 * k + 2]; }

// The force, its point and the accelerations in state y at time t (the Newton–Euler equations of
// finite_impact.h).
Derived derive(const Model& m, double t, const State& y) {
  Derived d;
  d.p_W = position(m, y, 0) + to_W(heading(m, y, 0), m.r_1P_B);
  d.force_W = m.impulse_W * pulse_shape_rate(m.shape, t, m.duration);
  for (int k = 0; k < 2; ++k) {
    const Vec2 F_k = k == 0 ? d.force_W : Vec2(-d.force_W);
    d.a_W[k] = F_k * m.inv_mass[k];
    d.alpha[k] = cross(d.p_W - position(m, y, k), F_k) * m.inv_inertia[k];
  }
  return d;
}

// dy/dt: pure, from (m, t, y) alone.
State rhs(const Model& m, double t, const State& y) {
  const Derived d = derive(m, t, y);
  State dy;
  for (int k = 0; k < 2; ++k) {
    const int o = 6 * k;
    dy[o] = y[o + 3];
    dy[o + 1] = y[o + 4];
    dy[o + 2] = y[o + 5];
    dy[o + 3] = d.a_W[k].x();
    dy[o + 4] = d.a_W[k].y();
    dy[o + 5] = d.alpha[k];
  }
  dy[kImpulse] = d.force_W.x();
  dy[kImpulse + 1] = d.force_W.y();
  return dy;
}

State initial_state(const Model& m) {
  State y = State::Zero();
  for (int k = 0; k < 2; ++k) {
    y[6 * k + 3] = m.v0_W[k].x();
    y[6 * k + 4] = m.v0_W[k].y();
    y[6 * k + 5] = m.omega0[k];
  }
  return y;
}

FiniteImpactSample sample_of(const Model& m, double t, const State& y) {
  const Derived d = derive(m, t, y);
  FiniteImpactSample s;
  s.t_s = t;
  for (int k = 0; k < 2; ++k) {
    RigidBodyState& b = s.body[k];
    b.r_W_m = position(m, y, k);
    b.heading_rad = heading(m, y, k);
    b.v_W_mps = Vec2(y[6 * k + 3], y[6 * k + 4]);
    b.yaw_rate_radps = y[6 * k + 5];
    b.a_W_mps2 = d.a_W[k];
    b.yaw_accel_radps2 = d.alpha[k];
  }
  s.p_W_m = d.p_W;
  s.force_W_N = d.force_W;
  s.impulse_W_ns = Vec2(y[kImpulse], y[kImpulse + 1]);
  return s;
}

struct Run {
  const Model* model = nullptr;
  long rhs_evaluations = 0;
};

Eigen::Map<State> as_pulse_state(N_Vector v) { return Eigen::Map<State>(N_VGetArrayPointer(v)); }

int pulse_rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* run = static_cast<Run*>(user_data);
  ++run->rhs_evaluations;
  const State d = rhs(*run->model, t, as_pulse_state(y));
  if (!d.allFinite()) return 1;  // recoverable: CVODE retries with a smaller step
  as_pulse_state(ydot) = d;
  return 0;
}



std::string body_reason(const BodyParams& b, const BodyState& s, int k) {
  const std::string name = "body " + std::to_string(k + 1);
  if (!finite(s.r_W_m) || !finite(s.heading_rad) || !finite(s.v_W_mps) || !finite(s.yaw_rate_radps)) {
    return name + ": the state (position, heading, velocity, yaw rate) must be finite";
  }
  if (b.type == BodyType::FixedObstacle) {
    if (k == 0) return "body 1 cannot be a fixed obstacle";
    if (s.v_W_mps != Vec2::Zero() || s.yaw_rate_radps != 0.0) return name + ": a fixed obstacle must be at rest";
    return "";
  }
  if (!finite(b.mass_kg) || !(b.mass_kg > 0.0)) return name + ": the mass must be finite and > 0";
  if (!finite(b.yaw_inertia_kgm2) || !(b.yaw_inertia_kgm2 > 0.0)) return name + ": the yaw inertia must be finite and > 0";
  return "";
}

// Why the input cannot be integrated, or "" when it can.
std::string invalid_reason(const FiniteImpactInput& in, const FiniteImpactDef& def) {
  for (int k = 0; k < 2; ++k) {
    const std::string r = body_reason(k == 0 ? in.body_1 : in.body_2, k == 0 ? in.state_1 : in.state_2, k);
    if (!r.empty()) return r;
  }
  if (!finite(in.p_W_m)) return "the impact point must be finite";
  if (!finite(in.impulse_W_ns)) return "the impulse must be finite";
  if (!finite(def.duration_s) || !(def.duration_s > 0.0)) return "the pulse duration must be finite and > 0";
  if (!finite(def.sample_period_s) || !(def.sample_period_s > 0.0)) return "the sample period must be finite and > 0";
  if (!(def.duration_s / def.sample_period_s <= kMaxSamples)) return "the sample period gives more than 10^7 samples";
  if (!finite(def.rtol) || !(def.rtol > 0.0) || !finite(def.atol) || !(def.atol > 0.0)) return "rtol and atol must be > 0";
  if (def.max_steps < 1) return "max_steps must be >= 1";
  return "";
}

}  // namespace

FiniteImpactDef finite_impact_defaults() { return FiniteImpactDef{}; }

const char* status_name(FiniteImpactStatus s) {
  switch (s) {
    case FiniteImpactStatus::Ok: return "ok";
    case FiniteImpactStatus::InvalidInput: return "invalid input";
    case FiniteImpactStatus::SolverFailure: return "solver failure";
  }
  return "?";
}

FiniteImpactInput finite_impact_input(const ImpactInput& in, const ImpactResult& result) {
  FiniteImpactInput f;
  f.body_1 = in.body_1;
  f.state_1 = in.state_1;
  f.body_2 = in.body_2;
  f.state_2 = in.state_2;
  f.p_W_m = in.contact.p_W_m;
  f.impulse_W_ns = result.impulse_W_ns;
  return f;
}

FiniteImpactResult simulate_finite_impact(const FiniteImpactInput& in, const FiniteImpactDef& def) {
  FiniteImpactResult r;
  r.shape = def.shape;
  r.duration_s = def.duration_s;
  r.message = invalid_reason(in, def);
  if (!r.message.empty()) {
    r.status = FiniteImpactStatus::InvalidInput;
    return r;
  }

  Model m;
  const std::array<const BodyParams*, 2> bodies = {&in.body_1, &in.body_2};
  const std::array<const BodyState*, 2> states = {&in.state_1, &in.state_2};
  for (int k = 0; k < 2; ++k) {
    const bool fixed = bodies[k]->type == BodyType::FixedObstacle;
    m.inv_mass[k] = fixed ? 0.0 : 1.0 / bodies[k]->mass_kg;
    m.inv_inertia[k] = fixed ? 0.0 : 1.0 / bodies[k]->yaw_inertia_kgm2;
    m.r0_W[k] = states[k]->r_W_m;
    m.psi0[k] = states[k]->heading_rad;
    m.v0_W[k] = states[k]->v_W_mps;
    m.omega0[k] = states[k]->yaw_rate_radps;
  }
  m.r_1P_B = to_B(m.psi0[0], in.p_W_m - m.r0_W[0]);
  m.impulse_W = in.impulse_W_ns;
  m.shape = def.shape;
  m.duration = def.duration_s;

  const long n = std::max(1L, static_cast<long>(std::ceil(def.duration_s / def.sample_period_s * (1.0 - 1e-12))));
  const double T = def.duration_s;
  const auto t_of = [&](long k) { return k == n ? T : T * static_cast<double>(k) / static_cast<double>(n); };
  const State y0 = initial_state(m);
  r.samples.reserve(static_cast<std::size_t>(n) + 1);
  r.samples.push_back(sample_of(m, 0.0, y0));

  Run run;
  run.model = &m;
  CvodeSession cv;
  const auto fail = [&](int flag) {
    r.status = FiniteImpactStatus::SolverFailure;
    r.cvode_flag = flag;
    r.cvode_flag_name = cvode_flag_name(flag);
    r.message = cv.error_message.empty() ? "CVODE failed (" + r.cvode_flag_name + ")" : cv.error_message;
    if (cv.mem) CVodeGetNumSteps(cv.mem, &r.steps);
    r.rhs_evaluations = run.rhs_evaluations;
    return r;
  };

  if (SUNContext_Create(nullptr, &cv.ctx) != 0) return fail(CV_MEM_FAIL);
  cv.y = N_VNew_Serial(kStateSize, cv.ctx);
  if (!cv.y) return fail(CV_MEM_FAIL);
  as_pulse_state(cv.y) = y0;
  cv.mem = CVodeCreate(CV_ADAMS, cv.ctx);
  if (!cv.mem) return fail(CV_MEM_FAIL);
  int flag = cv.capture_errors();
  if (flag == CV_SUCCESS) flag = CVodeInit(cv.mem, pulse_rhs_callback, 0.0, cv.y);
  if (flag == CV_SUCCESS) flag = CVodeSetUserData(cv.mem, &run);
  if (flag == CV_SUCCESS) flag = CVodeSStolerances(cv.mem, def.rtol, def.atol);
  if (flag == CV_SUCCESS) {
    // Functional (fixed-point) iteration: no Jacobian for a non-stiff problem.
    cv.NLS = SUNNonlinSol_FixedPoint(cv.y, 0, cv.ctx);
    flag = cv.NLS ? CVodeSetNonlinearSolver(cv.mem, cv.NLS) : CV_MEM_FAIL;
  }
  // The force is zero after T (and, for the half-sine, kinks there): never step past it.
  if (flag == CV_SUCCESS) flag = CVodeSetStopTime(cv.mem, T);
  // The step budget is for the whole pulse; CVODE's own limit is per call.
  if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(cv.mem, def.max_steps);
  if (flag != CV_SUCCESS) return fail(flag);

  for (long k = 1; k <= n; ++k) {
    const double t_k = t_of(k);
    long nst = 0;
    CVodeGetNumSteps(cv.mem, &nst);
    if (nst >= def.max_steps) {
      CVodeSetMaxNumSteps(cv.mem, 1);  // one more step at most, then CV_TOO_MUCH_WORK
    } else {
      CVodeSetMaxNumSteps(cv.mem, def.max_steps - nst);
    }
    double t = 0.0;
    flag = CVode(cv.mem, t_k, cv.y, &t, CV_NORMAL);
    if (flag < 0) return fail(flag);
    // CVODE returns at t_k (interpolated) or, for the last sample, at its stop time T.
    r.samples.push_back(sample_of(m, k == n ? T : t, as_pulse_state(cv.y)));
  }
  CVodeGetNumSteps(cv.mem, &r.steps);
  r.rhs_evaluations = run.rhs_evaluations;
  const FiniteImpactSample& end = r.samples.back();
  for (int k = 0; k < 2; ++k) r.rotation_rad[k] = end.body[k].heading_rad - m.psi0[k];
  r.impulse_delivered_W_ns = end.impulse_W_ns;
  r.status = FiniteImpactStatus::Ok;
  r.message.clear();
  return r;
}

Vec2 dv_cg_B0(const FiniteImpactResult& r, int body) {
  assert((body == 0 || body == 1) && !r.samples.empty());
  const RigidBodyState& a = r.samples.front().body[body];
  const RigidBodyState& b = r.samples.back().body[body];
  return to_B(a.heading_rad, b.v_W_mps - a.v_W_mps);
}

}  // namespace crashfit::sim

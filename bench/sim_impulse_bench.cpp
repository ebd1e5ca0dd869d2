// One impulse solve per model and one EDR correction, on the IPTM 2018 test 3 numbers, beside two
// baselines measured in the same run (a dot product of two Vector2d and a 2x2 Eigen inverse), so
// that results are compared as ratios rather than as machine-dependent times.
#include <Eigen/LU>
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "edr/correction.h"
#include "geom/frames.h"
#include "sim/impulse.h"

namespace crashfit::sim {
namespace {

constexpr double kFt = 0.3048, kIn = 0.0254, kMph = 0.44704, kLbf = 4.4482216152605, kG = 9.80665,
                 kSlug = 14.593902937, kDeg = std::numbers::pi / 180.0;
constexpr double kNoCap = std::numeric_limits<double>::infinity();

// The Chevy (body 1) at rest, struck by the Buick (body 2) at 27 mph; see the IPTM test.
ImpactInput iptm_input() {
  ImpactInput in;
  in.body_1 = {BodyType::Vehicle, 2832 * kLbf / kG, 1836.7 * kSlug * kFt * kFt};
  in.body_2 = {BodyType::Vehicle, 3755 * kLbf / kG, 2683.3 * kSlug * kFt * kFt};
  const double psi2 = -90 * kDeg;
  in.state_1 = {Vec2::Zero(), 0.0, Vec2::Zero(), 0.0};
  in.contact.p_W_m = Vec2(-8.2 * kFt, 1.46 * kFt);
  in.state_2 = {in.contact.p_W_m - geom::to_W(psi2, Vec2(84.56 * kIn, 1.3 * kFt)), psi2, geom::to_W(psi2, Vec2(27 * kMph, 0)), 0.0};
  in.contact.n_W = Vec2(0, -1);
  return in;
}

ImpactSpec def_for(ImpactModel model, double friction_cap) {
  ImpactSpec def = crashfit::sim::impact_defaults();
  def.model = model;
  def.restitution = 0.15;
  def.impulse_ratio = 0.2;
  def.friction_cap = friction_cap;
  return def;
}

void solve(benchmark::State& state, ImpactModel model, double friction_cap) {
  ImpactInput in = iptm_input();
  const ImpactSpec def = def_for(model, friction_cap);
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);  // the compiler may not assume the input is constant
    crashfit::sim::ImpactResult r = crashfit::sim::solve_impact(in, def);
    benchmark::DoNotOptimize(r);
  }
}

void BM_Baseline_Dot2(benchmark::State& state) {
  Vec2 a(1.3, -0.7), b(0.4, 2.1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    double d = a.dot(b);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_Baseline_Dot2);

void BM_Baseline_Inverse2x2(benchmark::State& state) {
  Mat2 K;
  K << 1.7e-3, -2.1e-4, -2.1e-4, 3.9e-3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(K);
    Mat2 Ki = K.inverse();
    benchmark::DoNotOptimize(Ki);
  }
}
BENCHMARK(BM_Baseline_Inverse2x2);

void BM_Impulse_FullImpact(benchmark::State& s) { solve(s, ImpactModel::FullImpact, kNoCap); }
void BM_Impulse_FullImpactSliding(benchmark::State& s) { solve(s, ImpactModel::FullImpact, 0.1); }
void BM_Impulse_GivenRatio(benchmark::State& s) { solve(s, ImpactModel::GivenRatio, kNoCap); }
void BM_Impulse_Isotropic(benchmark::State& s) { solve(s, ImpactModel::Isotropic, kNoCap); }
BENCHMARK(BM_Impulse_FullImpact);
BENCHMARK(BM_Impulse_FullImpactSliding);
BENCHMARK(BM_Impulse_GivenRatio);
BENCHMARK(BM_Impulse_Isotropic);

// The paper's Appendix 2 correction of EDR A.
crashfit::edr::CorrectionInput appendix2_edr_a() {
  crashfit::edr::CorrectionInput ci;
  ci.body_1 = {2832 * kLbf / kG, 1836.7 * kSlug * kFt * kFt, Vec2(-8.2 * kFt, 1.46 * kFt)};
  ci.body_2 = {3755 * kLbf / kG, 2683.3 * kSlug * kFt * kFt, Vec2(84.56 * kIn, 1.3 * kFt)};
  ci.heading_2_in_1_rad = -90 * kDeg;
  ci.restitution = 0.15;
  ci.r_BA_m = Vec2(-7.8 * kFt, -1.5 * kFt);
  ci.dv_1A_mps = Vec2(5.09 * kMph, -24.19 * kMph);
  return ci;
}

// Everything, the PDOF angles and vehicle 2's frame included: two atan2 and a sin/cos pair.
void BM_EdrCorrect(benchmark::State& state) {
  crashfit::edr::CorrectionInput ci = appendix2_edr_a();
  const crashfit::edr::CorrectionDef def = crashfit::edr::correction_defaults();
  for (auto _ : state) {
    benchmark::DoNotOptimize(ci);
    crashfit::edr::CorrectionResult r = crashfit::edr::correct(ci, def);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_EdrCorrect);

// The correction as a caller that has vehicle 2's frame asks for it without the PDOF angles (the
// Monte Carlo's sampled trials): the arithmetic of eqs. (67)-(105), two square roots, no other
// transcendental function. Issue 14's goal for one EDR (<= 40 ns) is this row.
void BM_EdrCorrect_NoPdofAngles(benchmark::State& state) {
  crashfit::edr::CorrectionInput ci = appendix2_edr_a();
  const crashfit::edr::CorrectionDef def = crashfit::edr::correction_defaults();
  const geom::Rot rot_2_in_1 = geom::rot(ci.heading_2_in_1_rad);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ci);
    crashfit::edr::CorrectionResult r = crashfit::edr::correct(ci, def, rot_2_in_1, crashfit::edr::PdofAngles::Skip);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_EdrCorrect_NoPdofAngles);

}  // namespace
}  // namespace crashfit::sim

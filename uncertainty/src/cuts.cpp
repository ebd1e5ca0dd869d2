#include "uncertainty/cuts.h"


#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/event.h"
#include "sim/rest_difference.h"
#include "vehicle/inertia.h"

namespace crashfit::uncertainty {

using edr::Vec2;

namespace {

// The cuts' domain tag in the RNG key (rng.h's "EDR index" slot), apart from every EDR index.
constexpr std::uint64_t kCutsDomain = 0xC075'0000'0000'0006ull;
constexpr std::uint64_t kStreamDvMag = 1;
constexpr std::uint64_t kStreamDvDir = 2;
constexpr std::uint64_t kStreamDomega2 = 3;

using geom::cross;  // eq. (66)
using geom::to_B;
using geom::to_W;

InputLocation cuts_key(const scenario::Scenario& s, const scenario::CutsSpec& c, const std::string& key) {
  return {s.file, c.where.line, "uncertainty.cuts." + key};
}

const scenario::RestEvidence* rest_of(const scenario::Scenario& s, const std::string& vehicle) {
  for (const auto& r : s.evidence.rests)
    if (r.vehicle == vehicle) return &r;
  return nullptr;
}

// The target of a documented rest, each component with its tolerance (required).
RestTarget target_of(const scenario::Scenario& s, const scenario::CutsSpec& c, int role,
                     const scenario::RestEvidence& e) {
  RestTarget t;
  t.role = role;
  t.evidence = &e;
  auto need = [&](bool documented, const std::optional<double>& tol, const char* key, const char* what) {
    if (documented && !tol) {
      throw InputError(cuts_key(s, c, key), std::string("missing key: the rest of \"") + e.vehicle + "\" (line " +
                                                std::to_string(e.where.line) + ") documents its " + what +
                                                ", so the cuts need " + key + " (e.g. \"1 ft\" or \"10 deg\")");
    }
    return documented ? tol : std::nullopt;
  };
  t.tolerance_displacement_m = need(e.cg_displacement_m.has_value(), c.tolerance_displacement_m,
                                    "tolerance_displacement", "CG displacement");
  t.tolerance_rotation_rad = need(e.rotation_rad.has_value(), c.tolerance_rotation_rad, "tolerance_rotation",
                                  "total rotation");
  t.tolerance_position_m = need(e.position_W_m.has_value(), c.tolerance_position_m, "tolerance_position",
                                "rest position");
  t.tolerance_heading_rad = need(e.heading_rad.has_value(), c.tolerance_heading_rad, "tolerance_heading",
                                 "rest heading");
  return t;
}

}  // namespace

CutsDef cuts_defaults() { return CutsDef{}; }

double RestResidual::max_abs() const {
  double m = 0.0;
  for (int j = 0; j < 4; ++j) m = std::max(m, std::abs(normalised[static_cast<std::size_t>(j)]));
  return m;
}

double RestResidual::chi2() const {
  double s = 0.0;
  for (double x : normalised) s += x * x;
  return s;
}

RestResidual rest_residual(const RestTarget& t, const sim::TrajectoryResult& r) {
  RestResidual out;
  const sim::RestDifference d = sim::rest_difference(r, *t.evidence);
  if (d.displacement_m) {
    out.normalised[0] = *d.displacement_m / *t.tolerance_displacement_m;
    ++out.components;
  }
  if (d.rotation_rad) {
    out.normalised[1] = *d.rotation_rad / *t.tolerance_rotation_rad;
    ++out.components;
  }
  if (d.offset_W_m) {
    out.normalised[2] = d.offset_W_m->norm() / *t.tolerance_position_m;
    ++out.components;
  }
  if (d.heading_rad) {
    out.normalised[3] = *d.heading_rad / *t.tolerance_heading_rad;
    ++out.components;
  }
  return out;
}

CutsPlan make_cuts_plan(const scenario::Scenario& s) {
  if (!s.impact) throw InputError({s.file, 0, "impact"}, "the selection cuts need an [impact] section");
  const scenario::ImpactSpec& imp = *s.impact;
  if (!s.uncertainty || !s.uncertainty->cuts) {
    throw InputError({s.file, s.uncertainty ? s.uncertainty->where.line : 0, "uncertainty.cuts"},
                     "missing table: the selection cuts need [uncertainty.cuts] with the sampling ranges dv1 and "
                     "dv1_direction and the rest tolerances (docs/scenario-format.md)");
  }
  const scenario::CutsSpec& c = *s.uncertainty->cuts;
  // With a fixed object ([impact.object]) only vehicle 1 moves after the impact: the object has
  // infinite mass (its Δv, eq. 102 with m2 → ∞, is zero), and there is no second rest to match.
  const bool object = imp.object.has_value();
  if (object && c.domega2_radps) {
    throw InputError(cuts_key(s, c, "domega2"), "domega2 is not read: the impact is with the fixed object " +
                                                    imp.object->name + ", which does not move (leave domega2 out)");
  }
  if (!imp.motion_1) {
    throw InputError({s.file, imp.where.line, "impact.motion_1"},
                     "missing table: the selection cuts simulate vehicle 1 from its pre-impact motion, "
                     "[impact.motion_1]");
  }
  if (!imp.motion_1->position_W_m) {
    throw InputError({s.file, imp.motion_1->where.line, "impact.motion_1.position"},
                     "missing key: the selection cuts need vehicle 1's position at impact");
  }
  CutsPlan p;
  p.seed = s.seed;
  p.vehicle_1 = imp.vehicle_1;
  p.vehicle_2 = imp.vehicle_2;
  p.ranges = c;
  const scenario::VehicleSpec* v[2] = {scenario::find_vehicle(s, imp.vehicle_1),
                                      object ? nullptr : scenario::find_vehicle(s, imp.vehicle_2)};
  p.m1_kg = v[0]->mass_kg;
  p.m2_kg = object ? std::numeric_limits<double>::infinity() : v[1]->mass_kg;
  p.k1_sq_m2 = vehicle::yaw_inertia(*v[0]).value_kgm2 / p.m1_kg;  // I = m·k², eq. (61)
  // The impulse centroid as the impact uses it: with an object, centroid_1 or the area centroid of
  // the outline's overlap with the object (sim/impact_stage.h).
  p.r_1P_m = object ? sim::run_impact_stage(s, sim::impact_stage_defaults()).r_1P_m : imp.r_1P_m;

  const scenario::RestEvidence* rest_1 = rest_of(s, imp.vehicle_1);
  if (!rest_1) {
    throw InputError({s.file, c.where.line, "evidence.rest"},
                     "missing evidence: the selection cuts keep the samples whose rest matches the documented one, "
                     "but there is no [[evidence.rest]] for impact.vehicle_1 = \"" + imp.vehicle_1 + "\"");
  }
  p.targets.push_back(target_of(s, c, 0, *rest_1));
  const scenario::RestEvidence* rest_2 = object ? nullptr : rest_of(s, imp.vehicle_2);
  if (rest_2 && !c.domega2_radps) {
    throw InputError(cuts_key(s, c, "domega2"),
                     "missing key: \"" + imp.vehicle_2 + "\" has a documented rest (line " +
                         std::to_string(rest_2->where.line) + "), so the cuts sample its yaw-rate change: give domega2 = [\"-100 deg/s\", \"100 deg/s\"]");
  }
  if (!rest_2 && c.domega2_radps) {
    throw InputError(cuts_key(s, c, "domega2"),
                     "domega2 is not read: impact.vehicle_2 = \"" + imp.vehicle_2 +
                         "\" has no [[evidence.rest]] to constrain it (leave domega2 out, or document the rest)");
  }
  if (rest_2) {
    if (!imp.motion_2) {
      throw InputError({s.file, imp.where.line, "impact.motion_2"},
                       "missing table: \"" + imp.vehicle_2 + "\" has a documented rest, so the selection cuts simulate "
                       "it from its pre-impact motion, [impact.motion_2]");
    }
    p.targets.push_back(target_of(s, c, 1, *rest_2));
    p.simulate_2 = true;
  }

  // Pre-impact states: vehicle 1 at its motion's position, vehicle 2 at its own or placed so that
  // its impulse centroid meets vehicle 1's (as the impact stage places it).
  const scenario::MotionSpec& m1 = *imp.motion_1;
  const Vec2 r1_W = *m1.position_W_m;
  p.pre[0] = sim::initial_state(r1_W, m1.heading_rad, to_B(m1.heading_rad, m1.v_W_mps), m1.yaw_rate_radps);
  p.pre[1] = sim::TrajectoryState::Zero();
  if (imp.motion_2) {
    const scenario::MotionSpec& m2 = *imp.motion_2;
    const Vec2 r2_W = m2.position_W_m ? *m2.position_W_m
                                      : Vec2(r1_W + to_W(m1.heading_rad, imp.r_1P_m) - to_W(m2.heading_rad, imp.r_2P_m));
    p.pre[1] = sim::initial_state(r2_W, m2.heading_rad, to_B(m2.heading_rad, m2.v_W_mps), m2.yaw_rate_radps);
  }
  for (int k = 0; k < 2; ++k) {
    if (k == 1 && !p.simulate_2) continue;
    sim::TrajectoryModel& m = p.model[static_cast<std::size_t>(k)];
    m = sim::trajectory_model_of(s, *v[k]);
    // Only the end of a run is used: no output samples (a run after the first on a thread
    // allocates nothing).
    m.def.record_path = false;
  }
  return p;
}

CutSample run_cut_sample(const CutsPlan& p, std::uint64_t index) {
  CutSample out;
  const auto& rg = p.ranges;
  Stream g_mag(stream_key(p.seed, kCutsDomain, index, kStreamDvMag));
  Stream g_dir(stream_key(p.seed, kCutsDomain, index, kStreamDvDir));
  out.dv1_mag_mps = sample_uniform(g_mag, rg.dv1_mps[0], rg.dv1_mps[1]);
  out.dv1_direction_rad = sample_uniform(g_dir, rg.dv1_direction_rad[0], rg.dv1_direction_rad[1]);
  const Vec2 dv1_B = out.dv1_mag_mps * geom::direction(out.dv1_direction_rad);
  out.domega1_radps = cross(p.r_1P_m, dv1_B) / p.k1_sq_m2;  // eq. (67)

  // Vehicle 1: its pre-impact motion plus the change, in its frame at impact.
  const sim::TrajectoryState& y1 = p.pre[0];
  const double psi1 = y1[sim::kStateHeading];
  const Vec2 dv1_W = to_W(psi1, dv1_B);
  std::array<sim::TrajectoryState, 2> start = p.pre;
  start[0][sim::kStateVX] += dv1_W.x();
  start[0][sim::kStateVY] += dv1_W.y();
  start[0][sim::kStateYawRate] += out.domega1_radps;
  if (p.simulate_2) {
    Stream g_w2(stream_key(p.seed, kCutsDomain, index, kStreamDomega2));
    out.domega2_radps = sample_uniform(g_w2, (*rg.domega2_radps)[0], (*rg.domega2_radps)[1]);
    const Vec2 dv2_W = -(p.m1_kg / p.m2_kg) * dv1_W;  // eq. (102): m1·Δv1 + m2·Δv2 = 0
    start[1][sim::kStateVX] += dv2_W.x();
    start[1][sim::kStateVY] += dv2_W.y();
    start[1][sim::kStateYawRate] += out.domega2_radps;
  }
  out.accepted = true;
  for (const RestTarget& t : p.targets) {
    const auto k = static_cast<std::size_t>(t.role);
    const sim::TrajectoryResult r = sim::simulate_trajectory(p.model[k], start[k]);
    if (r.status == sim::TrajectoryStatus::TimeLimit) {
      out.status = CutSampleStatus::NotAtRest;
    } else if (r.status != sim::TrajectoryStatus::AtRest) {
      out.status = CutSampleStatus::SimFailure;
    }
    if (out.status != CutSampleStatus::Ok) {
      out.accepted = false;
      return out;
    }
    out.cg_displacement_m[k] = r.cg_displacement_m;
    out.total_rotation_rad[k] = r.total_rotation_rad;
    const double m = rest_residual(t, r).max_abs();
    out.max_normalised_residual = std::max(out.max_normalised_residual, m);
    if (!(m <= 1.0)) out.accepted = false;
  }
  return out;
}

std::optional<SelectionCut> bounds_of(const std::vector<CutSample>& samples, bool domega2_simulated) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SelectionCut cut;
  cut.enabled = true;
  cut.dv1_mag_mps = {kInf, -kInf};
  cut.domega1_abs_radps = {kInf, -kInf};
  cut.domega2_abs_radps = domega2_simulated ? Bounds{kInf, -kInf} : Bounds{0.0, kInf};
  bool any = false;
  for (const CutSample& x : samples) {
    if (!x.accepted) continue;
    any = true;
    auto widen = [](Bounds& b, double v) {
      b.lo = std::min(b.lo, v);
      b.hi = std::max(b.hi, v);
    };
    widen(cut.dv1_mag_mps, x.dv1_mag_mps);
    widen(cut.domega1_abs_radps, std::abs(x.domega1_radps));
    if (domega2_simulated) widen(cut.domega2_abs_radps, std::abs(x.domega2_radps));
  }
  if (!any) return std::nullopt;
  return cut;
}

double CutsResult::acceptance_fraction() const {
  const std::uint64_t valid = samples - failed();
  return valid > 0 ? static_cast<double>(accepted) / static_cast<double>(valid) : 0.0;
}

CutsResult run_cuts(const CutsPlan& plan, const CutsConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cfg.samples < 1 || cfg.samples > scenario::kMaxCutSamples) {
    throw InputError({"", 0, "--samples"}, "the number of samples must lie from 1 to " +
                                               std::to_string(scenario::kMaxCutSamples) + ", got " +
                                               std::to_string(cfg.samples));
  }
  CutsResult res;
  res.seed = plan.seed;
  res.samples = cfg.samples;
  res.ranges = plan.ranges;
  res.domega2_simulated = plan.simulate_2;
  res.trajectory = plan.model[0].def;
  res.sample_results.resize(cfg.samples);
  const int threads = cfg.threads > 0 ? static_cast<int>(cfg.threads) : tbb::this_task_arena::max_concurrency();
  res.threads = static_cast<unsigned>(threads);
  tbb::task_arena arena(threads);
  const std::uint64_t grain = std::max<std::uint64_t>(1, cfg.def.chunk_samples);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, cfg.samples, grain),
                      [&](const tbb::blocked_range<std::uint64_t>& r) {
                        for (std::uint64_t i = r.begin(); i < r.end(); ++i) res.sample_results[i] = run_cut_sample(plan, i);
                      });
  });
  for (const CutSample& x : res.sample_results) {
    if (x.status == CutSampleStatus::NotAtRest) ++res.not_at_rest;
    if (x.status == CutSampleStatus::SimFailure) ++res.sim_failures;
    if (x.accepted) ++res.accepted;
  }
  res.cut = bounds_of(res.sample_results, plan.simulate_2);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

CutsResult run_cuts(const scenario::Scenario& s, const CutsConfig& cfg) {
  const CutsPlan plan = make_cuts_plan(s);
  CutsResult res = run_cuts(plan, cfg);
  static_cast<StudyHeader&>(res) = study_header(s);
  return res;
}

std::optional<WeightedStats> weighted_stats(const std::vector<double>& values, const std::vector<double>& weights) {
  WeightedStats st;
  std::vector<std::size_t> order;
  order.reserve(values.size());
  double sum = 0.0, sum_sq = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    ++st.count;
    if (!(weights[i] > 0.0)) continue;
    order.push_back(i);
    sum += weights[i];
    sum_sq += weights[i] * weights[i];
    moment += weights[i] * values[i];
  }
  if (!(sum > 0.0)) return std::nullopt;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  st.weight_sum = sum;
  st.effective_samples = sum * sum / sum_sq;
  st.mean = moment / sum;
  st.min = values[order.front()];
  st.max = values[order.back()];
  // The smallest value whose cumulative weight reaches q·Σw (the weighted form of the nearest
  // rank, histogram.h), summed in value order so that it does not depend on the threads.
  const std::array<double, 3> q = {0.025, 0.5, 0.975};
  std::array<double*, 3> out = {&st.p2_5, &st.p50, &st.p97_5};
  std::size_t j = 0;
  double cumulative = 0.0;
  for (std::size_t i : order) {
    cumulative += weights[i];
    while (j < q.size() && cumulative >= q[j] * sum) *out[j++] = values[i];
  }
  while (j < q.size()) *out[j++] = st.max;
  return st;
}

WeightedResult run_weighted(const scenario::Scenario& s, const McConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cfg.trials < 1 || cfg.trials > scenario::kMaxCutSamples) {
    throw InputError({"", 0, "--trials"}, "the likelihood weighting simulates every trial: the number of trials must "
                                          "lie from 1 to " + std::to_string(scenario::kMaxCutSamples) + ", got " +
                                              std::to_string(cfg.trials));
  }
  SelectionCut no_cut;
  const Plan plan = make_plan(s, cfg.corridors, no_cut, cfg.def.correction);
  if (!plan.closing.known()) {
    throw InputError({s.file, s.impact->where.line, "impact.at_rest"},
                     "missing key: the likelihood weighting reports the closing speed's posterior, which needs the "
                     "closing direction: give impact.at_rest (the vehicle stationary at impact) or a departure direction "
                     "(impact.departure_1, departure_2)");
  }
  const CutsPlan cp = make_cuts_plan(s);
  WeightedResult res;
  static_cast<StudyHeader&>(res) = study_header(s);
  res.trials = cfg.trials;
  res.corridors = cfg.corridors;
  res.targets = cp.targets;
  res.trajectory = cp.model[0].def;
  for (const EdrPlan& e : plan.edrs) {
    const int role = e.on_vehicle_1 ? 0 : 1;
    const bool documented = std::any_of(cp.targets.begin(), cp.targets.end(), [&](const RestTarget& t) { return t.role == role; });
    if (!documented) {
      throw InputError({s.file, 0, "evidence.rest"}, "missing evidence: the likelihood weighting simulates the vehicle of EDR \"" +
                                                         e.id + "\" to rest, but \"" + e.vehicle + "\" has no [[evidence.rest]]");
    }
    if (role == 1 && !s.impact->motion_2) {
      throw InputError({s.file, s.impact->where.line, "impact.motion_2"},
                       "missing table: the likelihood weighting simulates \"" + e.vehicle +
                           "\" from its pre-impact motion, [impact.motion_2]");
    }
  }
  // The model of a vehicle without its own rest target (vehicle 2 in the cuts) is built here.
  std::array<sim::TrajectoryModel, 2> models = cp.model;
  if (!cp.simulate_2) {
    for (const EdrPlan& e : plan.edrs) {
      if (e.on_vehicle_1) continue;
      models[1] = sim::trajectory_model_of(s, *scenario::find_vehicle(s, cp.vehicle_2));
      models[1].def.record_path = false;
    }
  }
  const int threads = cfg.threads > 0 ? static_cast<int>(cfg.threads) : tbb::this_task_arena::max_concurrency();
  res.threads = static_cast<unsigned>(threads);
  tbb::task_arena arena(threads);
  const std::uint64_t n = cfg.trials;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const RunPlan& run : plan.runs) {
    const EdrPlan& e = plan.edrs[run.edr];
    const int role = e.on_vehicle_1 ? 0 : 1;
    const RestTarget* target = nullptr;
    for (const RestTarget& t : cp.targets)
      if (t.role == role) target = &t;
    // Per trial: the closing speed (NaN for a closed-form failure) and the weight (NaN for a
    // simulation that did not reach rest), stored at the trial's index.
    std::vector<double> value(n, kNaN), weight(n, kNaN);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, n, cuts_defaults().chunk_samples),
                        [&](const tbb::blocked_range<std::uint64_t>& r) {
                          for (std::uint64_t t = r.begin(); t < r.end(); ++t) {
                            const TrialResult tr = run_trial(plan, run, t);
                            if (tr.status != TrialStatus::Ok) continue;
                            value[t] = tr.values[kClosingSpeed];
                            // The EDR vehicle's post-impact state: its pre-impact motion plus the
                            // corrected Δv (its frame at impact) and Δω (eq. 67).
                            sim::TrajectoryState y = cp.pre[static_cast<std::size_t>(role)];
                            const Vec2 dv_W =
                                to_W(y[sim::kStateHeading], Vec2(tr.values[kDvX], tr.values[kDvY]));
                            y[sim::kStateVX] += dv_W.x();
                            y[sim::kStateVY] += dv_W.y();
                            y[sim::kStateYawRate] += tr.values[kDomega];
                            const sim::TrajectoryResult sr =
                                sim::simulate_trajectory(models[static_cast<std::size_t>(role)], y);
                            if (sr.status != sim::TrajectoryStatus::AtRest) continue;
                            weight[t] = std::exp(-0.5 * rest_residual(*target, sr).chi2());
                          }
                        });
    });
    WeightedRun wr;
    wr.edr_id = e.id;
    wr.vehicle_id = e.vehicle;
    wr.corridor = run.corridor;
    wr.trials = n;
    std::vector<double> v, w, ones;
    for (std::uint64_t t = 0; t < n; ++t) {
      if (std::isnan(value[t])) {
        ++wr.failed;
        continue;
      }
      if (std::isnan(weight[t])) {
        ++wr.sim_failed;
        continue;
      }
      v.push_back(value[t]);
      w.push_back(weight[t]);
      ones.push_back(1.0);
    }
    wr.closing_speed_prior = weighted_stats(v, ones);
    wr.closing_speed_posterior = weighted_stats(v, w);
    res.runs.push_back(std::move(wr));
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace crashfit::uncertainty

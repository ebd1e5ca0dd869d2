#include "uncertainty/monte_carlo.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "vehicle/inertia.h"

namespace crashfit::uncertainty {

using edr::Vec2;
using scenario::CorridorComponents;
using scenario::CorridorSpec;
using scenario::CorridorModel;
using scenario::DistributionKind;
using scenario::UncertainInput;
using scenario::UncertainTarget;

namespace {

// The corridor's stream, apart from every input's (those are hashes of their targets).
constexpr std::uint64_t kCorridorStream = 0xC022'1D02'0000'0001ull;

// FNV-1a (64-bit) of a target name, mixed: the input's stream number.
std::uint64_t target_stream(const std::string& target) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : target) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return mix64(h);
}

// cos and sin of a mounting yaw, exact at multiples of 90° (within 1e-12 rad): a module mounted
// along ±y has a reading whose module-x component is exactly the vehicle's ∓y component, so that
// a zero vehicle-axes component stays an exact zero (which the corridor treats specially).
void snapped_cos_sin(double yaw, double& c, double& s) {
  const geom::Rot r = geom::rot(yaw);
  c = r.c;
  s = r.s;
  constexpr double kSnap = 1e-12;
  if (std::abs(c) < kSnap) {
    c = 0.0;
    s = s > 0.0 ? 1.0 : -1.0;
  } else if (std::abs(s) < kSnap) {
    s = 0.0;
    c = c > 0.0 ? 1.0 : -1.0;
  }
}

std::string number(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// An input's perturbation for the trial loop, with percentages resolved and its support checked.
Perturbation resolve(const UncertainInput& u, const edr::ImpactInputs& best, const scenario::ImpactSpec& imp,
                     const scenario::EdrSpec* edr_def, units::DisplaySystem display) {
  Perturbation p;
  p.distribution = u.distribution;
  p.components = u.components;
  p.lo = u.lo;
  p.hi = u.hi;
  p.sigma = u.sigma;
  p.truncate_sigma = u.truncate_sigma;
  p.stream = target_stream(u.target);
  const bool v1 = u.vehicle == imp.vehicle_1;
  double best_value = 0.0;
  switch (u.kind) {
    case UncertainTarget::Heading2In1: p.slot = Slot::Heading; break;
    case UncertainTarget::Restitution:
      p.slot = Slot::Restitution;
      best_value = best.restitution;
      break;
    case UncertainTarget::Centroid1: p.slot = Slot::Centroid1; break;
    case UncertainTarget::Centroid2: p.slot = Slot::Centroid2; break;
    case UncertainTarget::YawInertia:
      p.slot = v1 ? Slot::Inertia1 : Slot::Inertia2;
      best_value = (v1 ? best.body_1 : best.body_2).yaw_inertia_kgm2;
      break;
    case UncertainTarget::Mass:
      p.slot = v1 ? Slot::Mass1 : Slot::Mass2;
      best_value = (v1 ? best.body_1 : best.body_2).mass_kg;
      break;
    case UncertainTarget::EdrPosition:
      p.slot = Slot::EdrPosition;
      if (u.axes == scenario::EdrAxes::Module) {
        p.rotate = true;
        snapped_cos_sin(edr_def->mounting_yaw_rad, p.cos_yaw, p.sin_yaw);
      }
      break;
  }
  if (u.relative) {
    for (std::size_t c = 0; c < 2; ++c) {
      p.lo[c] *= best_value;
      p.hi[c] *= best_value;
      p.sigma[c] *= best_value;
    }
  }
  // The support (the offsets reach at most lo and hi; a normal's are ±truncate·σ, as read) must
  // keep the input physical, or every trial near the edge would fail for a reason the user did not
  // mean.
  // The values in the unit the user reads: the scenario's display unit of the quantity (none for
  // restitution).
  const units::Dimension dim = p.slot == Slot::Restitution                         ? units::Dimension::Dimensionless
                               : (p.slot == Slot::Mass1 || p.slot == Slot::Mass2) ? units::Dimension::Mass
                                                                                   : units::Dimension::YawInertia;
  const std::string_view unit = units::display_unit(dim, display);
  auto shown = [&](double si) { return number(units::from_si(si, unit)) + (unit.empty() ? "" : " " + std::string(unit)); };
  auto refuse = [&](const std::string& what, double lowest, double highest, const std::string& range) {
    throw InputError(u.where, "the distribution of \"" + u.target + "\" reaches " + what + " (best value " +
                                  shown(best_value) + ", sampled from " + shown(lowest) + " to " + shown(highest) +
                                  "): it must stay within " + range);
  };
  if (p.slot == Slot::Restitution && !(best_value + p.lo[0] >= 0.0 && best_value + p.hi[0] <= 1.0)) {
    refuse("a restitution outside [0, 1]", best_value + p.lo[0], best_value + p.hi[0], "[0, 1]");
  }
  if ((p.slot == Slot::Inertia1 || p.slot == Slot::Inertia2 || p.slot == Slot::Mass1 || p.slot == Slot::Mass2) &&
      !(best_value + p.lo[0] > 0.0)) {
    refuse("a value <= 0", best_value + p.lo[0], best_value + p.hi[0], "positive values");
  }
  return p;
}

CorridorPlan corridor_plan(const EdrPlan& e, const CorridorSpec& c) {
  CorridorPlan cp;
  if (c.model == CorridorModel::None) return cp;
  cp.active = true;
  Vec2 reading = e.dv_A_mps;
  if (e.mounting_known) {
    // The corridor applies to the module's own components: dv_module = Rᵀ·dv_B.
    cp.rotate = true;
    snapped_cos_sin(e.mounting_yaw_rad, cp.cos_yaw, cp.sin_yaw);
    reading = geom::unrotate(geom::Rot{cp.cos_yaw, cp.sin_yaw}, e.dv_A_mps);
  }
  cp.interval[0] = corridor_interval(reading.x(), c);
  cp.interval[1] = c.components == CorridorComponents::Longitudinal ? Interval{reading.y(), reading.y()}
                                                                    : corridor_interval(reading.y(), c);
  return cp;
}

bool same_corridor(const CorridorSpec& a, const CorridorSpec& b) {
  return a.model == b.model && a.threshold_mps == b.threshold_mps && a.offset_mps == b.offset_mps &&
         a.lower_fraction == b.lower_fraction && a.upper_fraction == b.upper_fraction && a.components == b.components;
}

bool same_input(const UncertainInput& a, const UncertainInput& b) {
  return a.target == b.target && a.kind == b.kind && a.vehicle == b.vehicle && a.edr == b.edr &&
         a.components == b.components && a.distribution == b.distribution && a.lo == b.lo && a.hi == b.hi &&
         a.sigma == b.sigma && a.truncate_sigma == b.truncate_sigma && a.relative == b.relative && a.axes == b.axes &&
         a.basis == b.basis;
}

bool same_correction(const edr::CorrectionDef& a, const edr::CorrectionDef& b) {
  return a.singular_det_R == b.singular_det_R && a.warn_det_R == b.warn_det_R;
}

// Component i of an input's offset, the next draw of its stream. The trial takes the components
// one by one as scalars: an array written element by element and read back whole stalls the
// load on the two stores (a fifth of a trial's time in a profile).
inline double offset(const Perturbation& p, std::size_t i, Stream& g) {
  switch (p.distribution) {
    case DistributionKind::Uniform: return sample_uniform(g, p.lo[i], p.hi[i]);
    case DistributionKind::Triangular: return sample_triangular(g, p.lo[i], 0.0, p.hi[i]);
    case DistributionKind::Normal: return p.sigma[i] * sample_truncated_standard_normal(g, p.truncate_sigma);
  }
  return 0.0;
}

// One thread's statistics, with its key buffers (kept between chunks so that their memory is
// allocated once per thread).
struct Local {
  std::vector<RunResult> runs;
  std::vector<std::array<std::vector<std::uint32_t>, kQuantities>> keys;
  std::vector<std::uint32_t> scratch;
};

void run_chunk(const Plan& plan, std::uint64_t first, std::uint64_t last, Local& L) {
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    const RunPlan& run = plan.runs[r];
    RunResult& acc = L.runs[r];
    auto& keys = L.keys[r];
    for (std::uint64_t t = first; t < last; ++t) {
      const TrialResult res = run_trial(plan, run, t);
      ++acc.trials;
      switch (res.status) {
        case TrialStatus::Ok: break;
        case TrialStatus::Singular: ++acc.failed[0]; continue;
        case TrialStatus::NoImpulse: ++acc.failed[1]; continue;
        case TrialStatus::InvalidInput: ++acc.failed[2]; continue;
        case TrialStatus::NoClosingSpeed: ++acc.failed[3]; continue;
        case TrialStatus::Cut: ++acc.cut; continue;
      }
      if (res.near_singular) ++acc.near_singular;
      const int n = acc.closing_speed_known ? kQuantities : kQuantities - 1;
      for (int q = 0; q < n; ++q) {
        const double v = res.values[static_cast<std::size_t>(q)];
        QuantityStats& st = acc.stats[static_cast<std::size_t>(q)];
        ++st.count;
        st.min = std::min(st.min, v);
        st.max = std::max(st.max, v);
        keys[static_cast<std::size_t>(q)].push_back(bin_key(v));
      }
    }
    for (int q = 0; q < kQuantities; ++q) {
      auto& k = keys[static_cast<std::size_t>(q)];
      sort_keys(k, L.scratch);
      add_sorted_keys(acc.stats[static_cast<std::size_t>(q)].hist, k);
      k.clear();
    }
  }
}

void merge_run(RunResult& into, const RunResult& part) {
  into.trials += part.trials;
  for (int i = 0; i < kFailureReasons; ++i)
    into.failed[static_cast<std::size_t>(i)] += part.failed[static_cast<std::size_t>(i)];
  into.near_singular += part.near_singular;
  into.cut += part.cut;
  for (int q = 0; q < kQuantities; ++q)
    merge_into(into.stats[static_cast<std::size_t>(q)], part.stats[static_cast<std::size_t>(q)]);
}

}  // namespace

const char* failure_name(int reason) {
  switch (reason) {
    case 0: return "singular";
    case 1: return "no_impulse";
    case 2: return "invalid_input";
    case 3: return "no_closing_speed";
    default: break;
  }
  return "?";
}

const char* quantity_key(int q) {
  switch (q) {
    case kDvX: return "dv_cg_x_mps";
    case kDvY: return "dv_cg_y_mps";
    case kDvMag: return "dv_cg_magnitude_mps";
    case kDomega: return "domega_radps";
    case kPdof: return "pdof_rad";
    case kClosingSpeed: return "closing_speed_mps";
    default: break;
  }
  return "?";
}

bool passes(const SelectionCut& cut, double dv1_mag_mps, double domega1_abs_radps, double domega2_abs_radps) {
  if (!cut.enabled) return true;
  return cut.dv1_mag_mps.contains(dv1_mag_mps) && cut.domega1_abs_radps.contains(domega1_abs_radps) &&
         cut.domega2_abs_radps.contains(domega2_abs_radps);
}

McDef mc_defaults() { return McDef{}; }

std::array<double, 2> sample_offsets(const Perturbation& p, Stream& g) {
  std::array<double, 2> d{0.0, 0.0};
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.components); ++i) d[i] = offset(p, i, g);
  return d;
}

std::uint64_t RunResult::failed_total() const {
  std::uint64_t n = 0;
  for (std::uint64_t f : failed) n += f;
  return n;
}

std::uint64_t shard_begin(std::uint64_t total_trials, const Shard& shard) {
  // K·T/N without overflow: K <= N <= T <= 1e9 (run_monte_carlo checks it), so K·T <= 1e18 < 2^64.
  assert(shard.index <= shard.count && shard.count <= total_trials && total_trials <= scenario::kMaxTrials);
  return shard.index * total_trials / shard.count;
}

std::vector<UncertainInput> monte_carlo_inputs(const scenario::Scenario& s) {
  std::vector<UncertainInput> inputs = s.uncertainty ? s.uncertainty->inputs : std::vector<UncertainInput>{};
  if (!s.impact) return inputs;
  for (const std::string& id : {s.impact->vehicle_1, s.impact->vehicle_2}) {
    const scenario::VehicleSpec* v = scenario::find_vehicle(s, id);
    if (v == nullptr || v->yaw_inertia_kgm2) continue;
    const bool targeted = std::any_of(inputs.begin(), inputs.end(), [&](const UncertainInput& u) {
      return u.kind == UncertainTarget::YawInertia && u.vehicle == id;
    });
    if (targeted) continue;
    UncertainInput u;
    u.target = "vehicles." + id + ".yaw_inertia";
    u.kind = UncertainTarget::YawInertia;
    u.vehicle = id;
    u.distribution = DistributionKind::Normal;
    u.sigma[0] = vehicle::kMacInnisRelativeSd;
    u.truncate_sigma = scenario::kDefaultTruncateSigma;
    u.lo[0] = -u.truncate_sigma * u.sigma[0];
    u.hi[0] = u.truncate_sigma * u.sigma[0];
    u.relative = true;
    u.basis = "default for an estimated yaw inertia: the MacInnis estimate's measured spread over the NHTSA inertia "
              "database (docs/validation.md)";
    u.where = v->where;
    inputs.push_back(std::move(u));
  }
  return inputs;
}

Plan make_plan(const scenario::Scenario& s, const std::vector<CorridorSpec>& corridors, const SelectionCut& cut,
               const edr::CorrectionDef& correction) {
  Plan plan;
  plan.seed = s.seed;
  plan.best = edr::impact_inputs(s);  // throws without [impact]
  const scenario::ImpactSpec& imp = *s.impact;
  plan.closing = edr::closing_knowledge(imp);
  plan.corridors = corridors;
  plan.cut = cut;
  plan.correction = correction;
  const std::vector<UncertainInput> inputs = monte_carlo_inputs(s);

  std::size_t index = 0;
  for (const scenario::VehicleSpec& v : s.vehicles) {
    for (const scenario::EdrSpec& e : v.edrs) {
      EdrPlan ep;
      ep.index = index++;
      ep.key = edr_key(plan.seed, ep.index);
      ep.id = e.id;
      ep.vehicle = v.id;
      ep.on_vehicle_1 = v.id == imp.vehicle_1;
      if (!ep.on_vehicle_1 && v.id != imp.vehicle_2) {
        throw InputError(e.where, "EDR \"" + e.id + "\" is on vehicle \"" + v.id +
                                      "\", which is not in the impact (impact.vehicle_1 = \"" + imp.vehicle_1 +
                                      "\", impact.vehicle_2 = \"" + imp.vehicle_2 + "\")");
      }
      ep.r_A_m = e.r_BA_m;
      ep.dv_A_mps = e.dv_A_B_mps;
      ep.mounting_known = e.mounting_known;
      ep.mounting_yaw_rad = e.mounting_yaw_rad;
      for (const UncertainInput& u : inputs) {
        if (u.kind == UncertainTarget::EdrPosition && (u.vehicle != v.id || u.edr != e.id)) continue;
        ep.perturbations.push_back(resolve(u, plan.best, imp, u.kind == UncertainTarget::EdrPosition ? &e : nullptr, s.display));
      }
      plan.edrs.push_back(std::move(ep));
    }
  }
  if (plan.edrs.empty()) throw InputError({s.file, 0, "vehicles.edrs"}, "the scenario has no EDRs to correct");
  // An input whose vehicle or EDR has no EDR run still has its support checked.
  for (const UncertainInput& u : inputs) {
    const scenario::EdrSpec* e = nullptr;
    if (u.kind == UncertainTarget::EdrPosition) {
      for (const auto& v : s.vehicles)
        for (const auto& x : v.edrs)
          if (v.id == u.vehicle && x.id == u.edr) e = &x;
    }
    (void)resolve(u, plan.best, imp, e, s.display);
  }
  if (corridors.empty()) throw InputError({s.file, 0, "uncertainty.corridor"}, "no corridor to run (internal)");
  for (const CorridorSpec& c : corridors) {
    if (c.model == CorridorModel::None || c.components != CorridorComponents::Longitudinal) continue;
    for (const scenario::VehicleSpec& v : s.vehicles) {
      for (const scenario::EdrSpec& e : v.edrs) {
        if (e.mounting_known) continue;
        InputLocation where = c.where.file.empty() ? e.where : c.where;
        throw InputError(where,
                         "components = \"longitudinal\" applies the corridor along the module's own x axis, but "
                         "EDR \"" +
                             e.id + "\" of vehicle \"" + v.id + "\" (" + format_location(e.where) +
                             ") has no mounting_yaw: give it, or use components = \"both\"");
      }
    }
  }
  for (std::size_t e = 0; e < plan.edrs.size(); ++e) {
    for (std::size_t c = 0; c < corridors.size(); ++c) {
      RunPlan run;
      run.edr = e;
      run.corridor = c;
      run.corridor_plan = corridor_plan(plan.edrs[e], corridors[c]);
      plan.runs.push_back(run);
    }
  }
  for (RunPlan& run : plan.runs) run.best = run_trial(plan, run, 0, false);
  return plan;
}

// One trial: eqs. (61)-(105) through edr::correct on sampled inputs.
TrialResult run_trial(const Plan& plan, const RunPlan& run, std::uint64_t trial, bool sample) {
  const EdrPlan& e = plan.edrs[run.edr];
  edr::ImpactInputs imp = plan.best;
  Vec2 r_A = e.r_A_m;
  Vec2 dv = e.dv_A_mps;
  if (sample) {
    const std::uint64_t key = trial_key(e.key, trial);  // stream_key's common part
    for (const Perturbation& q : e.perturbations) {
      // sample_offsets, component by component.
      Stream g(stream_key_of(key, q.stream));
      const double d0 = offset(q, 0, g);
      const double d1 = q.components > 1 ? offset(q, 1, g) : 0.0;
      switch (q.slot) {
        case Slot::Heading: imp.heading_2_in_1_rad += d0; break;
        case Slot::Restitution: imp.restitution += d0; break;
        case Slot::Centroid1: imp.body_1.r_P_m += Vec2(d0, d1); break;
        case Slot::Centroid2: imp.body_2.r_P_m += Vec2(d0, d1); break;
        case Slot::Inertia1: imp.body_1.yaw_inertia_kgm2 += d0; break;
        case Slot::Inertia2: imp.body_2.yaw_inertia_kgm2 += d0; break;
        case Slot::Mass1: imp.body_1.mass_kg += d0; break;
        case Slot::Mass2: imp.body_2.mass_kg += d0; break;
        case Slot::EdrPosition:
          r_A += q.rotate ? geom::rotate(geom::Rot{q.cos_yaw, q.sin_yaw}, Vec2(d0, d1)) : Vec2(d0, d1);
          break;
      }
    }
    const CorridorPlan& cp = run.corridor_plan;
    if (cp.active) {
      // The true reading, uniform within the corridor, component by component (corridor.h).
      Stream g(stream_key_of(key, kCorridorStream));
      const double a = sample_uniform(g, cp.interval[0].lo, cp.interval[0].hi);
      const double b = sample_uniform(g, cp.interval[1].lo, cp.interval[1].hi);
      dv = cp.rotate ? geom::rotate(geom::Rot{cp.cos_yaw, cp.sin_yaw}, Vec2(a, b)) : Vec2(a, b);
    }
  }
  const edr::CorrectionInput in = edr::edr_correction_input(imp, e.on_vehicle_1, r_A, dv);
  // Rot(θ2) of the impact's heading, for the closing direction, and of the correction's (the same
  // for an EDR on impact.vehicle_1; the negated heading for one on vehicle_2), each as geom::rot
  // gives it, so that the trial's numbers are the `correct` stage's bit for bit.
  const geom::Rot rot_impact = geom::rot(imp.heading_2_in_1_rad);
  const geom::Rot rot_in = e.on_vehicle_1 ? rot_impact : geom::rot(in.heading_2_in_1_rad);
  // A sampled trial's PDOF is measured from the best estimate's direction (below), so the
  // correction's own angles are not needed; the best estimate and a run whose best estimate
  // failed take the angle itself.
  const bool relative_pdof = sample && run.best.status == TrialStatus::Ok;
  const edr::CorrectionResult r =
      edr::correct(in, plan.correction, rot_in, relative_pdof ? edr::PdofAngles::Skip : edr::PdofAngles::Compute);
  TrialResult out;
  switch (r.status) {
    case edr::CorrectionStatus::Singular: out.status = TrialStatus::Singular; return out;
    case edr::CorrectionStatus::NoImpulse: out.status = TrialStatus::NoImpulse; return out;
    case edr::CorrectionStatus::InvalidInput: out.status = TrialStatus::InvalidInput; return out;
    case edr::CorrectionStatus::Ok:
    case edr::CorrectionStatus::NearSingular: break;
  }
  const edr::Corrected& k = *r.corrected;
  out.near_singular = r.status == edr::CorrectionStatus::NearSingular;
  out.values[kDvX] = k.dv_1_mps.x();
  out.values[kDvY] = k.dv_1_mps.y();
  out.values[kDvMag] = k.dv_1_mag_mps;
  out.values[kDomega] = k.domega_1_radps;
  // The PDOF within ±180° of the best estimate's b, so that a spread across the ±180° cut stays one
  // interval (the best estimate itself is wrapped by eq. 84's atan2): b plus the angle from the
  // best estimate's Δv_b to this trial's Δv, atan2(Δv_b × Δv, Δv_b·Δv), which is
  // b + remainder(pdof − b, 2π) with one atan2 instead of two functions.
  out.values[kPdof] = k.pdof_1_rad;
  if (relative_pdof) {
    const Vec2 dv_b(run.best.values[kDvX], run.best.values[kDvY]);
    out.values[kPdof] = run.best.values[kPdof] + std::atan2(geom::cross(dv_b, k.dv_1_mps), dv_b.dot(k.dv_1_mps));
  }
  if (plan.closing.known()) {
    const auto v = edr::closing_speed(plan.closing, imp.heading_2_in_1_rad, rot_impact, k, e.on_vehicle_1);
    if (!v) {
      out.status = TrialStatus::NoClosingSpeed;
      return out;
    }
    out.values[kClosingSpeed] = *v;
  }
  if (sample && plan.cut.enabled) {  // the best estimate is reported whatever the cut
    // In the impact's roles: |Δv| and Δω of impact.vehicle_1, Δω of impact.vehicle_2.
    const double dv1 = e.on_vehicle_1 ? k.dv_1_mag_mps : k.dv_2_mag_mps;
    const double w1 = std::abs(e.on_vehicle_1 ? k.domega_1_radps : k.domega_2_radps);
    const double w2 = std::abs(e.on_vehicle_1 ? k.domega_2_radps : k.domega_1_radps);
    if (!passes(plan.cut, dv1, w1, w2)) out.status = TrialStatus::Cut;
  }
  return out;
}

McResult run_monte_carlo(const scenario::Scenario& s, const McConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cfg.trials < 1 || cfg.trials > scenario::kMaxTrials) {
    throw InputError({s.file, 0, "uncertainty.trials"}, "the number of trials must lie from 1 to " +
                                                            std::to_string(scenario::kMaxTrials) + ", got " +
                                                            std::to_string(cfg.trials));
  }
  if (cfg.shard.count < 1 || cfg.shard.index >= cfg.shard.count || cfg.shard.count > cfg.trials) {
    throw InputError({"", 0, "--shard"}, "shard " + std::to_string(cfg.shard.index) + "/" +
                                             std::to_string(cfg.shard.count) +
                                             ": expected K/N with 0 <= K < N <= the number of trials");
  }
  const Plan plan = make_plan(s, cfg.corridors, cfg.cut, cfg.def.correction);

  McResult res;
  static_cast<StudyHeader&>(res) = study_header(s);
  res.total_trials = cfg.trials;
  res.shard = cfg.shard;
  res.begin = shard_begin(cfg.trials, cfg.shard);
  const std::uint64_t end = shard_begin(cfg.trials, Shard{cfg.shard.index + 1, cfg.shard.count});
  res.inputs = monte_carlo_inputs(s);
  res.corridors = cfg.corridors;
  res.cut = cfg.cut;
  res.correction = cfg.def.correction;

  std::vector<RunResult> empty(plan.runs.size());
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    const RunPlan& run = plan.runs[r];
    empty[r].edr_id = plan.edrs[run.edr].id;
    empty[r].vehicle_id = plan.edrs[run.edr].vehicle;
    empty[r].corridor = run.corridor;
    empty[r].closing_speed_known = plan.closing.known();
    empty[r].best = run.best;
  }

  const int threads = cfg.threads > 0 ? static_cast<int>(cfg.threads) : tbb::this_task_arena::max_concurrency();
  res.threads = static_cast<unsigned>(threads);
  tbb::task_arena arena(threads);
  tbb::enumerable_thread_specific<Local> locals([&] {
    Local L;
    L.runs = empty;
    L.keys.resize(plan.runs.size());
    for (auto& k : L.keys)
      for (auto& v : k) v.reserve(cfg.def.chunk_trials);
    L.scratch.reserve(cfg.def.chunk_trials);
    return L;
  });
  const std::uint64_t chunk = std::max<std::uint64_t>(1, cfg.def.chunk_trials);
  const std::uint64_t n = end - res.begin;
  const std::uint64_t chunks = (n + chunk - 1) / chunk;
  const std::uint64_t wave = static_cast<std::uint64_t>(std::max(1, cfg.def.chunks_per_thread_per_wave * threads));
  std::uint64_t next = 0;
  while (next < chunks) {
    const std::uint64_t wave_end = std::min(chunks, next + wave);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::uint64_t>(next, wave_end, 1),
                        [&](const tbb::blocked_range<std::uint64_t>& r) {
                          Local& L = locals.local();
                          for (std::uint64_t c = r.begin(); c < r.end(); ++c) {
                            const std::uint64_t first = res.begin + c * chunk;
                            run_chunk(plan, first, std::min(end, first + chunk), L);
                          }
                        });
    });
    next = wave_end;
    const std::uint64_t done = std::min(n, next * chunk);
    if (cfg.progress) cfg.progress(done, n);
    if (cfg.time_budget_s && next < chunks) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (elapsed >= *cfg.time_budget_s) {
        res.stopped_by_time_budget = true;
        break;
      }
    }
  }
  res.end = res.begin + std::min(n, next * chunk);
  res.runs = std::move(empty);
  for (const Local& L : locals) {
    for (std::size_t r = 0; r < res.runs.size(); ++r) merge_run(res.runs[r], L.runs[r]);
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

McResult merge_shards(const std::vector<McResult>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw InputError({"", 0, ""}, "nothing to merge: give the shards' partial results");
  auto name = [&](std::size_t i) { return i < names.size() ? names[i] : "part " + std::to_string(i + 1); };
  const McResult& a = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const McResult& b = parts[i];
    auto differ = [&](const std::string& what) {
      throw InputError({name(i), 0, ""}, "cannot merge with " + name(0) + ": the " + what +
                                             " differ, so they are not shards of one study");
    };
    if (b.scenario_sha256 != a.scenario_sha256)
      differ("scenario files (SHA-256 " + b.scenario_sha256 + " against " + a.scenario_sha256 + ")");
    if (b.seed != a.seed) differ("seeds");
    if (b.total_trials != a.total_trials) differ("total numbers of trials");
    if (b.corridors.size() != a.corridors.size() ||
        !std::equal(a.corridors.begin(), a.corridors.end(), b.corridors.begin(), same_corridor)) {
      differ("corridors");
    }
    if (!(b.cut == a.cut)) differ("selection cuts");
    if (!same_correction(a.correction, b.correction)) differ("correction thresholds");
    if (b.inputs.size() != a.inputs.size() ||
        !std::equal(a.inputs.begin(), a.inputs.end(), b.inputs.begin(), same_input)) {
      differ("uncertain inputs");
    }
    if (b.runs.size() != a.runs.size()) differ("EDR lists");
    for (std::size_t r = 0; r < a.runs.size(); ++r) {
      if (b.runs[r].edr_id != a.runs[r].edr_id || b.runs[r].vehicle_id != a.runs[r].vehicle_id ||
          b.runs[r].corridor != a.runs[r].corridor || !(b.runs[r].best == a.runs[r].best) ||
          b.runs[r].closing_speed_known != a.runs[r].closing_speed_known) {
        differ("EDRs or their best estimates");
      }
    }
  }
  // The parts must cover [0, T) exactly once.
  std::vector<std::size_t> order(parts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return parts[x].begin < parts[y].begin; });
  std::uint64_t covered = 0;
  for (std::size_t i : order) {
    const McResult& p = parts[i];
    const std::string range = "[" + std::to_string(p.begin) + ", " + std::to_string(p.end) + ")";
    if (p.stopped_by_time_budget) {
      throw InputError({name(i), 0, ""}, "shard " + std::to_string(p.shard.index) + "/" +
                                             std::to_string(p.shard.count) +
                                             " stopped at its time budget after trials " + range +
                                             ": run it again (with a larger --time-budget or none)");
    }
    if (p.begin > covered) {
      throw InputError({name(i), 0, ""}, "trials [" + std::to_string(covered) + ", " + std::to_string(p.begin) +
                                             ") are in no part: a shard is missing");
    }
    if (p.begin < covered) {
      throw InputError({name(i), 0, ""}, "trials " + range + " overlap another part's: a shard is given twice");
    }
    covered = p.end;
  }
  if (covered != a.total_trials) {
    throw InputError({name(order.back()), 0, ""}, "trials [" + std::to_string(covered) + ", " +
                                                      std::to_string(a.total_trials) +
                                                      ") are in no part: a shard is missing");
  }
  McResult m = a;
  m.begin = 0;
  m.end = a.total_trials;
  m.shard = Shard{};
  m.stopped_by_time_budget = false;
  m.threads = 0;
  m.wall_time_s = 0.0;
  for (RunResult& r : m.runs) {
    r.trials = 0;
    r.failed = {};
    r.near_singular = 0;
    r.cut = 0;
    r.stats = {};
  }
  for (const McResult& p : parts) {
    m.wall_time_s += p.wall_time_s;
    for (std::size_t r = 0; r < m.runs.size(); ++r) merge_run(m.runs[r], p.runs[r]);
  }
  m.merged_shards = parts.size();
  return m;
}

bool same_result(const McResult& a, const McResult& b) {
  return a.scenario_name == b.scenario_name && a.scenario_file == b.scenario_file &&
         a.scenario_sha256 == b.scenario_sha256 && a.display == b.display && a.seed == b.seed &&
         a.total_trials == b.total_trials && a.begin == b.begin && a.end == b.end && a.shard == b.shard &&
         a.stopped_by_time_budget == b.stopped_by_time_budget && a.inputs.size() == b.inputs.size() &&
         std::equal(a.inputs.begin(), a.inputs.end(), b.inputs.begin(), same_input) &&
         a.corridors.size() == b.corridors.size() &&
         std::equal(a.corridors.begin(), a.corridors.end(), b.corridors.begin(), same_corridor) && a.cut == b.cut &&
         same_correction(a.correction, b.correction) && a.runs == b.runs;
}

scenario::CorridorSpec default_corridor(const scenario::Scenario& s) {
  if (s.uncertainty && s.uncertainty->corridor && s.uncertainty->corridor->model != scenario::CorridorModel::None) {
    return *s.uncertainty->corridor;
  }
  return scenario::paper_corridor();
}

}  // namespace crashfit::uncertainty

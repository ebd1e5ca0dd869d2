#include "optimizer/fit.h"

#include <algorithm>
#include <mutex>
#include <optional>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "geom/special_functions.h"

namespace crashfit::optimizer {

namespace {

using Clock = std::chrono::steady_clock;
using scenario::FitGlobalAlgorithm;
using scenario::FitLocalAlgorithm;
using scenario::FitProfileMode;

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED: return "time budget reached";
    case nlopt::FAILURE: return "failure";
    case nlopt::INVALID_ARGS: return "invalid arguments";
    case nlopt::OUT_OF_MEMORY: return "out of memory";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    case nlopt::FORCED_STOP: return "forced stop";
    default: return "unknown";
  }
}

nlopt::algorithm local_algorithm(FitLocalAlgorithm a) {
  return a == FitLocalAlgorithm::Sbplx ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA;
}

// The objective over some of the normalised coordinates (`free`), the others held at `u`.
struct Objective {
  const FitProblem* problem = nullptr;
  const FitOptions* options = nullptr;
  std::vector<double> u;     // the full normalised point; the free coordinates are overwritten
  std::vector<int> free;     // indices into u that the optimiser moves
  int stage = 0;
  int evaluations = 0;
  int failed = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_u;
  std::vector<TracePoint>* trace = nullptr;
  std::vector<std::string>* failures = nullptr;
  const FitProgress* progress = nullptr;
  int budget = 0;  // of the whole search, for the progress report
  std::vector<double> x;            // the parameters of the point being evaluated, SI
  std::optional<Workspace> scratch;  // made at the first evaluation

  // The SI parameters of the normalised point uu, into out (its storage reused).
  void set_x(const std::vector<double>& uu, std::vector<double>& out) const {
    out.resize(uu.size());
    for (std::size_t i = 0; i < uu.size(); ++i) {
      const auto& d = problem->parameters[i].def;
      out[i] = d.lower + std::clamp(uu[i], 0.0, 1.0) * (d.upper - d.lower);
    }
  }
  std::vector<double> x_of(const std::vector<double>& uu) const {
    std::vector<double> out;
    set_x(uu, out);
    return out;
  }

  double operator()(const std::vector<double>& v) {
    for (std::size_t j = 0; j < free.size(); ++j) u[static_cast<std::size_t>(free[j])] = v[j];
    if (!scratch) scratch = make_workspace(*problem);
    set_x(u, x);  // in place: no vector per evaluation
    const Evaluation& e = evaluate(*problem, x.data(), *scratch);
    ++evaluations;
    double f = e.objective;
    if (!e.ok) {
      ++failed;
      f = options->failure_penalty;
      if (failures && failures->size() < 5 && std::find(failures->begin(), failures->end(), e.failure) == failures->end()) {
        failures->push_back(e.failure);
      }
    }
    if (f < best) {
      best = f;
      best_u = u;
    }
    if (trace) trace->push_back({stage, f, best, !e.ok});
    if (progress && *progress && evaluations % 20 == 0) (*progress)(stage == 1 ? "global" : "local", evaluations, budget);
    return f;
  }

  static double call(const std::vector<double>& v, std::vector<double>& grad, void* data) {
    (void)grad;  // derivative-free algorithms only: NLopt passes an empty gradient
    return (*static_cast<Objective*>(data))(v);
  }
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What one NLopt stage ended with: its result code in words, and whether that is a failure (a
// negative nlopt::result, or an exception from setting the stage up or from optimize(), which
// throws for them: dependencies.md). NLopt's own message is kept.
struct StageStatus {
  std::string text;
  bool failed = false;
};

// Runs one NLopt optimisation of `obj` over its free coordinates from their current values.
// The best point is whatever obj recorded, whether or not optimize() returned normally.
StageStatus run_nlopt(nlopt::opt& opt, Objective& obj, std::uint64_t seed) {
  std::vector<double> v;
  for (int i : obj.free) v.push_back(std::clamp(obj.u[static_cast<std::size_t>(i)], 0.0, 1.0));
  try {
    opt.set_lower_bounds(std::vector<double>(v.size(), 0.0));
    opt.set_upper_bounds(std::vector<double>(v.size(), 1.0));
    opt.set_min_objective(&Objective::call, &obj);
    nlopt::srand(static_cast<unsigned long>(seed));
    double f = 0.0;
    const nlopt::result code = opt.optimize(v, f);
    return {result_name(code), code < 0};
  } catch (const nlopt::roundoff_limited& e) {
    // NLopt: "the optimization still typically returns a useful result"; reported, not a failure.
    return {std::string("roundoff limited: ") + e.what(), false};
  } catch (const std::exception& e) {
    return {std::string("stopped: ") + e.what(), true};
  }
}

nlopt::opt local_opt(const FitOptions& o, unsigned n, int max_evaluations) {
  nlopt::opt opt(local_algorithm(o.local), n);
  opt.set_maxeval(std::max(max_evaluations, 1));
  opt.set_xtol_abs(o.local_xtol);
  opt.set_initial_step(o.local_initial_step);
  return opt;
}

// The objective with parameter i at normalised value t and the others re-optimised locally from
// `others` (Reoptimize) or held there (Fixed). `others` receives the re-optimised point.
double profile_value(const FitProblem& p, const FitOptions& o, std::size_t i, double t, std::vector<double>& others,
                     int& evaluations, int& failed) {
  Objective obj;
  obj.problem = &p;
  obj.options = &o;
  obj.u = others;
  obj.u[i] = t;
  const std::size_t n = p.parameters.size();
  if (o.profile == FitProfileMode::Fixed || n == 1) {
    const double f = obj(std::vector<double>{});
    evaluations += obj.evaluations;
    failed += obj.failed;
    return f;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (j != i) obj.free.push_back(static_cast<int>(j));
  }
  nlopt::opt opt = local_opt(o, static_cast<unsigned>(n - 1), o.profile_evaluations);
  run_nlopt(opt, obj, 0);
  evaluations += obj.evaluations;
  failed += obj.failed;
  if (!obj.best_u.empty()) others = obj.best_u;
  return obj.best;
}

Profile profile_parameter(const FitProblem& p, const FitOptions& o, const std::vector<double>& u_best, double f_best,
                          std::size_t i, int& failed) {
  Profile pr;
  const double threshold = f_best + o.profile_threshold;
  std::vector<std::pair<double, double>> seen{{u_best[i], f_best}};  // (normalised value, objective)
  auto value_at = [&](double t, std::vector<double>& others) {
    const double f = profile_value(p, o, i, t, others, pr.evaluations, failed);
    seen.emplace_back(t, f);
    return f;
  };
  double edge[2] = {u_best[i], u_best[i]};
  bool at_bound[2] = {false, false};
  for (int side = 0; side < 2; ++side) {
    const double dir = side == 0 ? -1.0 : 1.0;
    const double bound = side == 0 ? 0.0 : 1.0;
    double t_in = u_best[i];
    std::vector<double> others_in = u_best;
    double step = o.profile_first_step;
    while (true) {
      if (t_in == bound) {
        at_bound[side] = true;
        break;
      }
      const double t = std::clamp(u_best[i] + dir * step, 0.0, 1.0);
      std::vector<double> others = others_in;
      if (value_at(t, others) <= threshold) {
        t_in = t;
        others_in = others;
        step *= 2.0;
        continue;
      }
      double t_out = t;
      for (int k = 0; k < o.profile_bisections; ++k) {
        const double m = 0.5 * (t_in + t_out);
        std::vector<double> om = others_in;
        if (value_at(m, om) <= threshold) {
          t_in = m;
          others_in = om;
        } else {
          t_out = m;
        }
      }
      break;
    }
    edge[side] = t_in;
  }
  // The rise half-way to each edge, the others re-optimised from the best point.
  double rise[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  for (int side = 0; side < 2; ++side) {
    if (edge[side] == u_best[i]) continue;
    std::vector<double> others = u_best;
    rise[side] = value_at(0.5 * (u_best[i] + edge[side]), others) - f_best;
  }
  const auto& d = p.parameters[i].def;
  auto si = [&](double t) { return d.lower + t * (d.upper - d.lower); };
  pr.lower = si(edge[0]);
  pr.upper = si(edge[1]);
  pr.lower_at_bound = at_bound[0];
  pr.upper_at_bound = at_bound[1];
  pr.rise_lower = rise[0];
  pr.rise_upper = rise[1];
  std::sort(seen.begin(), seen.end());
  for (const auto& [t, f] : seen) pr.points.push_back({si(t), f});

  // What the evidence determines (FitOptions): a bound reached, most of the bounds inside, or a
  // flat bottom on both sides of the best point (a side that is the edge itself is not flat).
  if (pr.lower_at_bound || pr.upper_at_bound) pr.reasons.push_back(Undetermined::ReachesBound);
  if (edge[1] - edge[0] > o.undetermined_width) pr.reasons.push_back(Undetermined::Wide);
  const double flat = o.flat_rise * o.profile_threshold;
  const bool flat_lower = !(rise[0] >= flat), flat_upper = !(rise[1] >= flat);  // NaN: no side
  const bool some_side = !std::isnan(rise[0]) || !std::isnan(rise[1]);
  if (some_side && flat_lower && flat_upper) pr.reasons.push_back(Undetermined::Flat);
  pr.determined = pr.reasons.empty();
  return pr;
}

FitQuality assess_quality(const Evaluation& best, const FitOptions& o) {
  FitQuality q;
  if (!best.ok) return q;
  q.objective = best.objective;
  for (const auto& t : best.targets) {
    for (const auto& res : t.residuals) {
      ++q.residuals;
      if (std::abs(res.scaled) > q.max_abs_residual) {
        q.max_abs_residual = std::abs(res.scaled);
        q.worst = t.name + "." + res.name;
      }
    }
  }
  if (q.residuals == 0) return q;
  q.objective_limit = geom::chi_square_quantile(q.residuals, o.inconsistent_probability);
  char buf[256];
  if (q.max_abs_residual > o.inconsistent_residual) {
    std::snprintf(buf, sizeof buf, "the residual of %s is %.3g tolerances (the limit is %.3g)", q.worst.c_str(),
                  q.max_abs_residual, o.inconsistent_residual);
    q.reason = buf;
  } else if (q.objective > q.objective_limit) {
    std::snprintf(buf, sizeof buf, "the objective %.4g is above %.4g, the %.4g quantile of chi-square with %d degrees of freedom",
                  q.objective, q.objective_limit, 1.0 - o.inconsistent_probability, q.residuals);
    q.reason = buf;
  }
  q.consistent = q.reason.empty();
  return q;
}

}  // namespace

FitOptions fit_options_defaults() { return FitOptions{}; }

const char* undetermined_name(Undetermined u) {
  switch (u) {
    case Undetermined::ReachesBound: return "reaches_bound";
    case Undetermined::Wide: return "wide";
    case Undetermined::Flat: return "flat";
  }
  return "?";
}

scenario::FitSpec fit_configuration(const scenario::Scenario& s, const std::string& variant) {
  if (!s.fit) {
    throw InputError({s.file, 0, "fit"}, "missing table: `crashfit fit` needs a [fit] section with [[fit.parameters]] and "
                                         "[[fit.targets]] (docs/scenario-format.md)");
  }
  scenario::FitSpec f = *s.fit;
  if (variant.empty()) return f;
  std::string names;
  for (const auto& v : s.fit->variants) {
    names += (names.empty() ? "\"" : ", \"") + v.name + "\"";
    if (v.name != variant) continue;
    f.variant = v.name;
    f.description = v.description;
    f.parameters.insert(f.parameters.end(), v.parameters.begin(), v.parameters.end());
    f.targets.insert(f.targets.end(), v.targets.begin(), v.targets.end());
    return f;
  }
  InputLocation where = s.fit->where;
  if (where.file.empty()) where.file = s.file;
  where.key = "fit.variants";
  throw InputError(where, "unknown fit variant \"" + variant + "\": " +
                              (names.empty() ? std::string("the [fit] section has no [fit.variants.NAME] tables")
                                             : "expected one of " + names));
}

FitOptions fit_options(const scenario::FitSpec& def) {
  FitOptions o = fit_options_defaults();
  if (def.global) o.global = *def.global;
  if (def.local) o.local = *def.local;
  if (def.max_evaluations) o.max_evaluations = *def.max_evaluations;
  if (def.time_budget_s) o.time_budget_s = *def.time_budget_s;
  if (def.global_share) o.global_share = *def.global_share;
  if (def.multistart) o.multistart = *def.multistart;
  if (def.profile) o.profile = *def.profile;
  if (def.profile_evaluations) o.profile_evaluations = *def.profile_evaluations;
  return o;
}

FitResult run_fit(const FitProblem& p, const FitOptions& o, const FitProgress& progress) {
  if (!tolerances_known(p)) {
    throw InputError({p.base.file, 0, "fit.targets"},
                     "an edr_dv target without a tolerance takes the Monte Carlo's spread of its EDR; run it through "
                     "inference::fill_edr_tolerances (crashfit fit and posterior do), or give tolerance = \"1 mph\"");
  }
  FitResult r;
  r.options = o;
  r.seed = p.base.seed;
  const std::size_t n = p.parameters.size();
  const auto t0 = Clock::now();

  Objective obj;
  obj.problem = &p;
  obj.options = &o;
  obj.trace = &r.trace;
  obj.failures = &r.failure_examples;
  obj.progress = &progress;
  obj.budget = o.max_evaluations;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& d = p.parameters[i].def;
    obj.u.push_back((d.initial - d.lower) / (d.upper - d.lower));
    obj.free.push_back(static_cast<int>(i));
  }
  // The initial point is evaluated first, so the result is never worse than the start.
  obj.stage = 1;
  obj(std::vector<double>(obj.u));

  // Stage 1: global.
  const int global_budget = std::max(1, static_cast<int>(std::lround(o.global_share * o.max_evaluations)) - 1);
  if (o.global != FitGlobalAlgorithm::None) {
    nlopt::algorithm a = nlopt::GN_DIRECT_L;
    if (o.global == FitGlobalAlgorithm::Crs2Lm) a = nlopt::GN_CRS2_LM;
    if (o.global == FitGlobalAlgorithm::Mlsl) a = nlopt::G_MLSL_LDS;
    StageStatus st;
    try {
      nlopt::opt g(a, static_cast<unsigned>(n));
      g.set_maxeval(global_budget);
      g.set_maxtime(o.time_budget_s);
      if (o.global == FitGlobalAlgorithm::Mlsl) {
        g.set_population(static_cast<unsigned>(o.multistart));
        g.set_local_optimizer(local_opt(o, static_cast<unsigned>(n), global_budget));
      }
      obj.u = obj.best_u;
      st = run_nlopt(g, obj, p.base.seed);
    } catch (const std::exception& e) {
      st = {std::string("stopped: ") + e.what(), true};
    }
    r.global_status = st.text;
    if (st.failed) r.solver_failure = "NLopt's global stage: " + st.text;
  } else {
    r.global_status = "no global stage";
  }
  r.x_global = obj.x_of(obj.best_u);
  r.objective_global = obj.best;
  if (r.global_status == "time budget reached") r.time_budget_hit = true;

  // Stage 2: local, from the best point so far, with the evaluations and time left.
  const int local_budget = o.max_evaluations - obj.evaluations;
  const double time_left = o.time_budget_s - seconds_since(t0);
  if (local_budget > 0 && time_left > 0.0) {
    obj.stage = 2;
    StageStatus st;
    try {
      nlopt::opt l = local_opt(o, static_cast<unsigned>(n), local_budget);
      l.set_maxtime(time_left);
      obj.u = obj.best_u;
      st = run_nlopt(l, obj, p.base.seed);
    } catch (const std::exception& e) {
      st = {std::string("stopped: ") + e.what(), true};
    }
    r.local_status = st.text;
    if (st.failed && r.solver_failure.empty()) r.solver_failure = "NLopt's local stage: " + st.text;
    if (r.local_status == "time budget reached") r.time_budget_hit = true;
  } else {
    r.local_status = local_budget > 0 ? "skipped: time budget used up" : "skipped: evaluation budget used up";
    if (local_budget > 0) r.time_budget_hit = true;
  }
  r.evaluations = obj.evaluations;
  r.failed_evaluations = obj.failed;
  r.wall_s = seconds_since(t0);
  const std::vector<double> u_best = obj.best_u;
  r.x_best = obj.x_of(u_best);
  r.best = evaluate(p, r.x_best);
  r.quality = assess_quality(r.best, o);

  // The profiles re-run the local stage, so they are skipped when NLopt failed.
  if (o.profile != FitProfileMode::None && r.best.ok && r.solver_failure.empty()) {
    const auto tp = Clock::now();
    r.profiles.resize(n);
    std::vector<int> failed(n, 0);
    std::mutex progress_mutex;
    int done = 0;
    if (progress) progress("profiles", 0, static_cast<int>(n));
    const int threads = o.threads > 0 ? static_cast<int>(o.threads) : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          r.profiles[i] = profile_parameter(p, o, u_best, obj.best, i, failed[i]);
          if (progress) {
            const std::lock_guard<std::mutex> lock(progress_mutex);
            progress("profiles", ++done, static_cast<int>(n));
          }
        }
      });
    });
    for (std::size_t i = 0; i < n; ++i) {
      r.profile_evaluations += r.profiles[i].evaluations;
      r.profile_failed_evaluations += failed[i];
    }
    r.profile_wall_s = seconds_since(tp);
  }
  return r;
}

}  // namespace crashfit::optimizer

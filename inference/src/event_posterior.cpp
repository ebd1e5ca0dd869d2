#include "inference/event_posterior.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sim/impact_stage.h"
#include "uncertainty/rng.h"
#include "geom/special_functions.h"
#include "units/input_error.h"

namespace crashfit::inference {

namespace {

using scenario::FitPriorKind;
using units::Dimension;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The prior's streams: a domain separate from the sampler's and the Monte Carlo's under the same seed.
constexpr std::uint64_t kPriorDomain = 0x5052494F52ull;  // "PRIOR"

// log p(x) of one parameter's prior up to a constant; −inf outside its support.
double log_prior_of(const optimizer::Parameter& q, double x) {
  const scenario::FitPriorSpec& pr = q.def.prior;
  const double lo = q.def.lower, hi = q.def.upper;
  if (!(x >= lo && x <= hi)) return -kInf;
  switch (pr.kind) {
    case FitPriorKind::Uniform: return 0.0;
    case FitPriorKind::Normal: {
      const double z = (x - pr.mean) / pr.sd;
      return -0.5 * z * z;
    }
    case FitPriorKind::Triangular: {
      // The triangular density on [lo, hi] with mode c: 2(x − lo)/((hi − lo)(c − lo)) below c,
      // 2(hi − x)/((hi − lo)(hi − c)) above, 2/(hi − lo) at c.
      const double c = pr.mode, w = hi - lo;
      const double f = x < c ? 2.0 * (x - lo) / (w * (c - lo)) : x > c ? 2.0 * (hi - x) / (w * (hi - c)) : 2.0 / w;
      return f > 0.0 ? std::log(f) : -kInf;
    }
  }
  return -kInf;
}

double sample_prior_of(const optimizer::Parameter& q, uncertainty::Stream& g) {
  const scenario::FitPriorSpec& pr = q.def.prior;
  const double lo = q.def.lower, hi = q.def.upper;
  switch (pr.kind) {
    case FitPriorKind::Uniform: return uncertainty::sample_uniform(g, lo, hi);
    case FitPriorKind::Normal: {
      // The normal truncated to [lo, hi] by its inverse CDF: u uniform on [Φ(a), Φ(b)].
      const double a = geom::normal_cdf((lo - pr.mean) / pr.sd);
      const double b = geom::normal_cdf((hi - pr.mean) / pr.sd);
      const double u = std::clamp(a + (b - a) * g.uniform01(), 1e-300, 1.0 - 1e-16);
      return std::clamp(pr.mean + pr.sd * geom::normal_quantile(u), lo, hi);
    }
    case FitPriorKind::Triangular: return uncertainty::sample_triangular(g, lo, pr.mode, hi);
  }
  return lo;
}

std::string prior_text(const optimizer::Parameter& q) {
  const scenario::FitPriorSpec& pr = q.def.prior;
  switch (pr.kind) {
    case FitPriorKind::Uniform: return "uniform";
    case FitPriorKind::Normal: return "normal";
    case FitPriorKind::Triangular: return "triangular";
  }
  return "uniform";
}

// The nearest-rank quantile of sorted values: the ⌈p·n⌉-th smallest.
double sorted_quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const auto n = static_cast<double>(sorted.size());
  const auto r = static_cast<std::size_t>(std::max(1.0, std::ceil(p * n)));
  return sorted[std::min(r, sorted.size()) - 1];
}

// Runs f(i) for i in [0, n) on `threads` threads (0: the default), each i independent: the result
// does not depend on the number of threads.
template <class F>
void parallel_indices(std::size_t n, unsigned threads, F&& f) {
  tbb::task_arena arena(threads > 0 ? static_cast<int>(threads) : tbb::task_arena::automatic);
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { f(i); }); });
}

// The derived quantities of the draws theta(i), i in [0, n), into out + i·m, each thread on its own
// workspace; ok[i] says whether the impact stage succeeded.
template <class Theta>
void parallel_derived(const optimizer::FitProblem& p, std::size_t n, unsigned threads, Theta&& theta, double* out,
                      std::size_t m, std::vector<char>& ok) {
  tbb::enumerable_thread_specific<optimizer::Workspace> workspaces([&p] { return optimizer::make_workspace(p); });
  parallel_indices(n, threads, [&](std::size_t i) { ok[i] = derived_values(p, theta(i), out + i * m, workspaces.local()) ? 1 : 0; });
}

// Every stored draw of the part, in chain-layout order (ensemble, step, walker).
std::vector<const double*> draw_pointers(const uncertainty::PosteriorPart& part) {
  const std::size_t d = uncertainty::dimension(part);
  std::vector<const double*> out;
  for (const auto& run : part.runs) {
    for (std::size_t k = 0; k < run.stored_steps * part.sampling_walkers; ++k) out.push_back(run.theta.data() + k * d);
  }
  return out;
}

}  // namespace

PosteriorDef posterior_defaults() { return PosteriorDef{}; }

bool is_constant(const uncertainty::Summary& s) { return !(s.sd > 1e-9 * std::max(1.0, std::abs(s.mean))); }

std::vector<DerivedName> derived_names(const optimizer::FitProblem& p) {
  std::vector<DerivedName> out;
  const scenario::ImpactSpec& imp = *p.base.impact;
  std::vector<std::string> ids{imp.vehicle_1};
  if (!imp.object) ids.push_back(imp.vehicle_2);
  for (const std::string& id : ids) {
    out.push_back({id + ".impact_speed_mps", Dimension::Speed});
    out.push_back({id + ".dv_cg_x_mps", Dimension::Speed});
    out.push_back({id + ".dv_cg_y_mps", Dimension::Speed});
    out.push_back({id + ".dv_cg_mps", Dimension::Speed});
    out.push_back({id + ".pdof_rad", Dimension::Angle});
    out.push_back({id + ".domega_radps", Dimension::AngularRate});
  }
  out.push_back({"closing_speed_mps", Dimension::Speed});
  out.push_back({"energy_lost_j", Dimension::Energy});
  return out;
}

bool derived_values(const optimizer::FitProblem& p, const double* theta, double* out) {
  optimizer::Workspace ws = optimizer::make_workspace(p);
  return derived_values(p, theta, out, ws);
}

bool derived_values(const optimizer::FitProblem& p, const double* theta, double* out, optimizer::Workspace& ws) {
  const std::size_t m = derived_names(p).size();
  std::fill(out, out + m, kNaN);
  try {
    optimizer::set_parameters(p, theta, ws.model);
    const sim::ImpactStage st = sim::run_impact_stage(ws.model.impact, sim::impact_stage_defaults());
    if (st.result.status != sim::ImpactStatus::Ok) return false;
    const sim::BodyState* pre[] = {&st.input.state_1, &st.input.state_2};
    const sim::BodyImpact* post[] = {&st.result.body_1, &st.result.body_2};
    const int n = sim::vehicle_count(st);
    std::size_t j = 0;
    for (int k = 0; k < n; ++k) {
      out[j++] = pre[k]->v_W_mps.norm();
      out[j++] = post[k]->dv_B_mps.x();
      out[j++] = post[k]->dv_B_mps.y();
      out[j++] = post[k]->dv_B_mps.norm();
      out[j++] = post[k]->pdof_rad;
      out[j++] = post[k]->dyaw_rate_radps;
    }
    // Appendix 1: the closing speed |v_1i − v_2i| of the CGs (a fixed object is at rest).
    out[j++] = (n == 2 ? (pre[0]->v_W_mps - pre[1]->v_W_mps) : pre[0]->v_W_mps).norm();
    out[j++] = st.result.energy_lost_J;
    return true;
  } catch (const InputError&) {
    return false;
  } catch (const ComputationError&) {
    return false;
  }
}

uncertainty::Evaluation log_posterior(const optimizer::FitProblem& p, const double* theta, optimizer::Workspace& ws) {
  const std::size_t d = p.parameters.size();
  double lp = 0.0;
  for (std::size_t i = 0; i < d; ++i) lp += log_prior_of(p.parameters[i], theta[i]);
  if (!(lp > -kInf)) return {-kInf, true};
  const optimizer::Evaluation& ev = optimizer::evaluate(p, theta, ws);
  if (!ev.ok) return {kNaN, false};
  return {lp - 0.5 * ev.chi_square, true};
}

uncertainty::Evaluation log_posterior(const optimizer::FitProblem& p, const double* theta) {
  optimizer::Workspace ws = optimizer::make_workspace(p);
  return log_posterior(p, theta, ws);
}

uncertainty::Target posterior_target(const optimizer::FitProblem& p) {
  std::vector<double> lo, hi;
  for (const auto& q : p.parameters) {
    lo.push_back(q.def.lower);
    hi.push_back(q.def.upper);
  }
  uncertainty::Target t = uncertainty::make_target<optimizer::Workspace>(
      std::move(lo), std::move(hi), [&p] { return optimizer::make_workspace(p); },
      [&p](const double* theta, optimizer::Workspace& ws) { return log_posterior(p, theta, ws); });
  t.sample_prior = [&p](uncertainty::Stream& g, double* theta) {
    for (std::size_t i = 0; i < p.parameters.size(); ++i) theta[i] = sample_prior_of(p.parameters[i], g);
  };
  return t;
}

Statement parse_statement(const std::string& text, const optimizer::FitProblem& p) {
  const InputLocation where{"", 0, "--probability"};
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::size_t op = text.find_first_of("<>");
  if (op == std::string::npos) {
    throw InputError(where, "expected a statement such as \"buick.speed > 30 mph\" (NAME > VALUE, >=, < or <=), got \"" +
                                text + "\"");
  }
  Statement st;
  st.text = text;
  st.greater = text[op] == '>';
  const std::size_t value_at = op + 1 + (op + 1 < text.size() && text[op + 1] == '=' ? 1 : 0);
  const std::string name = trim(text.substr(0, op));
  const std::string value = trim(text.substr(value_at));
  const std::vector<DerivedName> derived = derived_names(p);
  std::vector<std::string> names;
  std::vector<Dimension> dims;
  for (const auto& q : p.parameters) {
    names.push_back(q.name);
    dims.push_back(q.dimension);
  }
  for (const auto& q : derived) {
    names.push_back(q.name);
    dims.push_back(q.dimension);
  }
  std::size_t found = names.size();
  for (std::size_t i = 0; i < names.size() && found == names.size(); ++i) {
    const std::string& n = names[i];
    const std::size_t cut = n.rfind('_');
    const bool suffix_free = i >= p.parameters.size() && cut != std::string::npos && n.substr(0, cut) == name;
    if (n == name || suffix_free) found = i;
  }
  if (found == names.size()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(where, "unknown quantity \"" + name + "\" in \"" + text + "\": expected one of " + list);
  }
  const units::ParseResult r = units::parse_as(value, dims[found]);
  if (!r.ok()) {
    throw InputError(where, "the value \"" + value + "\" of \"" + text + "\": " + r.message + " (" + names[found] + " is " +
                                std::string(units::dimension_name(dims[found])) + ")");
  }
  st.quantity = found;
  st.value_si = r.quantity.value_si;
  return st;
}

uncertainty::SamplerConfig sampler_config(const optimizer::FitProblem& p, const PosteriorDef& def) {
  const std::size_t d = p.parameters.size();
  uncertainty::SamplerConfig cfg;
  cfg.walkers = def.walkers > 0 ? def.walkers : std::max<std::size_t>(20 * d, 16);
  cfg.ensembles = def.ensembles;
  cfg.def.mode_jump_fraction = def.mode_jump_fraction;
  cfg.def.kde_fraction = def.kde_fraction;
  cfg.def.warmup_kernels = def.warmup_kernels;
  const std::size_t G = uncertainty::walkers_draw_independently(cfg.def) && def.sampling_walkers > 0
                            ? std::min(def.sampling_walkers, cfg.walkers)
                            : cfg.walkers;
  cfg.def.sampling_walkers = G;
  const std::uint64_t per_step = cfg.ensembles * G;
  cfg.steps = per_step > 0 ? def.draws / per_step : 0;
  if (cfg.steps < 4) {
    throw InputError({"", 0, "--draws"}, "at least 4 stored steps of every walker are needed: --draws " + std::to_string(def.draws) +
                                             " gives " + std::to_string(cfg.steps) + " with " + std::to_string(cfg.ensembles) +
                                             " ensembles of " + std::to_string(G) + " sampling walkers (at least " +
                                             std::to_string(4 * per_step) + ")");
  }
  // Half the stored steps that the draws would take with all W walkers moving.
  const std::uint64_t all_walkers_steps = def.draws / (cfg.ensembles * cfg.walkers);
  cfg.warmup_steps = def.warmup_steps > 0 ? def.warmup_steps : std::max<std::uint64_t>(all_walkers_steps / 2, 1);
  cfg.target_ess = def.target_ess;
  cfg.threads = def.threads;
  cfg.init.kind = uncertainty::InitKind::Prior;
  for (const auto& q : p.parameters) cfg.names.push_back(q.name);
  return cfg;
}

EventPosterior summarise_event_posterior(const optimizer::FitProblem& p, const PosteriorDef& def,
                                         uncertainty::PosteriorPart part, const std::vector<Statement>& statements) {
  EventPosterior r;
  const std::size_t d = p.parameters.size();
  for (const auto& run : part.runs) {
    for (const uncertainty::MoveCounts* c : {&run.warmup, &run.sampling}) {
      r.evaluations += c->proposals - c->outside;
      r.failed += c->failed;
    }
    r.evaluations += part.walkers + run.init_failed;
    r.failed += run.init_failed;
  }
  r.acceptance = uncertainty::acceptance_fraction(uncertainty::total_counts(part, true));
  r.wall_s = part.wall_time_s;
  if (part.status == uncertainty::SamplerStatus::InitFailed || part.runs.empty()) {
    r.warnings.push_back("no start: some walker found no parameters whose event simulates in " +
                         std::to_string(uncertainty::sampler_defaults().init_attempts) + " draws from the prior");
    r.part = std::move(part);
    return r;
  }
  if (part.status == uncertainty::SamplerStatus::EssNotReached) {
    r.warnings.push_back("the target ESS was not reached within the draws");
  }
  const uncertainty::ChainLayout layout = uncertainty::chain_layout(part);
  const unsigned threads = def.threads;

  // The prior, by draws: the same for every quantity, parameters and derived alike.
  const std::vector<DerivedName> dnames = derived_names(p);
  const std::size_t m = dnames.size();
  std::vector<double> prior_theta(def.prior_draws * d), prior_derived(def.prior_draws * m);
  std::vector<char> prior_ok(def.prior_draws, 0);
  for (std::size_t n = 0; n < def.prior_draws; ++n) {
    uncertainty::Stream g(uncertainty::stream_key(part.seed, kPriorDomain, n, 0));
    for (std::size_t i = 0; i < d; ++i) prior_theta[n * d + i] = sample_prior_of(p.parameters[i], g);
  }
  parallel_derived(p, def.prior_draws, threads, [&](std::size_t n) { return &prior_theta[n * d]; }, prior_derived.data(), m,
                   prior_ok);
  const auto prior_interval = [&](const std::vector<double>& values, std::size_t stride, std::size_t j, bool needs_ok) {
    std::vector<double> v;
    for (std::size_t n = 0; n < def.prior_draws; ++n)
      if (!needs_ok || prior_ok[n]) v.push_back(values[n * stride + j]);
    std::sort(v.begin(), v.end());
    return std::pair{sorted_quantile(v, 0.025), sorted_quantile(v, 0.975)};
  };

  double tau_max = 1.0;
  for (std::size_t i = 0; i < d; ++i) {
    QuantityResult q;
    q.name = p.parameters[i].name;
    q.dimension = p.parameters[i].dimension;
    q.prior = prior_text(p.parameters[i]);
    std::tie(q.prior_q025, q.prior_q975) = prior_interval(prior_theta, d, i, false);
    q.summary = uncertainty::summarise_parameter(part, i);
    if (std::isfinite(q.summary.tau)) tau_max = std::max(tau_max, q.summary.tau);
    r.parameters.push_back(std::move(q));
  }

  // The derived quantities of every stored draw: the impulse stage only.
  const std::vector<const double*> draws = draw_pointers(part);
  const std::size_t S = draws.size();
  std::vector<double> derived(S * m);
  std::vector<char> derived_ok(S, 0);
  parallel_derived(p, S, threads, [&](std::size_t k) { return draws[k]; }, derived.data(), m, derived_ok);
  const bool all_ok = std::all_of(derived_ok.begin(), derived_ok.end(), [](char c) { return c != 0; });
  std::vector<std::vector<double>> columns(m, std::vector<double>(S));
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t k = 0; k < S; ++k) columns[j][k] = derived[k * m + j];
    QuantityResult q;
    q.name = dnames[j].name;
    q.dimension = dnames[j].dimension;
    q.prior = "derived";
    std::tie(q.prior_q025, q.prior_q975) = prior_interval(prior_derived, m, j, true);
    q.ok = all_ok;
    if (all_ok) q.summary = uncertainty::summarise(columns[j], layout);
    r.derived.push_back(std::move(q));
  }
  if (!all_ok) {
    r.warnings.push_back(std::to_string(std::count(derived_ok.begin(), derived_ok.end(), 0)) +
                         " accepted draws gave no impact stage for the derived quantities: they are not summarised");
  }

  // The posterior predictive: nearly independent draws (walkers at steps spaced by τ) to rest.
  const auto stride = static_cast<std::size_t>(std::ceil(tau_max));
  const std::uint64_t stored = part.runs.front().stored_steps;
  const std::size_t available = part.runs.size() * part.sampling_walkers * static_cast<std::size_t>(1 + (stored - 1) / stride);
  const std::size_t count = std::min(def.predictive_draws, available);
  std::vector<double> pred_theta(count * d);
  if (count > 0 && uncertainty::independent_draws(part, count, stride, pred_theta.data())) {
    std::vector<optimizer::Evaluation> evs(count);
    parallel_indices(count, threads, [&](std::size_t n) {
      evs[n] = optimizer::evaluate(p, std::vector<double>(pred_theta.begin() + n * d, pred_theta.begin() + (n + 1) * d));
    });
    const optimizer::Evaluation* shape = nullptr;
    for (const auto& e : evs)
      if (e.ok && shape == nullptr) shape = &e;
    if (shape != nullptr) {
      for (std::size_t t = 0; t < shape->targets.size(); ++t) {
        for (std::size_t k = 0; k < shape->targets[t].residuals.size(); ++k) {
          const optimizer::Residual& res = shape->targets[t].residuals[k];
          PredictiveResult pr;
          pr.target = shape->targets[t].name;
          pr.residual = res.name;
          pr.dimension = res.dimension;
          pr.documented = res.documented;
          pr.sigma = res.sigma;
          std::vector<double> v;
          for (const auto& e : evs)
            if (e.ok) v.push_back(e.targets[t].residuals[k].simulated);
          std::sort(v.begin(), v.end());
          pr.draws = v.size();
          double sum = 0.0;
          for (double x : v) sum += x;
          pr.mean = sum / static_cast<double>(v.size());
          double ss = 0.0;
          for (double x : v) ss += (x - pr.mean) * (x - pr.mean);
          pr.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
          pr.q05 = sorted_quantile(v, 0.05);
          pr.q95 = sorted_quantile(v, 0.95);
          r.predictive.push_back(std::move(pr));
        }
      }
    }
  }

  for (const Statement& st : statements) {
    std::vector<double> indicator(S);
    for (std::size_t k = 0; k < S; ++k) {
      const double x = st.quantity < d ? draws[k][st.quantity] : columns[st.quantity - d][k];
      indicator[k] = (st.greater ? x > st.value_si : x < st.value_si) ? 1.0 : 0.0;
    }
    r.probabilities.push_back({st, uncertainty::estimate_probability(indicator, layout)});
  }

  // One warning naming every quantity whose R̂ exceeds the bound (a constant, such as the speed of a
  // vehicle at rest, has no R̂). R̂ ≈ √(1 + τ/n) for halves of n steps even at stationarity, so a
  // short run warns though its MCSEs are close (docs/validation.md, "Are the ESS and the MCSE right").
  std::string unconverged;
  for (const auto* list : {&r.parameters, &r.derived}) {
    for (const QuantityResult& q : *list) {
      if (q.ok && !is_constant(q.summary) && !(q.summary.rhat <= def.rhat_warn)) {
        unconverged += (unconverged.empty() ? "" : ", ") + q.name + " " + units::format_number(q.summary.rhat, 3);
      }
    }
  }
  if (!unconverged.empty()) {
    r.warnings.push_back("R̂ > " + units::format_number(def.rhat_warn, 3) + " (the ensembles have not yet run long enough "
                         "to show that they agree, so the intervals and the ESS may still change; run more --draws): " +
                         unconverged);
  }
  r.part = std::move(part);
  return r;
}

EventPosterior run_event_posterior(const optimizer::FitProblem& p, const PosteriorDef& def,
                                   const uncertainty::SamplerConfig& cfg, const std::vector<Statement>& statements) {
  if (!optimizer::tolerances_known(p)) {
    throw InputError({p.base.file, 0, "fit.targets"}, "an edr_dv target waits for its Monte Carlo σ (inference::fill_edr_tolerances)");
  }
  const uncertainty::Target target = posterior_target(p);
  uncertainty::PosteriorPart part = uncertainty::run_sampler(target, cfg);
  return summarise_event_posterior(p, def, std::move(part), statements);
}

}  // namespace crashfit::inference

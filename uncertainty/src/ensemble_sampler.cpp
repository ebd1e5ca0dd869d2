#include "uncertainty/ensemble_sampler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "uncertainty/kde_proposal.h"
#include "units/input_error.h"

namespace crashfit::uncertainty {
namespace {

// π's first 64 fractional bits: an arbitrary constant that separates the sampler's streams from
// the Monte Carlo's (which key stream_key with the scenario seed itself).
constexpr std::uint64_t kSamplerDomain = 0x243F6A8885A308D3ull;

[[noreturn]] void fail(const std::string& key, const std::string& message) {
  throw InputError({"", 0, key}, message);
}

bool valid(const Evaluation& ev) { return ev.ok && !std::isnan(ev.log_density) && ev.log_density != INFINITY; }

bool inside(const double* theta, const std::vector<double>& lo, const std::vector<double>& hi) {
  for (std::size_t i = 0; i < lo.size(); ++i) {
    if (!(theta[i] >= lo[i] && theta[i] <= hi[i])) return false;
  }
  return true;
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

// Which warm-up steps give the sampling phase's kernels: of the last ⌊w/2⌋ of the w warm-up steps,
// every stride-th counted back from the last, so that no more than `kernels` states are kept
// (at least the last step's). A state is kept after the step whose counter (steps done) is s.
std::uint64_t kernel_stride(std::uint64_t warmup, std::size_t walkers, std::uint64_t kernels) {
  const std::uint64_t per_step = std::max<std::uint64_t>(kernels / walkers, 1);
  return (warmup / 2 + per_step - 1) / per_step;
}
bool keeps_kernels(std::uint64_t s, std::uint64_t warmup, std::size_t walkers, std::uint64_t kernels) {
  const std::uint64_t span = warmup / 2;
  if (kernels == 0 || span == 0 || s > warmup || s + span <= warmup) return false;
  return (warmup - s) % kernel_stride(warmup, walkers, kernels) == 0;
}
// The number of steps kept: (w − s) takes the values 0 .. ⌊w/2⌋ − 1.
std::uint64_t kernel_steps(std::uint64_t warmup, std::size_t walkers, std::uint64_t kernels) {
  if (kernels == 0 || warmup / 2 == 0) return 0;
  const std::uint64_t stride = kernel_stride(warmup, walkers, kernels);
  return (warmup / 2 + stride - 1) / stride;
}

}  // namespace

std::uint64_t sampler_stream_key(std::uint64_t seed, std::uint64_t ensemble, std::uint64_t step, std::uint64_t walker) {
  return stream_key(mix64(seed ^ kSamplerDomain), ensemble, step, walker);
}

SamplerDef sampler_defaults() { return SamplerDef{}; }

bool walkers_draw_independently(const SamplerDef& def) { return def.kde_fraction == 1.0 && def.warmup_kernels > 0; }

struct EnsembleSampler::Ensemble {
  EnsembleDraws d;                  // the counters here are those of the part continued from
  std::vector<double> proposal;     // walkers × dim: each walker's proposal, its own scratch
  std::vector<MoveCounts> warmup;   // per walker, this run's
  std::vector<MoveCounts> sampling;
  std::vector<std::uint64_t> init_outside;
  std::vector<std::uint64_t> init_failed;
  std::vector<char> placed;
  KdeProposal kde;                  // the KDE move's q for the half being moved, from the other half
  KdeProposal fixed;                // the sampling phase's q, from the warm-up's kernels (d.kernels)
  std::vector<double> log_q;        // walkers: log q(X_k) under `fixed`, while log_q_known[k]
  std::vector<char> log_q_known;
  std::vector<double> kde_scratch;  // walkers × 2 dim: each walker's own scratch

  // This run's scratch and counters for `walkers` walkers, each placed already or not.
  void start_run(std::size_t walkers, std::size_t dim, bool walkers_placed) {
    proposal.assign(walkers * dim, 0.0);
    warmup.assign(walkers, MoveCounts{});
    sampling.assign(walkers, MoveCounts{});
    init_outside.assign(walkers, 0);
    init_failed.assign(walkers, 0);
    placed.assign(walkers, walkers_placed ? 1 : 0);
    resize(kde, walkers / 2, dim);
    kde_scratch.assign(walkers * 2 * dim, 0.0);
    log_q.assign(walkers, 0.0);
    log_q_known.assign(walkers, 0);
  }

  // The sampling phase's q from the kernels, once they are all kept (a fit that fails, with too
  // few kernels for a covariance, leaves the move to the other half).
  void fit_fixed(std::size_t dim, double bandwidth) {
    const std::size_t n = d.kernels.size() / dim;
    resize(fixed, n, dim);
    if (n > 0) fit_kde(fixed, d.kernels.data(), n, dim, bandwidth);
    std::fill(log_q_known.begin(), log_q_known.end(), 0);
  }
};

struct EnsembleSampler::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

namespace {

void validate(const Target& t, const SamplerConfig& c, std::size_t dim, std::uint64_t count) {
  assert(t.log_density);
  if (dim == 0) fail("posterior.parameters", "no free parameters: the posterior needs at least one");
  if (t.hi.size() != dim) fail("posterior.parameters", "the prior's box has " + std::to_string(t.lo.size()) +
                                                           " lower and " + std::to_string(t.hi.size()) + " upper bounds");
  for (std::size_t i = 0; i < dim; ++i) {
    if (!(t.lo[i] < t.hi[i])) {
      fail("posterior.parameters[" + std::to_string(i) + "]",
           "the prior's bounds must satisfy lo < hi, got [" + num(t.lo[i]) + ", " + num(t.hi[i]) + "]");
    }
  }
  if (!c.names.empty() && c.names.size() != dim) {
    fail("posterior.names", std::to_string(c.names.size()) + " names for " + std::to_string(dim) + " parameters");
  }
  const std::size_t min_walkers = std::max<std::size_t>(4, 2 * dim);
  if (c.walkers < min_walkers || c.walkers % 2 != 0) {
    fail("posterior.walkers", "expected an even number of walkers >= " + std::to_string(min_walkers) +
                                  " (at least twice the " + std::to_string(dim) + " parameters), got " +
                                  std::to_string(c.walkers));
  }
  if (c.ensembles < 1) fail("posterior.ensembles", "expected at least 1 ensemble (4 or more for R̂)");
  if (c.first_ensemble >= c.ensembles || count > c.ensembles - c.first_ensemble) {
    fail("posterior.ensembles", "ensembles [" + std::to_string(c.first_ensemble) + ", " +
                                    std::to_string(c.first_ensemble + count) + ") lie outside the study's 0.." +
                                    std::to_string(c.ensembles - 1));
  }
  if (c.steps < 4) {
    fail("posterior.steps", "expected at least 4 stored steps per ensemble (split-R̂ needs 2 per half), got " +
                                std::to_string(c.steps));
  }
  if (c.thin < 1) fail("posterior.thin", "expected a thinning of at least 1");
  if (c.target_ess) {
    if (!(*c.target_ess > 0.0) || !std::isfinite(*c.target_ess)) {
      fail("posterior.target_ess", "expected a positive target ESS, got " + num(*c.target_ess));
    }
    if (count != c.ensembles) {
      fail("posterior.target_ess", "a target ESS needs all " + std::to_string(c.ensembles) +
                                       " ensembles in one run; shards run a step count (or are continued)");
    }
  }
  if (!(c.def.stretch_a > 1.0) || !std::isfinite(c.def.stretch_a)) {
    fail("posterior.stretch_a", "the stretch move's a must be > 1, got " + num(c.def.stretch_a));
  }
  if (!(c.def.mode_jump_fraction >= 0.0 && c.def.mode_jump_fraction <= 1.0)) {
    fail("posterior.mode_jump_fraction", "the share of mode jumps must lie in [0, 1], got " + num(c.def.mode_jump_fraction));
  }
  if (!(c.def.kde_fraction >= 0.0 && c.def.mode_jump_fraction + c.def.kde_fraction <= 1.0)) {
    fail("posterior.kde_fraction", "the shares of mode jumps and KDE moves must each lie in [0, 1] and add up to at most 1, got " +
                                       num(c.def.mode_jump_fraction) + " and " + num(c.def.kde_fraction));
  }
  if (!(c.def.kde_bandwidth > 0.0) || !std::isfinite(c.def.kde_bandwidth)) {
    fail("posterior.kde_bandwidth", "the KDE's bandwidth scale must be positive and finite, got " + num(c.def.kde_bandwidth));
  }
  if (c.def.sampling_walkers > c.walkers) {
    fail("posterior.sampling_walkers", "expected at most the " + std::to_string(c.walkers) + " walkers per ensemble, got " +
                                           std::to_string(c.def.sampling_walkers));
  }
  if (c.def.sampling_walkers > 0 && c.def.sampling_walkers < c.walkers && !walkers_draw_independently(c.def)) {
    fail("posterior.sampling_walkers", "fewer sampling walkers (" + std::to_string(c.def.sampling_walkers) + ") than walkers (" +
                                           std::to_string(c.walkers) + ") need every move to be a KDE move on the warm-up's "
                                           "kernels (kde_fraction 1, warmup_kernels > 0), got kde_fraction " +
                                           num(c.def.kde_fraction) + " and warmup_kernels " + std::to_string(c.def.warmup_kernels));
  }
  if (c.def.init_attempts < 1) fail("posterior.init_attempts", "expected at least 1 attempt");
  if (c.target_ess && c.def.ess_check_every < 1) fail("posterior.ess_check_every", "expected at least 1 step");
  const Init& in = c.init;
  switch (in.kind) {
    case InitKind::Ball:
      if (in.centre.size() != dim || in.radius.size() != dim) {
        fail("posterior.init", "a ball start needs a centre and a radius for each of the " + std::to_string(dim) +
                                   " parameters");
      }
      if (!inside(in.centre.data(), t.lo, t.hi)) fail("posterior.init.centre", "the ball's centre lies outside the prior's box");
      for (std::size_t i = 0; i < dim; ++i) {
        if (!(in.radius[i] > 0.0) || !std::isfinite(in.radius[i])) {
          fail("posterior.init.radius", "a ball's radius must be positive and finite (walkers that start at one "
                                        "point cannot move), got " + num(in.radius[i]));
        }
      }
      break;
    case InitKind::Prior:
      if (!t.sample_prior) {
        for (std::size_t i = 0; i < dim; ++i) {
          if (!std::isfinite(t.lo[i]) || !std::isfinite(t.hi[i])) {
            fail("posterior.init", "a start dispersed over the prior needs a finite box or a prior sampler");
          }
        }
      }
      break;
    case InitKind::Given:
      if (in.given.size() != count * c.walkers * dim) {
        fail("posterior.init.given", "expected " + std::to_string(count * c.walkers * dim) +
                                         " start values (ensembles × walkers × parameters), got " +
                                         std::to_string(in.given.size()));
      }
      for (std::size_t w = 0; w < count * c.walkers; ++w) {
        if (!inside(in.given.data() + w * dim, t.lo, t.hi)) fail("posterior.init.given", "a start lies outside the prior's box");
      }
      break;
  }
}

}  // namespace

EnsembleSampler::EnsembleSampler(const Target& target, const SamplerConfig& cfg) : target_(&target) {
  dim_ = target.lo.size();
  const std::uint64_t count = cfg.ensemble_count > 0 ? cfg.ensemble_count
                              : cfg.first_ensemble < cfg.ensembles ? cfg.ensembles - cfg.first_ensemble
                                                                   : 0;
  validate(target, cfg, dim_, count);
  meta_.crashfit_version = cfg.crashfit_version;
  meta_.scenario_sha256 = cfg.scenario_sha256;
  meta_.seed = cfg.seed;
  meta_.names = cfg.names;
  if (meta_.names.empty()) {
    for (std::size_t i = 0; i < dim_; ++i) meta_.names.push_back("theta[" + std::to_string(i) + "]");
  }
  meta_.lo = target.lo;
  meta_.hi = target.hi;
  meta_.walkers = cfg.walkers;
  meta_.sampling_walkers = cfg.def.sampling_walkers > 0 ? cfg.def.sampling_walkers : cfg.walkers;
  meta_.ensembles = cfg.ensembles;
  meta_.warmup_steps = cfg.warmup_steps;
  meta_.thin = cfg.thin;
  meta_.stretch_a = cfg.def.stretch_a;
  meta_.mode_jump_fraction = cfg.def.mode_jump_fraction;
  meta_.kde_fraction = cfg.def.kde_fraction;
  meta_.warmup_kernels = cfg.def.kde_fraction > 0.0 ? cfg.def.warmup_kernels : 0;
  meta_.kde_bandwidth = cfg.def.kde_bandwidth;
  meta_.init = cfg.init.kind;
  if (cfg.init.kind == InitKind::Ball) {
    meta_.init_centre = cfg.init.centre;
    meta_.init_radius = cfg.init.radius;
  }
  init_attempts_ = static_cast<std::uint64_t>(cfg.def.init_attempts);
  ball_truncation_sd_ = cfg.def.ball_truncation_sd;
  start_threads(target, cfg.threads);

  ensembles_.resize(count);
  for (std::uint64_t e = 0; e < count; ++e) {
    Ensemble& E = ensembles_[e];
    E.d.index = cfg.first_ensemble + e;
    E.d.state_theta.assign(cfg.walkers * dim_, 0.0);
    E.d.state_log_density.assign(cfg.walkers, 0.0);
    E.start_run(cfg.walkers, dim_, false);
    // Room for the kernels and their fit, so that the step that fits them allocates nothing.
    const std::size_t n = cfg.walkers * kernel_steps(meta_.warmup_steps, cfg.walkers, meta_.warmup_kernels);
    E.d.kernels.reserve(n * dim_);
    resize(E.fixed, n, dim_);
  }
  place_walkers(cfg.init);
}

EnsembleSampler::EnsembleSampler(const Target& target, const PosteriorPart& from, unsigned threads)
    : target_(&target) {
  dim_ = target.lo.size();
  if (from.lo != target.lo || from.hi != target.hi) {
    fail("posterior.parameters", "the part to continue has another prior box than the target");
  }
  if (from.status == SamplerStatus::InitFailed) {
    fail("posterior.status", "the part to continue never placed its walkers (init_failed)");
  }
  meta_ = from;
  meta_.runs.clear();
  meta_.status = SamplerStatus::Ok;
  meta_.merged_parts = 0;
  start_threads(target, threads);
  ensembles_.resize(from.runs.size());
  for (std::size_t e = 0; e < from.runs.size(); ++e) {
    Ensemble& E = ensembles_[e];
    E.d = from.runs[e];
    E.start_run(from.walkers, dim_, true);
    E.fit_fixed(dim_, meta_.kde_bandwidth);
  }
  ready_ = true;
}

EnsembleSampler::~EnsembleSampler() = default;

void EnsembleSampler::start_threads(const Target& target, unsigned threads) {
  threads_ = threads > 0 ? threads : static_cast<unsigned>(tbb::this_task_arena::max_concurrency());
  meta_.threads = threads_;
  arena_ = std::make_unique<Arena>(static_cast<int>(threads_));
  for (unsigned i = 0; i < threads_; ++i) workspaces_.push_back(target.make_workspace ? target.make_workspace() : nullptr);
}

template <class F>
void EnsembleSampler::for_each_walker(std::size_t per_ensemble, F&& f) {
  const std::size_t total = ensembles_.size() * per_ensemble;
  if (threads_ == 1) {
    for (std::size_t i = 0; i < total; ++i) f(ensembles_[i / per_ensemble], i % per_ensemble, workspaces_[0].get());
    return;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, total), [&](const tbb::blocked_range<std::size_t>& r) {
      // The slot's own workspace: a slot runs one task at a time.
      void* ws = workspaces_[static_cast<std::size_t>(tbb::this_task_arena::current_thread_index())].get();
      for (std::size_t i = r.begin(); i < r.end(); ++i) f(ensembles_[i / per_ensemble], i % per_ensemble, ws);
    });
  });
}

void EnsembleSampler::place_walkers(const Init& init) {
  const Target& t = *target_;
  const std::size_t W = meta_.walkers;
  for_each_walker(W, [&](Ensemble& E, std::size_t k, void* ws) {
    double* x = E.d.state_theta.data() + k * dim_;
    Stream g(sampler_stream_key(meta_.seed, E.d.index, kInitStep, k));
    const std::uint64_t attempts = init.kind == InitKind::Given ? 1 : init_attempts_;
    for (std::uint64_t a = 0; a < attempts; ++a) {
      switch (init.kind) {
        case InitKind::Ball:
          for (std::size_t i = 0; i < dim_; ++i) {
            x[i] = init.centre[i] + init.radius[i] * sample_truncated_standard_normal(g, ball_truncation_sd_);
          }
          break;
        case InitKind::Prior:
          if (t.sample_prior) {
            t.sample_prior(g, x);
          } else {
            for (std::size_t i = 0; i < dim_; ++i) x[i] = sample_uniform(g, t.lo[i], t.hi[i]);
          }
          break;
        case InitKind::Given: {
          const std::size_t e = static_cast<std::size_t>(&E - ensembles_.data());
          std::copy_n(init.given.data() + (e * W + k) * dim_, dim_, x);
          break;
        }
      }
      if (!inside(x, t.lo, t.hi)) {
        ++E.init_outside[k];
        continue;
      }
      const Evaluation ev = t.log_density(x, ws);
      if (!valid(ev) || ev.log_density == -INFINITY) {
        ++E.init_failed[k];
        continue;
      }
      E.d.state_log_density[k] = ev.log_density;
      E.placed[k] = 1;
      break;
    }
  });
  ready_ = true;
  for (const Ensemble& E : ensembles_) {
    for (char p : E.placed) ready_ = ready_ && p;
  }
}

void EnsembleSampler::move_half(Ensemble& E, std::size_t k, std::size_t h, bool sampling, void* ws) {
  const Target& t = *target_;
  const std::size_t half = meta_.walkers / 2;
  const std::size_t other = h == 0 ? half : 0;
  const double a = meta_.stretch_a;
  Stream g(sampler_stream_key(meta_.seed, E.d.index, E.d.steps_done, k));
  double* xk = E.d.state_theta.data() + k * dim_;
  // The move's choice takes a uniform of its own only when a move other than the stretch is on,
  // so that the stretch-only sampler keeps its streams, and a sampler without KDE moves those it
  // had before they existed.
  enum class Move { Stretch, Jump, Kde };
  Move m = Move::Stretch;
  if (meta_.mode_jump_fraction > 0.0 || meta_.kde_fraction > 0.0) {
    const double c = g.uniform01();
    if (c < meta_.mode_jump_fraction) {
      if (half >= 2) m = Move::Jump;
    } else if (c < meta_.mode_jump_fraction + meta_.kde_fraction) {
      if ((sampling && E.fixed.clusters > 0) || E.kde.clusters > 0) m = Move::Kde;
    }
  }
  // The KDE move's q and its kernels: in the sampling phase the warm-up's, when they were fitted.
  const bool fixed = m == Move::Kde && sampling && E.fixed.clusters > 0;
  const KdeProposal& q = fixed ? E.fixed : E.kde;
  const double* kernels = fixed ? E.d.kernels.data() : E.d.state_theta.data() + other * dim_;
  const std::size_t n_kernels = fixed ? E.d.kernels.size() / dim_ : half;
  const double u_partner = g.uniform01();
  const auto pick = [](double u, std::size_t n) { return std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1); };
  const std::size_t j = other + pick(u_partner, half);
  double* y = E.proposal.data() + k * dim_;
  const double* xj = E.d.state_theta.data() + j * dim_;
  double log_factor = 0.0;  // log of the proposal's factor in the acceptance ratio
  double log_q_y = 0.0;
  if (m == Move::Kde) {
    // Y ~ q, from the kernel of a uniform pick (partner j, among the other half's).
    sample_kde(q, kernels, fixed ? pick(u_partner, n_kernels) : j - other, dim_, g, E.kde_scratch.data() + k * 2 * dim_, y);
  } else if (m == Move::Jump) {
    // The second partner of a jump: uniform over the other half without j.
    std::size_t b = other + std::min(static_cast<std::size_t>(g.uniform01() * static_cast<double>(half - 1)), half - 2);
    if (b >= j) ++b;
    const double* xb = E.d.state_theta.data() + b * dim_;
    g.uniform01();  // the stretch's u, unused by a jump: kept so the jump's streams are those they were
    for (std::size_t i = 0; i < dim_; ++i) y[i] = xk[i] + (xj[i] - xb[i]);
  } else {
    const double u = g.uniform01();
    const double z = ((a - 1.0) * u + 1.0) * ((a - 1.0) * u + 1.0) / a;  // g(z) ∝ 1/√z on [1/a, a]
    for (std::size_t i = 0; i < dim_; ++i) y[i] = xj[i] + z * (xk[i] - xj[i]);
    // Goodman & Weare 2010, eq. (7): the factor z^(d−1) makes the move satisfy detailed balance.
    log_factor = (static_cast<double>(dim_) - 1.0) * std::log(z);
  }
  const double log_u = std::log(g.uniform01_open_low());
  MoveCounts& c = sampling ? E.sampling[k] : E.warmup[k];
  ++c.proposals;
  if (!inside(y, t.lo, t.hi)) {
    ++c.outside;
    return;
  }
  const Evaluation ev = t.log_density(y, ws);
  if (!valid(ev)) {
    ++c.failed;
    return;
  }
  if (m == Move::Kde) {
    // The independence proposal's q(X_k)/q(Y). Under the fixed q, q(X_k) is the one computed when
    // the walker came to X_k, unless another move brought it there.
    double* u = E.kde_scratch.data() + k * 2 * dim_;
    log_q_y = kde_log_density(q, y, kernels, n_kernels, dim_, u, u + dim_);
    if (fixed && !E.log_q_known[k]) {
      E.log_q[k] = kde_log_density(q, xk, kernels, n_kernels, dim_, u, u + dim_);
      E.log_q_known[k] = 1;
    }
    log_factor = (fixed ? E.log_q[k] : kde_log_density(q, xk, kernels, n_kernels, dim_, u, u + dim_)) - log_q_y;
  }
  const double log_ratio = log_factor + ev.log_density - E.d.state_log_density[k];
  if (log_u < log_ratio) {
    std::copy_n(y, dim_, xk);
    E.d.state_log_density[k] = ev.log_density;
    E.log_q[k] = log_q_y;
    E.log_q_known[k] = fixed ? 1 : 0;
    ++c.accepted;
  }
}

void EnsembleSampler::reserve(std::uint64_t stored_steps) {
  const std::size_t W = meta_.sampling_walkers;
  for (Ensemble& E : ensembles_) {
    E.d.theta.reserve(stored_steps * W * dim_);
    E.d.log_density.reserve(stored_steps * W);
  }
}

void EnsembleSampler::step() {
  assert(ready_ && !ensembles_.empty());
  const std::size_t half = meta_.walkers / 2;
  const bool sampling = ensembles_.front().d.steps_done >= meta_.warmup_steps;
  // f(e) for every ensemble, in parallel: the ensembles' KDE fits are independent of each other.
  auto each_ensemble = [&](auto&& f) {
    if (threads_ == 1) {
      for (std::size_t e = 0; e < ensembles_.size(); ++e) f(e);
    } else {
      arena_->arena.execute([&] { tbb::parallel_for(std::size_t{0}, ensembles_.size(), f); });
    }
  };
  // The walkers of half h that move: all of them in the warm-up, walkers 0 .. G − 1 in the sampling phase.
  const std::size_t G = sampling ? meta_.sampling_walkers : meta_.walkers;
  for (std::size_t h = 0; h < 2; ++h) {
    const std::size_t moving = h == 0 ? std::min(G, half) : G - std::min(G, half);
    if (moving == 0) continue;
    if (meta_.kde_fraction > 0.0) {
      // Each ensemble's q from its other half, unless the sampling phase has the warm-up's.
      const std::size_t other = h == 0 ? half : 0;
      each_ensemble([&](std::size_t e) {
        Ensemble& E = ensembles_[e];
        if (!(sampling && E.fixed.clusters > 0)) fit_kde(E.kde, E.d.state_theta.data() + other * dim_, half, dim_, meta_.kde_bandwidth);
      });
    }
    for_each_walker(moving, [&](Ensemble& E, std::size_t i, void* ws) { move_half(E, h * half + i, h, sampling, ws); });
  }
  bool fit_fixed = false;
  for (Ensemble& E : ensembles_) {
    ++E.d.steps_done;
    if (keeps_kernels(E.d.steps_done, meta_.warmup_steps, meta_.walkers, meta_.warmup_kernels)) {
      E.d.kernels.insert(E.d.kernels.end(), E.d.state_theta.begin(), E.d.state_theta.end());
      fit_fixed = fit_fixed || E.d.steps_done == meta_.warmup_steps;
    }
    if (sampling && (E.d.steps_done - meta_.warmup_steps) % meta_.thin == 0) {
      E.d.theta.insert(E.d.theta.end(), E.d.state_theta.begin(), E.d.state_theta.begin() + G * dim_);
      E.d.log_density.insert(E.d.log_density.end(), E.d.state_log_density.begin(), E.d.state_log_density.begin() + G);
      ++E.d.stored_steps;
    }
  }
  if (fit_fixed) each_ensemble([&](std::size_t e) { ensembles_[e].fit_fixed(dim_, meta_.kde_bandwidth); });
}

std::uint64_t EnsembleSampler::steps_done() const { return ensembles_.empty() ? 0 : ensembles_.front().d.steps_done; }
std::uint64_t EnsembleSampler::stored_steps() const {
  return ensembles_.empty() ? 0 : ensembles_.front().d.stored_steps;
}

PosteriorPart EnsembleSampler::part() const {
  PosteriorPart p = meta_;
  p.status = ready_ ? SamplerStatus::Ok : SamplerStatus::InitFailed;
  p.runs.reserve(ensembles_.size());
  for (const Ensemble& E : ensembles_) {
    EnsembleDraws d = E.d;
    for (std::size_t k = 0; k < E.warmup.size(); ++k) {
      d.warmup += E.warmup[k];
      d.sampling += E.sampling[k];
      d.init_outside += E.init_outside[k];
      d.init_failed += E.init_failed[k];
    }
    p.runs.push_back(std::move(d));
  }
  return p;
}

PosteriorPart run_sampler(const Target& target, const SamplerConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  EnsembleSampler s(target, cfg);
  auto finish = [&](PosteriorPart p) {
    p.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
  };
  if (!s.ready()) return finish(s.part());
  const std::uint64_t total = cfg.warmup_steps + cfg.steps * cfg.thin;
  auto advance_to_stored = [&](std::uint64_t stored) {
    s.reserve(stored);
    while (s.stored_steps() < stored) {
      s.step();
      if (cfg.progress && s.steps_done() % 10 == 0) cfg.progress(s.steps_done(), total);
    }
  };
  if (!cfg.target_ess) {
    advance_to_stored(cfg.steps);
    return finish(s.part());
  }
  for (;;) {
    advance_to_stored(std::min(cfg.steps, s.stored_steps() + cfg.def.ess_check_every));
    PosteriorPart p = s.part();
    const double ess = min_ess(p);
    if (ess >= *cfg.target_ess) return finish(std::move(p));
    if (s.stored_steps() >= cfg.steps) {
      p.status = SamplerStatus::EssNotReached;
      return finish(std::move(p));
    }
  }
}

PosteriorPart continue_sampler(const Target& target, const PosteriorPart& part, std::uint64_t more_steps,
                               unsigned threads) {
  const auto t0 = std::chrono::steady_clock::now();
  EnsembleSampler s(target, part, threads);
  const std::uint64_t stored = s.stored_steps() + more_steps;
  s.reserve(stored);
  while (s.stored_steps() < stored) s.step();
  PosteriorPart p = s.part();
  p.wall_time_s = part.wall_time_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace crashfit::uncertainty

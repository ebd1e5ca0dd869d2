// One step of the ensemble sampler (uncertainty/ensemble_sampler.h) on the locked-wheel slide
// (4 ensembles × 32 walkers: 128 stretch moves a step), beside a baseline measured in the same
// run: the 128 evaluations of the log density that the step makes, called through the same
// Target. The counter `ratio` is the step's time over the baseline's, i.e. what the sampler adds
// to the model's own cost (random numbers, the move, bookkeeping, and with 2 threads oneTBB's
// scheduling of two half-steps). With the event simulator as the model (~10-100 µs an
// evaluation) the ratio tends to 1; on this ~10 ns model it shows the sampler's overhead.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "uncertainty/ensemble_sampler.h"
#include "uncertainty/kde_proposal.h"

namespace {

using namespace crashfit::uncertainty;

constexpr std::size_t kEnsembles = 4, kWalkers = 32, kMoves = kEnsembles * kWalkers;

Target slide() {
  Target t;
  t.lo = {5.0};
  t.hi = {40.0};
  t.log_density = [](const double* v, void*) {
    const double r = v[0] * v[0] / (2.0 * 0.75 * 9.80665) - 20.0;  // d = v²/(2μg), d_obs = 20 m ± 1 m
    return Evaluation{-0.5 * r * r, true};
  };
  return t;
}

// The baseline: 128 evaluations at points spread over the posterior, ns per batch (median of 7).
double baseline_ns(const Target& t) {
  std::vector<double> v(kMoves);
  for (std::size_t i = 0; i < kMoves; ++i) v[i] = 16.0 + 2.0 * static_cast<double>(i) / kMoves;
  std::vector<double> times;
  for (int rep = 0; rep < 7; ++rep) {
    const int batches = 20000;
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int b = 0; b < batches; ++b) {
      for (std::size_t i = 0; i < kMoves; ++i) sink += t.log_density(&v[i], nullptr).log_density;
    }
    benchmark::DoNotOptimize(sink);
    times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / batches);
  }
  std::sort(times.begin(), times.end());
  return times[3];
}

void BM_Baseline_LogDensity128(benchmark::State& state) {
  const Target t = slide();
  std::vector<double> v(kMoves);
  for (std::size_t i = 0; i < kMoves; ++i) v[i] = 16.0 + 2.0 * static_cast<double>(i) / kMoves;
  for (auto _ : state) {
    double sink = 0.0;
    for (std::size_t i = 0; i < kMoves; ++i) sink += t.log_density(&v[i], nullptr).log_density;
    benchmark::DoNotOptimize(sink);
  }
}
BENCHMARK(BM_Baseline_LogDensity128);

void BM_Step(benchmark::State& state) {
  const Target t = slide();
  SamplerConfig c;
  c.seed = 1;
  c.walkers = kWalkers;
  c.ensembles = kEnsembles;
  c.warmup_steps = std::uint64_t{1} << 62;  // every benchmarked step is a warm-up step: nothing stored
  c.steps = 4;
  c.threads = static_cast<unsigned>(state.range(0));
  EnsembleSampler s(t, c);
  for (int i = 0; i < 100; ++i) s.step();  // into the posterior's bulk
  const double base = baseline_ns(t);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) s.step();
  const double step_ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
      static_cast<double>(state.iterations());
  state.counters["baseline_ns"] = base;
  state.counters["ratio"] = step_ns / base;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kMoves));  // moves per second
}
BENCHMARK(BM_Step)->Arg(1)->Arg(2)->ArgNames({"threads"});

// The median over 7 repetitions of the time of one density of q (n kernels at x), each repetition
// 20000 densities at points 1e-6 apart: the baselines of the KDE benchmarks.
double median_density_ns(const KdeProposal& q, const double* x, std::size_t n, std::size_t d) {
  std::vector<double> u(d), v(d), y(d, 0.5);
  std::vector<double> times;
  for (int rep = 0; rep < 7; ++rep) {
    const int evals = 20000;
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int e = 0; e < evals; ++e) {
      y[1] = 1e-6 * e;
      sink += kde_log_density(q, y.data(), x, n, d, u.data(), v.data());
    }
    benchmark::DoNotOptimize(sink);
    times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / evals);
  }
  std::sort(times.begin(), times.end());
  return times[3];
}

// The KDE move's fit (uncertainty/kde_proposal.h) for one half of the event's default ensemble on
// the IPTM posterior: 50 walkers in 5-D, two groups as the two modes are. Every half-step of every
// ensemble fits once, on the calling thread, so a step of 4 ensembles fits 8 times. The baseline,
// measured in the same run, is one evaluation of the fitted density at a point (what each KDE
// move does twice); `x_density` is the fit's time over it.
void BM_FitKde(benchmark::State& state) {
  const std::size_t n = 50, d = 5;
  Stream g(11);
  std::vector<double> x(n * d);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < d; ++i) x[k * d + i] = (i == 0 && k < 30 ? -1.0 : 1.0) * 3.0 + sample_standard_normal(g);
  }
  KdeProposal q;
  resize(q, n, d);
  fit_kde(q, x.data(), n, d, 1.0);
  const double density_ns = median_density_ns(q, x.data(), n, d);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    fit_kde(q, x.data(), n, d, 1.0);
    benchmark::DoNotOptimize(q.clusters);
  }
  const double fit_ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                        static_cast<double>(state.iterations());
  state.counters["clusters"] = static_cast<double>(q.clusters);
  state.counters["density_ns"] = density_ns;
  state.counters["x_density"] = fit_ns / density_ns;
}
BENCHMARK(BM_FitKde)->Unit(benchmark::kMicrosecond);

// The sampling phase's q (SamplerDef::warmup_kernels): 1000 kernels in 5-D, as the IPTM default
// keeps (100 walkers at 10 warm-up steps), in two groups. Timed: one density at a point, what a
// KDE move of the sampling phase does once (q(X_k) is kept per walker). The baseline, measured in
// the same run, is the density of the other half's 50 kernels (the warm-up's); `x_half` is the
// ratio, and `fit_us` the one fit per ensemble at the end of the warm-up.
void BM_WarmupKdeDensity(benchmark::State& state) {
  const std::size_t n = 1000, half = 50, d = 5;
  Stream g(12);
  std::vector<double> x(n * d);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < d; ++i) x[k * d + i] = (i == 0 && k % 5 < 3 ? -1.0 : 1.0) * 3.0 + sample_standard_normal(g);
  }
  KdeProposal q, h;
  resize(q, n, d);
  resize(h, half, d);
  const auto f0 = std::chrono::steady_clock::now();
  fit_kde(q, x.data(), n, d, 1.5);
  const double fit_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - f0).count();
  fit_kde(h, x.data(), half, d, 1.5);
  const double half_ns = median_density_ns(h, x.data(), half, d);
  std::vector<double> u(d), v(d), y(d, 0.5);
  const auto t0 = std::chrono::steady_clock::now();
  double sink = 0.0;
  for (auto _ : state) {
    y[1] += 1e-9;
    sink += kde_log_density(q, y.data(), x.data(), n, d, u.data(), v.data());
  }
  benchmark::DoNotOptimize(sink);
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                    static_cast<double>(state.iterations());
  state.counters["clusters"] = static_cast<double>(q.clusters);
  state.counters["half_ns"] = half_ns;
  state.counters["x_half"] = ns / half_ns;
  state.counters["fit_us"] = fit_us;
}
BENCHMARK(BM_WarmupKdeDensity)->Unit(benchmark::kMicrosecond);

}  // namespace

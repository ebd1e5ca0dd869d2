// The ensemble sampler (uncertainty/ensemble_sampler.h):
//   - the known posterior of a locked-wheel slide (../shared/notes/inference.md): mean and
//     quantiles within 4 MCSE of the table, which the test first reproduces by its own quadrature;
//   - a correlated, badly scaled 3-D Gaussian: moments within 4 MCSE, and exact affine invariance
//     (the same random numbers on N(0, I) and on its affine image give the image of the draws);
//   - bounds reject without evaluating; failed evaluations are rejected and counted, giving the
//     posterior restricted to where the model works (a truncated normal), never a penalty;
//   - bit-identical for 1, 2 and 4 threads; shards merged (through their JSON) give the single run;
//     a continued run gives the longer run; the target ESS ends the run reproducibly;
//   - a step allocates nothing; bad configurations are InputErrors; a hopeless start is a status.
//   - the mode jump and the KDE move give two modes their weights (the KDE move also two modes of
//     different shapes, with each mode's moments); the KDE move keeps the slide's quadrature (also
//     with too few walkers for its kernels) and a correlated normal, bit-identical for any thread
//     count and without allocating; a sampling phase of fewer walkers stores exactly the first
//     walkers of the run of all of them, and keeps the slide's quadrature.
#include "uncertainty/ensemble_sampler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <numbers>
#include <tuple>

#include "tests/support/allocation_counter.h"
#include "units/input_error.h"

namespace crashfit::uncertainty {
namespace uncertainty_ensemble_sampler_test {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The locked-wheel slide: d = v²/(2μg), μ = 0.75, d_obs = 20 m ± 1 m, v ~ U[5, 40] m/s.
using crashfit::test::kG;
constexpr double kMu = 0.75, kDobs = 20.0, kSigmaD = 1.0;
double slide_log_likelihood(double v) {
  const double r = (v * v / (2.0 * kMu * kG) - kDobs) / kSigmaD;
  return -0.5 * r * r;
}

// Per-thread scratch that also counts the evaluations, to check what the sampler evaluates.
struct Counter {
  std::uint64_t evaluations = 0;
  std::uint64_t outside_box = 0;
};

struct SlideTarget {
  Target target;
  std::mutex m;
  // Every workspace made, held here too: the sampler frees its own references when it returns, and
  // the test reads the counts after that.
  std::vector<std::shared_ptr<Counter>> counters;
  SlideTarget() {
    target.lo = {5.0};
    target.hi = {40.0};
    target.make_workspace = [this] {
      auto c = std::make_shared<Counter>();
      std::lock_guard<std::mutex> lock(m);
      counters.push_back(c);
      return std::static_pointer_cast<void>(c);
    };
    target.log_density = [](const double* theta, void* ws) {
      Counter& c = *static_cast<Counter*>(ws);
      ++c.evaluations;
      if (theta[0] < 5.0 || theta[0] > 40.0) ++c.outside_box;
      return Evaluation{slide_log_likelihood(theta[0]), true};
    };
  }
  std::uint64_t evaluations() const {
    std::uint64_t n = 0;
    for (const auto& c : counters) n += c->evaluations;
    return n;
  }
};

// The slide's posterior moments and quantiles by quadrature: the trapezoid rule on 700001 points
// of [5, 40] (step 5e-5 m/s, ~8600 per posterior sd), the CDF inverted by linear interpolation.
struct Moments {
  double mean, sd;
  std::array<double, 5> q;  // kSummaryProbabilities
  double prob_above_17_5;
};
Moments slide_quadrature() {
  const int n = 700000;
  const double h = 35.0 / n;
  std::vector<double> cdf(n + 1, 0.0);
  double m0 = 0, m1 = 0, m2 = 0, above = 0;
  double prev = std::exp(slide_log_likelihood(5.0));
  for (int i = 1; i <= n; ++i) {
    const double v0 = 5.0 + (i - 1) * h, v1 = 5.0 + i * h;
    const double p1 = std::exp(slide_log_likelihood(v1));
    const double area = 0.5 * h * (prev + p1);
    m0 += area;
    m1 += 0.5 * h * (prev * v0 + p1 * v1);
    m2 += 0.5 * h * (prev * v0 * v0 + p1 * v1 * v1);
    if (v0 >= 17.5) above += area;
    cdf[i] = m0;
    prev = p1;
  }
  Moments r;
  r.mean = m1 / m0;
  r.sd = std::sqrt(m2 / m0 - r.mean * r.mean);
  r.prob_above_17_5 = above / m0;
  for (std::size_t k = 0; k < kSummaryProbabilities.size(); ++k) {
    const double target = kSummaryProbabilities[k] * m0;
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const std::size_t i = static_cast<std::size_t>(it - cdf.begin());
    const double f = (target - cdf[i - 1]) / (cdf[i] - cdf[i - 1]);
    r.q[k] = 5.0 + (static_cast<double>(i - 1) + f) * h;
  }
  return r;
}

// A run of `ensembles` ensembles of `walkers` walkers each from `seed`: `warmup` steps discarded,
// `steps` stored, on `threads` threads.
SamplerConfig config(std::uint64_t seed, std::size_t walkers, std::uint64_t ensembles, std::uint64_t warmup,
                     std::uint64_t steps, unsigned threads) {
  SamplerConfig c;
  std::tie(c.seed, c.walkers, c.ensembles, c.warmup_steps, c.steps, c.threads) =
      std::tuple(seed, walkers, ensembles, warmup, steps, threads);
  return c;
}

SamplerConfig slide_config(unsigned threads) {
  SamplerConfig c = config(20240615, 32, 4, 200, 5000, threads);
  c.init.kind = InitKind::Prior;  // dispersed over [5, 40]: the ensembles start apart
  c.names = {"speed_mps"};
  c.scenario_sha256 = "slide";
  return c;
}

TEST(EnsembleSampler, SlidePosteriorMatchesItsQuadrature) {
  // The table of inference.md, reproduced here to its 5 decimals (rounding: 5e-6).
  const Moments exact = slide_quadrature();
  EXPECT_NEAR(exact.mean, 17.13609, 1e-5);
  EXPECT_NEAR(exact.sd, 0.42982, 1e-5);
  const std::array<double, 5> table{16.27821, 16.42007, 17.14149, 17.83370, 17.96326};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(exact.q[k], table[k], 1e-5) << k;

  SlideTarget slide;
  const PosteriorPart p = run_sampler(slide.target, slide_config(2));
  ASSERT_EQ(p.status, SamplerStatus::Ok);
  const Summary s = summarise_parameter(p, 0);
  // Within 4 MCSE of the table. Measured: mean 17.13631 (MCSE 0.00261); quantiles 16.28049,
  // 16.41969, 17.14079, 17.83095, 17.95807 (MCSEs 0.0040, 0.0036, 0.0029, 0.0033, 0.0046), the
  // largest 1.1 MCSE from the table; sd 0.42941.
  EXPECT_NEAR(s.mean, 17.13609, 4.0 * s.mcse_mean);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(s.quantiles[k], table[k], 4.0 * s.mcse_quantiles[k]) << k;
  // The sd's MCSE for near-normal draws is about sd/√(2·ESS).
  EXPECT_NEAR(s.sd, 0.42982, 4.0 * s.sd / std::sqrt(2.0 * s.ess_mean));
  // The test can tell the posterior mean from the likelihood's mode √(2μg·d_obs) = 17.15224 m/s.
  EXPECT_GT(std::abs(17.15224 - 17.13609), 4.0 * s.mcse_mean);
  EXPECT_LT(s.rhat, 1.01);           // measured 1.0060 (≈ √(1 + τ/n) for τ = 25 steps, n = 2500)
  EXPECT_GT(s.ess_bulk, 20000.0);    // measured 27133 of 640000 draws (τ = 25.2 steps)
  EXPECT_GT(s.ess_tail, 10000.0);    // measured 59901
  // Acceptance of the stretch move in 1-D: measured 0.806.
  const double acc = acceptance_fraction(total_counts(p, true));
  EXPECT_GT(acc, 0.2);
  EXPECT_LT(acc, 0.95);
  // Every proposal inside the box was evaluated exactly once, and none outside it.
  std::uint64_t inside = 0, init = 0;
  for (const EnsembleDraws& e : p.runs) {
    inside += e.warmup.proposals - e.warmup.outside + e.sampling.proposals - e.sampling.outside;
    init += p.walkers + e.init_failed;
  }
  EXPECT_EQ(slide.evaluations(), inside + init);
  for (const auto& c : slide.counters) EXPECT_EQ(c->outside_box, 0u);

  // The posterior probability of "faster than 17.5 m/s", against the quadrature's 0.19940:
  // measured 0.19994 (MCSE 0.00197).
  const Probability pr = posterior_probability(p, [](const double* t) { return t[0] > 17.5; });
  EXPECT_NEAR(pr.p, exact.prob_above_17_5, 4.0 * pr.mcse);
  EXPECT_GT(pr.mcse, 0.0);
}

TEST(EnsembleSampler, TheMeanStandardErrorIsTheSpreadOfRepeatedRuns) {
  // The chain definition (an ensemble is one chain, mcmc_diagnostics.h) must give MCSEs that are
  // the actual spread of the estimates: over 40 runs of the slide with other seeds, the sd of the
  // posterior means against the mean reported MCSE. An sd from 40 values is uncertain by ~11 %:
  // tolerance 30 %. (Over 200 runs of 1000 steps, the ratio was 1.02 with 32 walkers and 1.03 with
  // 8, and 0.97-0.99 for the 2.5 % quantile; docs/posterior-design.md.)
  Target t;
  t.lo = {5.0};
  t.hi = {40.0};
  t.log_density = [](const double* x, void*) { return Evaluation{slide_log_likelihood(x[0]), true}; };
  const int R = 40;
  double sum = 0, sum2 = 0, mcse = 0;
  for (int r = 0; r < R; ++r) {
    SamplerConfig c = slide_config(2);
    c.seed = 7000 + static_cast<std::uint64_t>(r);
    c.walkers = 8;
    c.steps = 500;
    const Summary s = summarise_parameter(run_sampler(t, c), 0);
    sum += s.mean;
    sum2 += s.mean * s.mean;
    mcse += s.mcse_mean / R;
  }
  const double mean = sum / R, sd = std::sqrt((sum2 - R * mean * mean) / (R - 1));
  EXPECT_NEAR(mcse / sd, 1.0, 0.3);  // measured 1.048
  EXPECT_NEAR(mean, 17.13609, 4.0 * sd / std::sqrt(R));  // the mean of 40 runs: unbiased
}

TEST(EnsembleSampler, BitIdenticalForAnyThreadCount) {
  // A model that fails on a band of speeds, so that failures are part of what must agree.
  auto make = [] {
    Target t;
    t.lo = {5.0};
    t.hi = {40.0};
    t.log_density = [](const double* theta, void*) {
      const bool fails = theta[0] > 17.3 && theta[0] < 17.4;
      return Evaluation{slide_log_likelihood(theta[0]), !fails};
    };
    return t;
  };
  const Target t = make();
  SamplerConfig c = slide_config(1);
  c.steps = 300;
  const PosteriorPart one = run_sampler(t, c);
  c.threads = 2;
  const PosteriorPart two = run_sampler(t, c);
  c.threads = 4;
  const PosteriorPart four = run_sampler(t, c);
  EXPECT_TRUE(same_result(one, two));
  EXPECT_TRUE(same_result(one, four));
  EXPECT_GT(total_counts(one, true).failed, 0u);
  EXPECT_EQ(total_counts(one, true), total_counts(four, true));
  // Another seed moves every walker elsewhere.
  c.seed += 1;
  EXPECT_FALSE(same_result(one, run_sampler(t, c)));
}

TEST(EnsembleSampler, ShardsMergeIntoTheSingleRunThroughTheirJson) {
  SlideTarget slide;
  SamplerConfig c = slide_config(2);
  c.steps = 200;
  c.crashfit_version = "test";
  const PosteriorPart whole = run_sampler(slide.target, c);
  c.ensemble_count = 2;
  c.threads = 1;
  const PosteriorPart a = run_sampler(slide.target, c);
  c.first_ensemble = 2;
  c.threads = 2;
  const PosteriorPart b = run_sampler(slide.target, c);
  EXPECT_FALSE(complete(a));
  // Each through its JSON, bit for bit; in either order.
  const PosteriorPart a2 = part_from_json(part_to_json(a), "a.json");
  const PosteriorPart b2 = part_from_json(part_to_json(b), "b.json");
  EXPECT_TRUE(same_result(a, a2));
  const PosteriorPart merged = merge_parts({b2, a2}, {"b.json", "a.json"});
  EXPECT_TRUE(complete(merged));
  EXPECT_TRUE(same_result(merged, whole));
  EXPECT_EQ(merged.merged_parts, 2u);
  EXPECT_EQ(summarise_parameter(merged, 0).mean, summarise_parameter(whole, 0).mean);

  // Refusals, each naming the part.
  auto refuses = [&](const std::vector<PosteriorPart>& parts, const std::string& says) {
    try {
      merge_parts(parts, {"a.json", "b.json"});
      ADD_FAILURE() << "merged " << says;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refuses({a}, "ensemble 2 of 0..3 is in no part");
  refuses({a, a}, "ensemble 0 is also in a.json");
  PosteriorPart other = b;
  other.seed += 1;
  refuses({a, other}, "b.json: cannot merge with a.json: the seeds differ");
  other = b;
  other.scenario_sha256 = "another";
  refuses({a, other}, "scenario files");
  other = b;
  other.crashfit_version = "0.0";
  refuses({a, other}, "crashfit versions");
  c.steps = 150;
  refuses({a, run_sampler(slide.target, c)}, "stored steps");

  // A damaged file is an InputError naming the file and the key.
  std::string text = part_to_json(a);
  text.replace(text.find("\"walkers\":32"), 12, "\"walkers\":-3");
  try {
    part_from_json(text, "a.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "a.json: walkers: expected a non-negative integer");
  }
  EXPECT_THROW(part_from_json("{\"kind\": \"crashfit mc part\"}", "x.json"), InputError);
  EXPECT_THROW(part_from_json("not json", "x.json"), InputError);
}

TEST(EnsembleSampler, AContinuedRunIsTheLongerRun) {
  SlideTarget slide;
  SamplerConfig c = slide_config(2);
  c.steps = 250;
  c.thin = 3;
  const PosteriorPart longer = run_sampler(slide.target, c);
  c.steps = 100;
  const PosteriorPart shorter = run_sampler(slide.target, c);
  const PosteriorPart continued = continue_sampler(slide.target, part_from_json(part_to_json(shorter), "s.json"), 150, 1);
  EXPECT_TRUE(same_result(continued, longer));
  EXPECT_EQ(continued.runs[0].steps_done, 200u + 250u * 3u);
}

TEST(EnsembleSampler, TargetEssEndsTheRunReproducibly) {
  SlideTarget slide;
  SamplerConfig c = slide_config(2);
  c.steps = 20000;  // at most
  c.target_ess = 4000.0;
  const PosteriorPart p = run_sampler(slide.target, c);
  EXPECT_EQ(p.status, SamplerStatus::Ok);
  const std::uint64_t n = p.runs[0].stored_steps;
  EXPECT_EQ(n % 100, 0u);  // checked every 100 stored steps
  EXPECT_LT(n, 20000u);
  EXPECT_GE(min_ess(p), 4000.0);  // measured: stopped at 500 stored steps with 4144
  // One check earlier, the ESS was short of the target (else the run would have ended there).
  if (n > 100) {
    SamplerConfig earlier = c;
    earlier.target_ess.reset();
    earlier.steps = n - 100;
    EXPECT_LT(min_ess(run_sampler(slide.target, earlier)), 4000.0);
  }
  // The same step count without a target gives the same draws (a shard's way to reproduce it).
  SamplerConfig fixed = c;
  fixed.target_ess.reset();
  fixed.steps = n;
  EXPECT_TRUE(same_result(run_sampler(slide.target, fixed), p));
  // Not reached within the maximum: a status, with the draws.
  c.steps = 100;
  c.target_ess = 1e9;
  const PosteriorPart short_run = run_sampler(slide.target, c);
  EXPECT_EQ(short_run.status, SamplerStatus::EssNotReached);
  EXPECT_EQ(short_run.runs[0].stored_steps, 100u);
}

// N(b, Σ) with Σ = A·Aᵀ, A lower-triangular: scales 1e-3 to 1e3 and correlations up to 0.995.
struct Gaussian3 {
  std::array<double, 9> A{1e-3, 0, 0,          //
                          0.5, 0.05, 0,        //
                          -400.0, 300.0, 100.0};
  std::array<double, 3> b{2.0, -1.0, 1000.0};
  double log_density(const double* x) const {
    // u = A⁻¹(x − b) by forward substitution; log p = −|u|²/2.
    double u[3];
    for (int i = 0; i < 3; ++i) {
      double r = x[i] - b[i];
      for (int j = 0; j < i; ++j) r -= A[3 * i + j] * u[j];
      u[i] = r / A[3 * i + i];
    }
    return -0.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
  double cov(int i, int j) const {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += A[3 * i + k] * A[3 * j + k];
    return s;
  }
  void map(const double* x, double* y) const {  // y = A·x + b
    for (int i = 0; i < 3; ++i) {
      y[i] = b[i];
      for (int j = 0; j <= i; ++j) y[i] += A[3 * i + j] * x[j];
    }
  }
};

Target gaussian_target(const Gaussian3& g) {
  Target t;
  t.lo = {-kInf, -kInf, -kInf};
  t.hi = {kInf, kInf, kInf};
  t.log_density = [&g](const double* x, void*) { return Evaluation{g.log_density(x), true}; };
  return t;
}

TEST(EnsembleSampler, IsAffineInvariantOnACorrelatedGaussian) {
  const Gaussian3 g;
  Gaussian3 standard;
  standard.A = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  standard.b = {0, 0, 0};
  // Starts in a ball around the origin of the standard coordinates, mapped for the other target.
  const std::size_t K = 4, W = 12;
  std::vector<double> z(K * W * 3), y(K * W * 3);
  Stream rng(stream_key(5, 0, 0, 0));
  for (double& v : z) v = sample_uniform(rng, -1.0, 1.0);
  for (std::size_t w = 0; w < K * W; ++w) g.map(&z[3 * w], &y[3 * w]);
  // 100 steps: the ensemble's dynamics amplify a difference in the last bit by ~4 % a step (a
  // difference of 4e-13 after 1 step grew to 7e-9 after 250 and to O(1) after 500), so only a short
  // run can be compared draw by draw; within it every decision must be the same.
  SamplerConfig c = config(99, W, K, 0, 100, 2);
  c.init.kind = InitKind::Given;
  c.init.given = z;
  const PosteriorPart ps = run_sampler(gaussian_target(standard), c);
  c.init.given = y;
  const PosteriorPart pg = run_sampler(gaussian_target(g), c);
  // The same accept/reject decisions: every stored draw of pg is A·(draw of ps) + b.
  ASSERT_EQ(total_counts(ps, true), total_counts(pg, true));
  double worst = 0.0;
  for (std::size_t e = 0; e < K; ++e) {
    for (std::size_t r = 0; r < ps.runs[e].theta.size() / 3; ++r) {
      double m[3];
      g.map(&ps.runs[e].theta[3 * r], m);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(m[i] - pg.runs[e].theta[3 * r + i]) / std::sqrt(g.cov(i, i)));
    }
  }
  // In units of each coordinate's sd. One different decision would move a walker by O(1) sd, so
  // 1e-6 tells the same path from another by six orders of magnitude; measured 2.9e-9.
  EXPECT_LT(worst, 1e-6);

  // A long run of the correlated target from the same start: 6000 steps, as R̂ ≈ √(1 + τ/n) of
  // split halves of n = 3000 steps needs n >~ 50τ (τ ≈ 40 here) to be below 1.01.
  c.warmup_steps = 500;
  c.steps = 6000;
  const PosteriorPart long_run = run_sampler(gaussian_target(g), c);
  // The moments of the correlated target within 4 MCSE: the means, the sds and the correlation of
  // x0 and x1 (0.995), whose MCSE is estimated from the ESS of the product of standardised draws.
  // Measured: means 2 ± 1.2e-5, −1.0020 ± 0.0060, 998.5 ± 5.9; sds 0.00099865, 0.50223, 505.8
  // (want 0.001, 0.50249, 509.9); correlation 0.9932 ± 0.011; R̂ <= 1.0038; bulk ESS ~7000 of
  // 288000 draws (τ ≈ 39 steps); acceptance 0.648.
  for (int i = 0; i < 3; ++i) {
    const Summary s = summarise_parameter(long_run, static_cast<std::size_t>(i));
    const double sd = std::sqrt(g.cov(i, i));
    EXPECT_NEAR(s.mean, g.b[static_cast<std::size_t>(i)], 4.0 * s.mcse_mean) << i;
    EXPECT_NEAR(s.sd, sd, 4.0 * s.sd / std::sqrt(2.0 * s.ess_mean)) << i;
    EXPECT_LT(s.rhat, 1.01) << i;
  }
  const double s0 = std::sqrt(g.cov(0, 0)), s1 = std::sqrt(g.cov(1, 1));
  const std::vector<double> prod = derived_draws(long_run, [&](const double* x) { return (x[0] - g.b[0]) / s0 * (x[1] - g.b[1]) / s1; });
  const Summary corr = summarise(prod, chain_layout(long_run));
  EXPECT_NEAR(corr.mean, g.cov(0, 1) / (s0 * s1), 4.0 * corr.mcse_mean);
}

TEST(EnsembleSampler, BoundsRejectWithoutEvaluatingAndFailuresAreRejectedNotPenalised) {
  // N(0, 1) on the box [0, 2]: the truncated normal's mean (φ(0) − φ(2))/(Φ(2) − Φ(0)) = 0.722804.
  std::atomic<long> outside{0};
  Target box;
  box.lo = {0.0};
  box.hi = {2.0};
  box.log_density = [&](const double* x, void*) {
    if (x[0] < 0.0 || x[0] > 2.0) ++outside;
    return Evaluation{-0.5 * x[0] * x[0], true};
  };
  SamplerConfig c = config(3, 16, 4, 200, 3000, 2);
  const PosteriorPart pb = run_sampler(box, c);
  const Summary sb = summarise_parameter(pb, 0);
  EXPECT_NEAR(sb.mean, 0.7228040, 4.0 * sb.mcse_mean);  // measured 0.72762 ± 0.00578
  EXPECT_EQ(outside.load(), 0);
  EXPECT_GT(total_counts(pb, true).outside, 0u);

  // N(0, 1) whose model fails above 1 (a failed simulation): rejected and counted, so the
  // posterior is that of where the model works, N(0, 1) truncated to x <= 1, mean −φ(1)/Φ(1) =
  // −0.287600. A penalty (a large finite residual) would have given something else; a failure
  // inside the box is never fatal.
  Target fails;
  fails.lo = {-10.0};
  fails.hi = {10.0};
  fails.log_density = [](const double* x, void*) { return Evaluation{-0.5 * x[0] * x[0], x[0] <= 1.0}; };
  c.init.kind = InitKind::Ball;
  c.init.centre = {0.0};
  c.init.radius = {0.5};
  const PosteriorPart pf = run_sampler(fails, c);
  EXPECT_EQ(pf.status, SamplerStatus::Ok);
  const Summary sf = summarise_parameter(pf, 0);
  EXPECT_NEAR(sf.mean, -0.2876000, 4.0 * sf.mcse_mean);  // measured −0.29440 ± 0.00983
  EXPECT_LE(sf.quantiles[4], 1.0);
  EXPECT_GT(total_counts(pf, true).failed, 1000u);  // measured 15494
  // A NaN log density is a failure too.
  fails.log_density = [](const double* x, void*) {
    return Evaluation{x[0] <= 1.0 ? -0.5 * x[0] * x[0] : std::nan(""), true};
  };
  EXPECT_TRUE(same_result(run_sampler(fails, c), pf));
}

TEST(EnsembleSampler, StartsAndConfigurationErrors) {
  SlideTarget slide;
  SamplerConfig c = slide_config(1);
  c.steps = 10;
  c.warmup_steps = 0;
  c.init.kind = InitKind::Ball;
  c.init.centre = {17.0};
  c.init.radius = {0.1};
  const PosteriorPart p = run_sampler(slide.target, c);
  for (const EnsembleDraws& e : p.runs) {
    // The first stored step is after one move from the ball's ±3 sd (±0.3): a stretch by z <= 2
    // from a partner in the ball lands within 0.3 + 2·0.6 of the centre.
    for (std::size_t w = 0; w < p.walkers; ++w) EXPECT_NEAR(e.theta[w], 17.0, 1.5);
  }
  // Zero density everywhere: no start, a status, not an exception.
  Target zero = slide.target;
  zero.log_density = [](const double*, void*) { return Evaluation{-kInf, true}; };
  c.def.init_attempts = 20;
  const PosteriorPart z = run_sampler(zero, c);
  EXPECT_EQ(z.status, SamplerStatus::InitFailed);
  EXPECT_EQ(z.runs[0].init_failed, 20u * c.walkers);

  auto rejects = [&](SamplerConfig bad, const std::string& key) {
    try {
      run_sampler(slide.target, bad);
      ADD_FAILURE() << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, key) << e.what();
    }
  };
  SamplerConfig bad = c;
  bad.walkers = 7;
  rejects(bad, "posterior.walkers");
  bad = c;
  bad.walkers = 2;
  rejects(bad, "posterior.walkers");
  bad = c;
  bad.steps = 3;
  rejects(bad, "posterior.steps");
  bad = c;
  bad.init.centre = {50.0};
  rejects(bad, "posterior.init.centre");
  bad = c;
  bad.init.radius = {0.0};
  rejects(bad, "posterior.init.radius");
  bad = c;
  bad.first_ensemble = 2;
  bad.ensemble_count = 3;
  rejects(bad, "posterior.ensembles");
  bad = c;
  bad.ensemble_count = 2;
  bad.target_ess = 100.0;
  rejects(bad, "posterior.target_ess");
  bad = c;
  bad.def.stretch_a = 1.0;
  rejects(bad, "posterior.stretch_a");
  Target empty_box = slide.target;
  empty_box.lo = {40.0};
  empty_box.hi = {5.0};
  EXPECT_THROW(run_sampler(empty_box, c), InputError);
}

TEST(EnsembleSampler, AStepDoesNotAllocate) {
  for (unsigned threads : {1u, 2u}) {
    SlideTarget slide;
    SamplerConfig c = slide_config(threads);
    c.warmup_steps = 5;
    EnsembleSampler s(slide.target, c);
    ASSERT_TRUE(s.ready());
    s.reserve(200);
    for (int i = 0; i < 5; ++i) s.step();  // the warm-up, and the threads' first tasks
    const long before = crashfit::test::allocations();
    for (int i = 0; i < 200; ++i) s.step();  // storing every one
    EXPECT_EQ(crashfit::test::allocations() - before, 0) << threads;
    EXPECT_EQ(s.stored_steps(), 200u);
  }
}

}  // namespace uncertainty_ensemble_sampler_test
}  // namespace crashfit::uncertainty

namespace crashfit::uncertainty {
namespace uncertainty_ensemble_sampler_test {

// Two modes in x, N(−4, 0.5²) with weight 0.3 and N(+4, 0.5²) with weight 0.7, and y ~ N(0, 1),
// on the box [−10, 10]². Walkers start uniform over the box, so each mode holds about half of
// them, and a stretch move cannot cross the empty gap: the share of draws with x > 0 stays near the
// start's. The mode jump of DE-MCMC (ter Braak 2006) moves walkers between the modes and reaches
// the posterior's 0.7.
Target two_modes() {
  Target t;
  t.lo = {-10.0, -10.0};
  t.hi = {10.0, 10.0};
  t.log_density = [](const double* th, void*) {
    const double a = 0.3 * std::exp(-0.5 * std::pow((th[0] + 4.0) / 0.5, 2));
    const double b = 0.7 * std::exp(-0.5 * std::pow((th[0] - 4.0) / 0.5, 2));
    return Evaluation{std::log(a + b) - 0.5 * th[1] * th[1], true};
  };
  return t;
}

double share_right(const PosteriorPart& p, double* mcse) {
  const Probability pr = posterior_probability(p, [](const double* th) { return th[0] > 0.0; });
  *mcse = pr.mcse;
  return pr.p;
}

TEST(EnsembleSampler, ModeJumpsGiveTheModesTheirWeights) {
  const Target t = two_modes();
  SamplerConfig cfg = config(7, 32, 4, 500, 1500, 2);
  cfg.def.mode_jump_fraction = 0.1;
  double mcse = 0.0;
  const double with = share_right(run_sampler(t, cfg), &mcse);
  EXPECT_NEAR(with, 0.7, std::max(4.0 * mcse, 0.01)) << "mcse " << mcse;  // measured 0.693, mcse 0.0091
  // Without the jumps the share stays near the start's (measured 0.445): wrong by far more.
  cfg.def.mode_jump_fraction = 0.0;
  const double without = share_right(run_sampler(t, cfg), &mcse);
  EXPECT_GT(std::abs(without - 0.7), 0.1);
}

// The KDE move on the locked-wheel slide (one dimension): the quadrature's mean and quantiles. And
// with too few walkers in the other half for a covariance (2 in 1-D: more than d + 1 are needed),
// the KDE share falls back to stretch moves and the posterior is still the quadrature's.
TEST(EnsembleSampler, KdeMovesKeepTheSlidePosterior) {
  const std::array<double, 5> table{16.27821, 16.42007, 17.14149, 17.83370, 17.96326};
  for (std::size_t walkers : {std::size_t{32}, std::size_t{4}}) {
    SlideTarget slide;
    SamplerConfig c = slide_config(2);
    c.walkers = walkers;
    c.steps = walkers == 32 ? 2000 : 16000;
    c.def.kde_fraction = 0.5;
    // emcee 3's KDEMove as published: kernels on the other half throughout, Scott's bandwidth.
    c.def.warmup_kernels = 0;
    c.def.kde_bandwidth = 1.0;
    const PosteriorPart p = run_sampler(slide.target, c);
    const Summary s = summarise_parameter(p, 0);
    // Measured, 32 walkers: mean 17.1356 (MCSE 0.0020), quantiles within 1.8 MCSE, sd 0.4327;
    // 4 walkers: mean 17.1313 (MCSE 0.0045), quantiles within 1.9 MCSE, sd 0.4326.
    EXPECT_NEAR(s.mean, 17.13609, 4.0 * s.mcse_mean) << walkers;
    for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(s.quantiles[k], table[k], 4.0 * s.mcse_quantiles[k]) << walkers << " " << k;
    EXPECT_NEAR(s.sd, 0.42982, 4.0 * s.sd / std::sqrt(2.0 * s.ess_mean)) << walkers;
  }
}

// Two modes of different shapes: weight 0.3 on x ~ N(−4, 0.3²), y ~ N(1, 0.4²), and 0.7 on a
// correlated normal, x ~ N(4, 0.8²), y ~ N(−1, 1), correlation 0.8; on the box [−10, 10]².
Target two_shapes() {
  Target t;
  t.lo = {-10.0, -10.0};
  t.hi = {10.0, 10.0};
  t.log_density = [](const double* th, void*) {
    const double two_pi = 2.0 * std::numbers::pi;
    const double zl = (th[0] + 4.0) / 0.3, wl = (th[1] - 1.0) / 0.4;
    const double left = 0.3 * std::exp(-0.5 * (zl * zl + wl * wl)) / (two_pi * 0.3 * 0.4);
    const double zr = (th[0] - 4.0) / 0.8, wr = th[1] + 1.0, rho = 0.8;
    const double q = (zr * zr - 2.0 * rho * zr * wr + wr * wr) / (1.0 - rho * rho);
    const double right = 0.7 * std::exp(-0.5 * q) / (two_pi * 0.8 * std::sqrt(1.0 - rho * rho));
    return Evaluation{std::log(left + right), true};
  };
  return t;
}

// The moments of two_shapes' modes in the draws: the right mode's (x > 0) mean and sd of x and
// correlation, and the left mode's mean of y.
struct ModeMoments {
  double right_mean_x, right_sd_x, right_rho, left_mean_y;
};
ModeMoments mode_moments(const PosteriorPart& p) {
  const std::vector<double> x = parameter_draws(p, 0), y = parameter_draws(p, 1);
  double n = 0, sx = 0, sxx = 0, sy = 0, syy = 0, sxy = 0, nl = 0, syl = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] > 0.0) {
      ++n, sx += x[i], sxx += x[i] * x[i], sy += y[i], syy += y[i] * y[i], sxy += x[i] * y[i];
    } else {
      ++nl, syl += y[i];
    }
  }
  const double mx = sx / n, my = sy / n, vx = sxx / n - mx * mx, vy = syy / n - my * my;
  return {mx, std::sqrt(vx), (sxy / n - mx * my) / std::sqrt(vx * vy), syl / nl};
}

// A posterior of two_shapes: the right mode's share 0.7 within 4 MCSE, its mean, sd and correlation
// (4, 0.8, 0.8) and the left mode's mean y (1). Returns the share's MCSE.
double expect_two_shapes(const PosteriorPart& p) {
  double mcse = 0.0;
  const double share = share_right(p, &mcse);
  EXPECT_NEAR(share, 0.7, 4.0 * mcse) << "mcse " << mcse;
  const ModeMoments m = mode_moments(p);
  EXPECT_NEAR(m.right_mean_x, 4.0, 0.03);
  EXPECT_NEAR(m.right_sd_x, 0.8, 0.03);
  EXPECT_NEAR(m.right_rho, 0.8, 0.02);
  EXPECT_NEAR(m.left_mean_y, 1.0, 0.03);
  return mcse;
}

// The KDE move's two clusters of kernels, each of its own covariance, carry walkers between modes
// of different shapes, and give them their weights and their own moments.
TEST(EnsembleSampler, KdeMovesGiveModesOfDifferentShapesTheirWeights) {
  const Target t = two_shapes();
  SamplerConfig cfg = config(7, 32, 4, 500, 1500, 2);
  cfg.def.kde_fraction = 0.5;
  // emcee 3's KDEMove as published: kernels on the other half throughout, Scott's bandwidth.
  cfg.def.warmup_kernels = 0;
  cfg.def.kde_bandwidth = 1.0;
  // Measured: share 0.6992 (MCSE 0.0035); the right mode's mean, sd and correlation 4.0002, 0.7992,
  // 0.7984; the left mode's mean y 1.0070.
  const double mcse = expect_two_shapes(run_sampler(t, cfg));
  // The mode jumps of DE-MCMC, whose X_a − X_b does not match modes of different shapes, give
  // the share a larger MCSE over the same run.
  cfg.def.kde_fraction = 0.0;
  cfg.def.mode_jump_fraction = 0.5;
  double mcse_jumps = 0.0;
  share_right(run_sampler(t, cfg), &mcse_jumps);
  EXPECT_GT(mcse_jumps, 1.3 * mcse) << mcse_jumps << " " << mcse;  // measured 0.0054: 1.54 times
}

// 2-means also splits a posterior of one mode: the KDE's two clusters of kernels must leave it the
// posterior, here a correlated normal, x ~ N(1, 1), y ~ N(−2, 0.5²), correlation 0.9.
TEST(EnsembleSampler, KdeMovesKeepACorrelatedNormal) {
  Target t;
  t.lo = {-10.0, -10.0};
  t.hi = {10.0, 10.0};
  t.log_density = [](const double* th, void*) {
    const double z = th[0] - 1.0, w = (th[1] + 2.0) / 0.5, rho = 0.9;
    return Evaluation{-0.5 * (z * z - 2.0 * rho * z * w + w * w) / (1.0 - rho * rho), true};
  };
  SamplerConfig cfg = config(5, 16, 4, 300, 3000, 2);
  cfg.def.kde_fraction = 0.5;
  // emcee 3's KDEMove as published: kernels on the other half throughout, Scott's bandwidth.
  cfg.def.warmup_kernels = 0;
  cfg.def.kde_bandwidth = 1.0;
  const PosteriorPart p = run_sampler(t, cfg);
  const Summary sx = summarise_parameter(p, 0), sy = summarise_parameter(p, 1);
  EXPECT_NEAR(sx.mean, 1.0, 4.0 * sx.mcse_mean);   // measured 1.0099 (MCSE 0.0062)
  EXPECT_NEAR(sy.mean, -2.0, 4.0 * sy.mcse_mean);  // measured -1.9945 (MCSE 0.0033)
  EXPECT_NEAR(sx.sd, 1.0, 4.0 * sx.sd / std::sqrt(2.0 * sx.ess_mean));  // measured 0.9996 (tolerance 0.017)
  EXPECT_NEAR(sy.sd, 0.5, 4.0 * sy.sd / std::sqrt(2.0 * sy.ess_mean));  // measured 0.5015
  // The 2.5 and 97.5 % quantiles of x: 1 ± 1.95996 (measured 1.5 and 0.4 MCSE away).
  EXPECT_NEAR(sx.quantiles[0], 1.0 - 1.959964, 4.0 * sx.mcse_quantiles[0]);
  EXPECT_NEAR(sx.quantiles[4], 1.0 + 1.959964, 4.0 * sx.mcse_quantiles[4]);
}

// The sampling phase's kernels are the states of the warm-up's second half: with W = 16 walkers,
// w = 40 warm-up steps and at most 64 kernels, 4 states per walker at every 5th step back from
// the last (steps 40, 35, 30, 25); none without KDE moves or with warmup_kernels = 0; and they
// stay as they are through the sampling phase.
TEST(EnsembleSampler, TheFixedKernelsAreTheWarmupsSecondHalf) {
  const Target t = two_shapes();
  SamplerConfig cfg = config(3, 16, 2, 40, 20, 1);
  cfg.def.kde_fraction = 1.0;
  cfg.def.warmup_kernels = 64;
  EnsembleSampler s(t, cfg);
  ASSERT_TRUE(s.ready());
  std::vector<double> at25, at40;
  for (int i = 0; i < 40; ++i) {
    s.step();
    const PosteriorPart p = s.part();
    if (s.steps_done() == 24) {
      EXPECT_TRUE(p.runs[1].kernels.empty());
    } else if (s.steps_done() == 25) {
      at25 = p.runs[1].state_theta;
    } else if (s.steps_done() == 39) {
      EXPECT_EQ(p.runs[1].kernels.size(), 3u * 16u * 2u);
    }
  }
  const PosteriorPart end = s.part();
  at40 = end.runs[1].state_theta;
  const std::vector<double>& k = end.runs[1].kernels;
  ASSERT_EQ(k.size(), 64u * 2u);
  EXPECT_TRUE(std::equal(at25.begin(), at25.end(), k.begin()));
  EXPECT_TRUE(std::equal(at40.begin(), at40.end(), k.end() - 32));
  for (int i = 0; i < 10; ++i) s.step();
  EXPECT_TRUE(s.part().runs[1].kernels == k);
  EXPECT_EQ(end.warmup_kernels, 64u);
  cfg.def.kde_fraction = 0.0;
  EXPECT_EQ(run_sampler(t, cfg).warmup_kernels, 0u);
  EXPECT_TRUE(run_sampler(t, cfg).runs[0].kernels.empty());
  cfg.def.kde_fraction = 1.0;
  cfg.def.warmup_kernels = 0;
  EXPECT_TRUE(run_sampler(t, cfg).runs[0].kernels.empty());
}

// With the warm-up's kernels (the default) and KDE moves only, the slide's posterior is still the
// quadrature's, and the modes of two_shapes get their weights and moments; the fixed kernels give
// the share of the right mode a smaller MCSE than the other half's over the same run.
TEST(EnsembleSampler, FixedKernelsKeepThePosterior) {
  const std::array<double, 5> table{16.27821, 16.42007, 17.14149, 17.83370, 17.96326};
  SlideTarget slide;
  SamplerConfig c = slide_config(2);
  c.steps = 2000;
  c.def.kde_fraction = 1.0;
  const PosteriorPart p = run_sampler(slide.target, c);
  const Summary s = summarise_parameter(p, 0);
  // Measured: mean 17.13663 (MCSE 0.00090, 0.6 MCSE off; ESS 225324 of 256000 draws), quantiles
  // within 1.3 MCSE, sd 0.42944.
  EXPECT_NEAR(s.mean, 17.13609, 4.0 * s.mcse_mean);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(s.quantiles[k], table[k], 4.0 * s.mcse_quantiles[k]) << k;
  EXPECT_NEAR(s.sd, 0.42982, 4.0 * s.sd / std::sqrt(2.0 * s.ess_mean));
  // The same draws from 4 of the 32 walkers for 8 times the steps: the same posterior, and with
  // chains 8 times as long an R̂ nearer 1.
  c.def.sampling_walkers = 4;
  c.steps = 16000;
  const Summary g = summarise_parameter(run_sampler(slide.target, c), 0);
  // Measured: mean 17.13590 (MCSE 0.00102, 0.2 MCSE off; bulk ESS 181022), R̂ 1.00007 against
  // 1.00156 with all 32.
  EXPECT_NEAR(g.mean, 17.13609, 4.0 * g.mcse_mean);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(g.quantiles[k], table[k], 4.0 * g.mcse_quantiles[k]) << k;
  EXPECT_LT(std::fabs(g.rhat - 1.0), std::fabs(s.rhat - 1.0));

  const Target t = two_shapes();
  SamplerConfig cfg = config(7, 32, 4, 500, 1500, 2);
  cfg.def.kde_fraction = 1.0;
  // Measured: share 0.7000 (MCSE 0.0012); the right mode's mean, sd and correlation 4.0005, 0.7972,
  // 0.7981; the left mode's mean y 0.9979.
  const double mcse = expect_two_shapes(run_sampler(t, cfg));
  cfg.def.warmup_kernels = 0;
  double mcse_other = 0.0;
  share_right(run_sampler(t, cfg), &mcse_other);
  EXPECT_GT(mcse_other, 1.3 * mcse) << mcse_other << " " << mcse;  // measured 0.0025: 2.1 times
}

// A run with the warm-up's kernels continues, and merges from shards through their JSON, into
// exactly the single longer run: the kernels travel with the part. The kernels' count and the
// bandwidth are part of the identity, and a part whose kernels are not whole points is refused.
// 4 ensembles of 16 walkers, 60 warm-up steps, KDE moves only on at most 200 warm-up kernels.
SamplerConfig fixed_kernels_config(std::uint64_t seed, std::uint64_t steps) {
  SamplerConfig cfg = config(seed, 16, 4, 60, steps, 2);
  cfg.def.kde_fraction = 1.0;
  cfg.def.warmup_kernels = 200;
  return cfg;
}

// `whole`, the run of cfg's 4 ensembles, is what a run of `first` stored steps continued (through
// its JSON) and two shards of 2 ensembles merged (through theirs) give, bit for bit. Returns shard
// [0, 2) for further checks.
PosteriorPart expect_continues_and_merges(const Target& t, SamplerConfig cfg, const PosteriorPart& whole,
                                          std::uint64_t first) {
  const std::uint64_t steps = cfg.steps;
  cfg.steps = first;
  const PosteriorPart shorter = run_sampler(t, cfg);
  EXPECT_TRUE(same_result(continue_sampler(t, part_from_json(part_to_json(shorter), "s.json"), steps - first, 1), whole));
  cfg.steps = steps;
  cfg.ensemble_count = 2;
  const PosteriorPart a = run_sampler(t, cfg);
  cfg.first_ensemble = 2;
  const PosteriorPart b = run_sampler(t, cfg);
  EXPECT_TRUE(same_result(merge_parts({part_from_json(part_to_json(a), "a.json"), part_from_json(part_to_json(b), "b.json")},
                                      {"a.json", "b.json"}),
                          whole));
  return a;
}

TEST(EnsembleSampler, FixedKernelsContinueAndMergeBitForBit) {
  const Target t = two_shapes();
  SamplerConfig cfg = fixed_kernels_config(9, 120);
  const PosteriorPart longer = run_sampler(t, cfg);
  ASSERT_FALSE(longer.runs[0].kernels.empty());
  const PosteriorPart a = expect_continues_and_merges(t, cfg, longer, 50);
  cfg.ensemble_count = 2;
  cfg.first_ensemble = 2;
  cfg.def.kde_bandwidth = 1.0;
  EXPECT_THROW(merge_parts({a, run_sampler(t, cfg)}, {"a", "b"}), InputError);
  cfg.def.kde_bandwidth = 1.5;
  cfg.def.warmup_kernels = 100;
  EXPECT_THROW(merge_parts({a, run_sampler(t, cfg)}, {"a", "b"}), InputError);
  cfg.def.kde_bandwidth = 0.0;
  EXPECT_THROW(run_sampler(t, cfg), InputError);
  std::string text = part_to_json(a);
  const std::size_t at = text.find("\"kernels\":[") + 11;
  text.insert(at, "0.5,");
  try {
    part_from_json(text, "a.json");
    ADD_FAILURE() << "read kernels that are not whole points";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs[0].kernels"), std::string::npos) << e.what();
  }
}

// Under the warm-up's kernels each walker is its own chain, so a sampling phase of G < W walkers
// stores, bit for bit, walkers 0 .. G − 1 of the run of all W: G = 4 (in the first half only) and
// G = 10 (both halves). The part keeps G through its JSON, a continuation and a merge; G is part of
// the identity; G > W, G < W with other moves, and a part whose G is not in 1 .. W are refused;
// and a step of G walkers allocates nothing.
TEST(EnsembleSampler, FewerSamplingWalkersAreTheFullRunsFirstWalkers) {
  const Target t = two_shapes();
  SamplerConfig cfg = fixed_kernels_config(13, 80);
  const PosteriorPart all = run_sampler(t, cfg);
  const std::size_t d = 2, W = 16;
  EXPECT_EQ(all.sampling_walkers, W);
  for (std::size_t G : {std::size_t{4}, std::size_t{10}}) {
    cfg.def.sampling_walkers = G;
    const PosteriorPart some = run_sampler(t, cfg);
    ASSERT_EQ(some.sampling_walkers, G);
    EXPECT_EQ(chain_layout(some).walkers, G);
    for (std::size_t e = 0; e < 4; ++e) {
      const EnsembleDraws &a = all.runs[e], &b = some.runs[e];
      ASSERT_EQ(b.stored_steps, 80u);
      ASSERT_EQ(b.theta.size(), 80u * G * d);
      EXPECT_TRUE(b.kernels == a.kernels) << e;
      bool same = true;
      for (std::size_t s = 0; s < 80; ++s) {
        for (std::size_t w = 0; w < G; ++w) {
          same = same && std::memcmp(&b.theta[(s * G + w) * d], &a.theta[(s * W + w) * d], d * sizeof(double)) == 0 &&
                 std::memcmp(&b.log_density[s * G + w], &a.log_density[s * W + w], sizeof(double)) == 0;
        }
      }
      EXPECT_TRUE(same) << "G " << G << ", ensemble " << e;
      EXPECT_EQ(b.sampling.proposals, 80u * G);
      // The walkers that do not draw stay where the warm-up left them.
      EXPECT_TRUE(std::equal(b.state_theta.begin() + G * d, b.state_theta.end(), b.kernels.end() - (W - G) * d));
    }
    const PosteriorPart a = expect_continues_and_merges(t, cfg, some, 30);
    SamplerConfig other = cfg;
    other.def.sampling_walkers = 6;
    other.ensemble_count = 2;
    other.first_ensemble = 2;
    EXPECT_THROW(merge_parts({a, run_sampler(t, other)}, {"a", "b"}), InputError);
  }
  const auto rejects = [&](SamplerConfig c, const char* key) {
    try {
      run_sampler(t, c);
      ADD_FAILURE() << "accepted " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  SamplerConfig bad = cfg;
  bad.def.sampling_walkers = 17;
  rejects(bad, "posterior.sampling_walkers");
  bad.def.sampling_walkers = 8;
  bad.def.kde_fraction = 0.9;
  rejects(bad, "posterior.sampling_walkers");
  bad.def.kde_fraction = 1.0;
  bad.def.warmup_kernels = 0;
  rejects(bad, "posterior.sampling_walkers");
  cfg.def.sampling_walkers = 4;
  const std::string text = part_to_json(run_sampler(t, cfg));
  for (const char* g : {"0", "18"}) {
    std::string edited = text;
    const std::size_t at = edited.find("\"sampling_walkers\":4");
    ASSERT_NE(at, std::string::npos);
    edited.replace(at, 20, std::string("\"sampling_walkers\":") + g);
    try {
      part_from_json(edited, "g.json");
      ADD_FAILURE() << "read sampling_walkers " << g;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("sampling_walkers"), std::string::npos) << e.what();
    }
  }
  EnsembleSampler s(t, cfg);
  ASSERT_TRUE(s.ready());
  s.reserve(100);
  for (int i = 0; i < 62; ++i) s.step();  // the warm-up, its kernels' fit, the first sampling steps
  const long before = crashfit::test::allocations();
  for (int i = 0; i < 50; ++i) s.step();
  EXPECT_EQ(crashfit::test::allocations() - before, 0);
}

TEST(EnsembleSampler, KdeMovesAreBitIdenticalForAnyThreadCountAndAllocateNothing) {
  const Target t = two_modes();
  SamplerConfig cfg = config(11, 16, 4, 20, 100, 1);
  cfg.def.kde_fraction = 0.4;
  cfg.def.mode_jump_fraction = 0.1;
  const PosteriorPart one = run_sampler(t, cfg);
  cfg.threads = 2;
  const PosteriorPart two = run_sampler(t, cfg);
  EXPECT_TRUE(same_result(one, two));
  // A sampler without KDE moves keeps the streams it had before they existed: another result.
  cfg.def.kde_fraction = 0.0;
  EXPECT_FALSE(same_result(one, run_sampler(t, cfg)));
  cfg.def.kde_fraction = 0.4;
  for (unsigned threads : {1u, 2u}) {
    cfg.threads = threads;
    EnsembleSampler s(t, cfg);
    ASSERT_TRUE(s.ready());
    s.reserve(200);
    for (int i = 0; i < 5; ++i) s.step();
    const long before = crashfit::test::allocations();
    for (int i = 0; i < 200; ++i) s.step();
    EXPECT_EQ(crashfit::test::allocations() - before, 0) << threads;
  }
}

// Each share of moves (mode jumps, KDE moves) is checked, recorded in the part and its JSON, and
// part of the study's identity; together they may not exceed every move.
TEST(EnsembleSampler, MoveSharesAreCheckedAndPartOfTheIdentity) {
  const Target t = two_modes();
  struct Share {
    double SamplerDef::*def;
    double PosteriorPart::*part;
  };
  for (const Share share : {Share{&SamplerDef::mode_jump_fraction, &PosteriorPart::mode_jump_fraction},
                            Share{&SamplerDef::kde_fraction, &PosteriorPart::kde_fraction}}) {
    SamplerConfig cfg;
    cfg.walkers = 8;
    cfg.steps = 8;
    cfg.def.*share.def = 1.5;
    EXPECT_THROW(run_sampler(t, cfg), InputError);
    cfg.def.*share.def = -0.1;
    EXPECT_THROW(run_sampler(t, cfg), InputError);
    cfg.def.*share.def = 0.1;
    cfg.ensemble_count = 2;
    const PosteriorPart a = run_sampler(t, cfg);
    cfg.first_ensemble = 2;
    cfg.def.*share.def = 0.2;
    const PosteriorPart b = run_sampler(t, cfg);
    EXPECT_THROW(merge_parts({a, b}, {"a", "b"}), InputError);
    const PosteriorPart back = part_from_json(part_to_json(a), "a.json");
    EXPECT_EQ(back.*share.part, 0.1);
    EXPECT_TRUE(same_result(back, a));
  }
  SamplerConfig cfg;
  cfg.walkers = 8;
  cfg.steps = 8;
  cfg.def.mode_jump_fraction = 0.5;
  cfg.def.kde_fraction = 0.6;
  EXPECT_THROW(run_sampler(t, cfg), InputError);
}

}  // namespace uncertainty_ensemble_sampler_test
}  // namespace crashfit::uncertainty

#include "tests/support/defaults.h"
#include "tests/support/conversions.h"

namespace crashfit::uncertainty {
namespace uncertainty_ensemble_sampler_test {

// Every default of SamplerDef is its in-class value and what sampler_defaults() returns, as
// ensemble_sampler.h documents them.
TEST(EnsembleSampler, DefaultsAreTheInClassValues) {
  const SamplerDef in_class{}, fn = sampler_defaults();
  using test::expect_default;
  expect_default(in_class.stretch_a, fn.stretch_a, 2.0, "stretch_a");
  expect_default(in_class.mode_jump_fraction, fn.mode_jump_fraction, 0.0, "mode_jump_fraction");
  expect_default(in_class.kde_fraction, fn.kde_fraction, 0.0, "kde_fraction");
  expect_default(in_class.kde_bandwidth, fn.kde_bandwidth, 1.5, "kde_bandwidth");
  expect_default<std::uint64_t>(in_class.warmup_kernels, fn.warmup_kernels, 1024, "warmup_kernels");
  expect_default<std::size_t>(in_class.sampling_walkers, fn.sampling_walkers, 0, "sampling_walkers");
  expect_default(in_class.init_attempts, fn.init_attempts, 1000, "init_attempts");
  expect_default(in_class.ball_truncation_sd, fn.ball_truncation_sd, 3.0, "ball_truncation_sd");
  expect_default<std::uint64_t>(in_class.ess_check_every, fn.ess_check_every, 100, "ess_check_every");
}

}  // namespace uncertainty_ensemble_sampler_test
}  // namespace crashfit::uncertainty

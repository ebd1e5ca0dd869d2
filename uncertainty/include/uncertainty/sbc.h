#pragma once
// Simulation-based calibration (Talts, Betancourt, Simpson, Vehtari & Gelman, "Validating Bayesian
// inference algorithms with simulation-based calibration", arXiv:1804.06788, 2018), generic over
// the model: for n = 1..N,
//   1. draw θ̃ from the prior;
//   2. simulate the evidence ỹ from θ̃, with noise from the likelihood;
//   3. run the posterior on ỹ and keep L nearly independent draws θ_1..θ_L;
//   4. record the rank r_n = #{ℓ : θ_ℓ < θ̃} in 0..L, for each parameter.
// If the posterior is right, each r_n is uniform on 0..L. The test: a histogram of B bins of
// (L + 1)/B ranks each against the uniform, by χ² with B − 1 degrees of freedom (p > 0.01), and the
// coverage of the central 50 % and 90 % intervals (the fraction of θ̃ inside them) within the
// binomial 99 % band nominal ± 2.576·√(nominal(1 − nominal)/N) (../shared/notes/inference.md).
// A ∪-shaped histogram means a posterior too narrow (a likelihood σ smaller than the noise), a ∩
// a posterior too wide, a slope a bias.
//
// Replication n draws its truth and its noise from counter-based streams keyed by (seed, n), so
// the study is reproducible and each replication independent of the others.
#include <cstdint>
#include <functional>
#include <vector>

#include "uncertainty/rng.h"

namespace crashfit::uncertainty {

struct SbcConfig {
  std::uint64_t seed = 0;
  std::uint64_t replications = 0;  // N
  std::size_t draws = 99;          // L: posterior draws per replication (ranks 0..L)
  std::size_t bins = 20;           // B: divides L + 1
};

template <class Evidence>
struct SbcProblem {
  std::size_t dimension = 0;
  std::function<void(Stream& g, double* theta)> sample_prior;
  // The evidence of θ with the likelihood's noise drawn from g.
  std::function<Evidence(const double* theta, Stream& g)> simulate;
  // The posterior given the evidence: L nearly independent draws, draws[ℓ·dimension + i]. False
  // when the run failed (e.g. no start): the replication is counted and left out.
  std::function<bool(const Evidence& y, std::uint64_t replication, double* draws)> posterior;
};

// The binomial 99 % band of a coverage over N replications.
struct CoverageBand {
  double nominal = 0.0;  // the fraction of ranks inside the interval under uniformity
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double x) const { return x >= lo && x <= hi; }
};
// The central `level` interval of L draws holds the truth when its rank r lies in
// [c, L − c], c = round((L + 1)(1 − level)/2); under uniformity that has probability
// (L + 1 − 2c)/(L + 1), exactly `level` when (L + 1)(1 − level)/2 is an integer (L = 99).
std::size_t coverage_cut(double level, std::size_t draws);
CoverageBand coverage_band(double level, std::size_t draws, std::uint64_t replications);

struct SbcParameter {
  std::vector<std::uint32_t> ranks;       // per replication that ran
  std::vector<std::uint64_t> histogram;   // B bins
  double chi_square = 0.0;                // Σ (O − E)²/E, E = N/B
  double p_value = 0.0;                   // Pr(χ²_{B−1} >= chi_square)
  double coverage_50 = 0.0;
  double coverage_90 = 0.0;
  CoverageBand band_50;
  CoverageBand band_90;
  bool uniform() const { return p_value > 0.01; }
  bool covered() const { return band_50.contains(coverage_50) && band_90.contains(coverage_90); }
};

struct SbcResult {
  std::uint64_t replications = 0;  // asked for
  std::uint64_t failed = 0;        // posterior runs that failed, left out
  std::size_t draws = 0;
  std::size_t bins = 0;
  std::vector<SbcParameter> parameters;
};

// The rank of the truth among L draws spaced by `stride` doubles: #{ℓ : draws[ℓ·stride] < truth}.
std::uint32_t sbc_rank(double truth, const double* draws, std::size_t count, std::size_t stride);

// The histogram, χ² test and coverages of one parameter's ranks (each in 0..L).
SbcParameter sbc_statistics(std::vector<std::uint32_t> ranks, std::size_t draws, std::size_t bins);

// The keys of replication n's streams: 0 for the truth, 1 for the evidence's noise.
std::uint64_t sbc_stream_key(std::uint64_t seed, std::uint64_t replication, std::uint64_t stream);

// Checks the configuration (assert: it is the test's, not the user's): N >= 1, L >= 1, B >= 2 and
// B divides L + 1.
void check_sbc_config(const SbcConfig& cfg);

template <class Evidence>
SbcResult run_sbc(const SbcProblem<Evidence>& problem, const SbcConfig& cfg) {
  check_sbc_config(cfg);
  const std::size_t d = problem.dimension;
  std::vector<std::vector<std::uint32_t>> ranks(d);
  std::vector<double> truth(d), draws(cfg.draws * d);
  SbcResult r;
  r.replications = cfg.replications;
  r.draws = cfg.draws;
  r.bins = cfg.bins;
  for (std::uint64_t n = 0; n < cfg.replications; ++n) {
    Stream g_truth(sbc_stream_key(cfg.seed, n, 0));
    Stream g_noise(sbc_stream_key(cfg.seed, n, 1));
    problem.sample_prior(g_truth, truth.data());
    const Evidence y = problem.simulate(truth.data(), g_noise);
    if (!problem.posterior(y, n, draws.data())) {
      ++r.failed;
      continue;
    }
    for (std::size_t i = 0; i < d; ++i) ranks[i].push_back(sbc_rank(truth[i], draws.data() + i, cfg.draws, d));
  }
  for (std::size_t i = 0; i < d; ++i) r.parameters.push_back(sbc_statistics(std::move(ranks[i]), cfg.draws, cfg.bins));
  return r;
}

}  // namespace crashfit::uncertainty

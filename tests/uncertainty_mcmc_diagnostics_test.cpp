// The diagnostics (uncertainty/mcmc_diagnostics.h) on synthetic chains with known answers
// (../shared/notes/inference.md): iid normal draws give R̂ → 1 and ESS ≈ S; AR(1) with coefficient
// ρ gives τ = (1 + ρ)/(1 − ρ) and ESS ≈ S(1 − ρ)/(1 + ρ); a shifted chain, a chain of another
// scale and a drifting chain all give R̂ > 1.01; an ensemble's copies of one walker count once;
// the MCSEs of the mean and of quantiles match the asymptotic standard errors of iid draws.
#include "uncertainty/mcmc_diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "uncertainty/rng.h"

namespace crashfit::uncertainty {
namespace uncertainty_mcmc_diagnostics_test {

double normal(Stream& g) {
  const double u1 = g.uniform01_open_low(), u2 = g.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// M chains of N draws of x_t = ρ x_{t−1} + √(1 − ρ²) ε_t, started from the stationary N(0, 1).
std::vector<double> ar1(std::size_t M, std::size_t N, double rho, std::uint64_t seed) {
  std::vector<double> x(M * N);
  for (std::size_t c = 0; c < M; ++c) {
    Stream g(stream_key(seed, 0, c, 0));
    double v = normal(g);
    for (std::size_t t = 0; t < N; ++t) {
      x[c * N + t] = v;
      v = rho * v + std::sqrt(1.0 - rho * rho) * normal(g);
    }
  }
  return x;
}

TEST(McmcDiagnostics, IidNormalChainsHaveRhatOneAndEssNearTheirSize) {
  // inference.md: 4 × 1000 iid N(0, 1): R̂ within 0.005 of 1 (a reference implementation's largest
  // over 200 repetitions: 1.0021), bulk ESS 3442-4341 over the same 200.
  const ChainLayout L{4, 1000, 1};
  double worst_rhat = 1.0, lo_ess = 1e9, hi_ess = 0.0;
  for (std::uint64_t rep = 0; rep < 50; ++rep) {
    const std::vector<double> x = ar1(4, 1000, 0.0, 1000 + rep);
    const Summary s = summarise(x, L);
    EXPECT_NEAR(s.rhat, 1.0, 0.005) << rep;
    EXPECT_GE(s.ess_bulk, 3442.0 * 0.97) << rep;  // the reference's band, widened by 3 % for our 50 draws
    EXPECT_LE(s.ess_bulk, 4341.0 * 1.03) << rep;
    EXPECT_GT(s.ess_tail, 2800.0) << rep;          // an indicator's ESS is noisier
    EXPECT_LT(s.ess_tail, 5200.0) << rep;
    worst_rhat = std::max(worst_rhat, s.rhat);
    lo_ess = std::min(lo_ess, s.ess_bulk);
    hi_ess = std::max(hi_ess, s.ess_bulk);
  }
  // Measured over these 50: largest |R̂ − 1| 0.0012, bulk ESS 3467-4236, tail ESS 3397-4191.
  RecordProperty("worst_rhat", std::to_string(worst_rhat));
  RecordProperty("bulk_ess_range", std::to_string(lo_ess) + "-" + std::to_string(hi_ess));
}

TEST(McmcDiagnostics, Ar1ChainsHaveTheirAutocorrelationTime) {
  // ρ = 0.9: τ = 19, ESS = S/19 = 1052.6 for 4 × 5000. One realisation is within ~25 % (inference.md);
  // the mean of 8 realisations within 10 % (the spread of one is ~10 %, so of 8 ~3.5 %).
  const ChainLayout L{4, 5000, 1};
  double sum_ess = 0.0, sum_tau = 0.0;
  for (std::uint64_t rep = 0; rep < 8; ++rep) {
    const std::vector<double> x = ar1(4, 5000, 0.9, 77 + rep);
    const Summary s = summarise(x, L);
    EXPECT_NEAR(s.ess_bulk, 1052.6, 0.25 * 1052.6) << rep;
    EXPECT_NEAR(s.ess_mean, 1052.6, 0.25 * 1052.6) << rep;
    EXPECT_NEAR(s.rhat, 1.0, 0.01) << rep;
    sum_ess += s.ess_bulk;
    sum_tau += s.tau;
  }
  EXPECT_NEAR(sum_ess / 8, 1052.6, 0.10 * 1052.6);  // measured 1048.6 (single ones 982-1147)
  EXPECT_NEAR(sum_tau / 8, 19.0, 0.10 * 19.0);      // measured 19.13
  // ρ = 0.5: τ = 3, ESS = 20000/3 = 6667.
  const Summary s5 = summarise(ar1(4, 5000, 0.5, 5), L);
  EXPECT_NEAR(s5.ess_bulk, 6667.0, 0.15 * 6667.0);  // measured 7245
}

TEST(McmcDiagnostics, RhatDetectsChainsThatDisagree) {
  const ChainLayout L{4, 1000, 1};
  // One chain shifted by one standard deviation: bulk R̂ well above 1.01.
  std::vector<double> x = ar1(4, 1000, 0.0, 9);
  for (std::size_t t = 0; t < 1000; ++t) x[3 * 1000 + t] += 1.0;
  const Summary shifted = summarise(x, L);
  EXPECT_GT(shifted.rhat_bulk, 1.05);  // measured 1.092
  EXPECT_GT(split_rhat(x, L), 1.05);   // classic split-R̂: measured 1.093

  // One chain with three times the spread, same mean: only the folded R̂ sees it.
  std::vector<double> y = ar1(4, 1000, 0.0, 10);
  for (std::size_t t = 0; t < 1000; ++t) y[1000 + t] *= 3.0;
  const Summary wide = summarise(y, L);
  EXPECT_LT(wide.rhat_bulk, 1.01);    // measured 0.999
  EXPECT_GT(wide.rhat_folded, 1.05);  // measured 1.153
  EXPECT_EQ(wide.rhat, wide.rhat_folded);

  // Every chain drifting by 2 sd over its length: the same in every chain, so only splitting the
  // chains reveals it. Expected ≈ 1.12 before rank normalisation: halves' means 0.5 and 1.5,
  // within-half variance 1 + 1/12.
  std::vector<double> z = ar1(4, 1000, 0.0, 11);
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t t = 0; t < 1000; ++t) z[c * 1000 + t] += 2.0 * t / 1000.0;
  EXPECT_GT(summarise(z, L).rhat_bulk, 1.05);  // measured 1.109
}

TEST(McmcDiagnostics, EnsembleWalkersCountByTheirIndependence) {
  // 4 ensembles of 8 walkers over 500 steps. Independent walkers: ESS ≈ S = 16000.
  const ChainLayout L{4, 500, 8};
  std::vector<double> x(L.size());
  Stream g(stream_key(3, 0, 0, 0));
  for (double& v : x) v = normal(g);
  const Summary indep = summarise(x, L);
  EXPECT_NEAR(indep.ess_bulk, 16000.0, 0.2 * 16000.0);  // measured 14911
  EXPECT_NEAR(indep.tau, 1.0, 0.2);  // measured 1.105
  // Every walker a copy of the ensemble's first: the draws are worth one walker's, ESS ≈ 2000.
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t t = 0; t < 500; ++t)
      for (std::size_t w = 1; w < 8; ++w) x[(c * 500 + t) * 8 + w] = x[(c * 500 + t) * 8];
  const Summary copies = summarise(x, L);
  EXPECT_NEAR(copies.ess_mean, 2000.0, 0.2 * 2000.0);  // measured 1894
  EXPECT_NEAR(copies.ess_bulk, 2000.0, 0.2 * 2000.0);  // measured 1884
}

TEST(McmcDiagnostics, StandardErrorsMatchTheIidAsymptotics) {
  // S iid N(0, 1) draws: the mean's SE is 1/√S; the p-quantile's is √(p(1−p))/φ(z_p)/√S, i.e.
  // 1.2533/√S for the median and 2.6711/√S for the 2.5 % quantile (asymptotic normality of sample
  // quantiles). Averaged over 10 sets of 4 × 2000 to smooth the order statistics' noise.
  const ChainLayout L{4, 2000, 1};
  const double rootS = std::sqrt(8000.0);
  double m = 0, q50 = 0, q025 = 0, q975 = 0;
  for (std::uint64_t rep = 0; rep < 10; ++rep) {
    const Summary s = summarise(ar1(4, 2000, 0.0, 500 + rep), L);
    m += s.mcse_mean / 10;
    q025 += s.mcse_quantiles[0] / 10;
    q50 += s.mcse_quantiles[2] / 10;
    q975 += s.mcse_quantiles[4] / 10;
  }
  EXPECT_NEAR(m * rootS, 1.0, 0.05);      // measured 1.006
  EXPECT_NEAR(q50 * rootS, 1.2533, 0.15);  // measured 1.295
  EXPECT_NEAR(q025 * rootS, 2.6711, 0.4);  // measured 2.486
  EXPECT_NEAR(q975 * rootS, 2.6711, 0.4);  // measured 2.448
}

TEST(McmcDiagnostics, QuantilesRanksAndConstants) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 1.0), 4.0);
  // Ties share the average rank: ranks 1, 2.5, 2.5, 4 of S = 4.
  const std::vector<double> z = rank_normalise(std::vector<double>{0.3, 7.0, 7.0, 9.0});
  EXPECT_EQ(z[1], z[2]);
  EXPECT_NEAR(z[0], -1.0491313979639, 1e-12);  // Φ⁻¹(0.625/4.25)
  EXPECT_NEAR(z[1], 0.0, 1e-15);
  EXPECT_NEAR(z[3], 1.0491313979639, 1e-12);
  // A constant has no within-chain variance: NaN diagnostics, not a division by zero's infinity.
  const Summary c = summarise(std::vector<double>(400, 2.0), ChainLayout{4, 100, 1});
  EXPECT_EQ(c.mean, 2.0);
  EXPECT_TRUE(std::isnan(c.rhat));
  EXPECT_TRUE(std::isnan(c.ess_bulk));
}

TEST(McmcDiagnostics, ProbabilityOfAStatementHasItsStandardError) {
  // Pr(x > 1) for N(0, 1) is 1 − Φ(1) = 0.1586553. The MCSE must be the actual spread of the
  // estimate: over 60 realisations of 4 × 2000 draws, iid and AR(1) with ρ = 0.9 (whose indicator
  // decorrelates faster than x itself, so its ESS is not S/19), the standard deviation of p̂
  // against the mean reported MCSE. An sd from 60 values is uncertain by ~9 %: tolerance 25 %.
  const ChainLayout L{4, 2000, 1};
  for (double rho : {0.0, 0.9}) {
    double sum = 0.0, sum2 = 0.0, mcse = 0.0;
    const int R = 60;
    for (int rep = 0; rep < R; ++rep) {
      const std::vector<double> x = ar1(4, 2000, rho, 3000 + rep);
      std::vector<double> ind(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) ind[i] = x[i] > 1.0 ? 1.0 : 0.0;
      const Probability p = estimate_probability(ind, L);
      sum += p.p;
      sum2 += p.p * p.p;
      mcse += p.mcse / R;
    }
    const double mean = sum / R, sd = std::sqrt((sum2 - R * mean * mean) / (R - 1));
    EXPECT_NEAR(mean, 0.1586553, 4.0 * sd / std::sqrt(R)) << rho;
    EXPECT_NEAR(mcse / sd, 1.0, 0.25) << rho;  // measured 1.033 (iid), 1.128 (ρ = 0.9)
    if (rho == 0.0) {
      EXPECT_NEAR(mcse, std::sqrt(0.1586553 * 0.8413447 / 8000.0), 0.1 * mcse);
    }
  }
  const Probability all = estimate_probability(std::vector<double>(400, 1.0), ChainLayout{4, 100, 1});
  EXPECT_EQ(all.p, 1.0);
  EXPECT_TRUE(std::isnan(all.mcse));
}

}  // namespace uncertainty_mcmc_diagnostics_test
}  // namespace crashfit::uncertainty

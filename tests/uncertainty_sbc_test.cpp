// Simulation-based calibration (uncertainty/sbc.h): the rank, histogram, χ² and coverage machinery
// against hand-computed values and inference.md's bands; then the whole loop on the locked-wheel
// slide (closed-form forward model, the ensemble sampler as the posterior): with the likelihood's
// σ equal to the noise the ranks are uniform and the coverages inside their bands, and with σ
// mis-specified the test fails as it must (∪-shaped ranks for a σ too small, ∩ for one too large).
#include "uncertainty/sbc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "uncertainty/ensemble_sampler.h"
#include "tests/support/conversions.h"

namespace crashfit::uncertainty {
namespace uncertainty_sbc_test {

TEST(Sbc, RanksHistogramsAndChiSquare) {
  const std::vector<double> draws{3.0, 1.0, 2.0, 2.0, 5.0};
  EXPECT_EQ(sbc_rank(2.0, draws.data(), 5, 1), 1u);  // strictly below: only 1.0
  EXPECT_EQ(sbc_rank(2.5, draws.data(), 5, 1), 3u);
  EXPECT_EQ(sbc_rank(9.0, draws.data(), 5, 1), 5u);
  EXPECT_EQ(sbc_rank(2.5, draws.data(), 3, 2), 1u);  // every second value: 3, 2, 5

  // Every rank 0..99 exactly twice: a flat histogram, χ² = 0, p = 1, coverages exactly nominal.
  std::vector<std::uint32_t> flat;
  for (std::uint32_t r = 0; r < 100; ++r) flat.insert(flat.end(), {r, r});
  const SbcParameter f = sbc_statistics(flat, 99, 20);
  for (std::uint64_t h : f.histogram) EXPECT_EQ(h, 10u);
  EXPECT_EQ(f.chi_square, 0.0);
  EXPECT_EQ(f.p_value, 1.0);
  EXPECT_DOUBLE_EQ(f.coverage_50, 0.5);  // ranks 25..74
  EXPECT_DOUBLE_EQ(f.coverage_90, 0.9);  // ranks 5..94
  EXPECT_TRUE(f.uniform());
  EXPECT_TRUE(f.covered());
  // inference.md's bands for N = 200: [0.845, 0.955] and [0.409, 0.591] (mpmath: 0.8453584,
  // 0.9546416, 0.4089307, 0.5910693).
  EXPECT_NEAR(f.band_90.lo, 0.8453584, 1e-7);
  EXPECT_NEAR(f.band_90.hi, 0.9546416, 1e-7);
  EXPECT_NEAR(f.band_50.lo, 0.4089307, 1e-7);
  EXPECT_NEAR(f.band_50.hi, 0.5910693, 1e-7);

  // L = 3, B = 4 (one rank per bin), counts 10, 20, 30, 40: E = 25, χ² = (225 + 25 + 25 + 225)/25
  // = 20 with 3 dof, p = Q(1.5, 10) = 1.69742e-4 (mpmath).
  std::vector<std::uint32_t> skew;
  for (std::uint32_t r = 0; r < 4; ++r) skew.insert(skew.end(), 10 * (r + 1), r);
  const SbcParameter s = sbc_statistics(skew, 3, 4);
  EXPECT_DOUBLE_EQ(s.chi_square, 20.0);
  EXPECT_NEAR(s.p_value, 1.69742435552826e-4, 1e-15);
  EXPECT_FALSE(s.uniform());
}

// The slide: v ~ U[5, 40] m/s, d = v²/(2μg) observed with Gaussian noise of 1 m; the posterior
// assumes σ_assumed.
using crashfit::test::kG;
constexpr double kMu = 0.75, kNoise = 1.0;

SbcResult slide_sbc(double sigma_assumed, std::uint64_t replications) {
  SbcProblem<double> p;
  p.dimension = 1;
  p.sample_prior = [](Stream& g, double* v) { v[0] = sample_uniform(g, 5.0, 40.0); };
  p.simulate = [](const double* v, Stream& g) {
    return v[0] * v[0] / (2.0 * kMu * kG) + kNoise * sample_truncated_standard_normal(g, std::numeric_limits<double>::infinity());
  };
  p.posterior = [sigma_assumed](const double& d_obs, std::uint64_t n, double* draws) {
    Target t;
    t.lo = {5.0};
    t.hi = {40.0};
    t.log_density = [d_obs, sigma_assumed](const double* v, void*) {
      const double r = (v[0] * v[0] / (2.0 * kMu * kG) - d_obs) / sigma_assumed;
      return Evaluation{-0.5 * r * r, true};
    };
    SamplerConfig c;
    c.seed = 1000 + n;
    c.walkers = 26;  // 4 × 26 = 104 walkers: 99 independent draws from the last step
    c.ensembles = 4;
    c.warmup_steps = 500;  // from starts dispersed over [5, 40]: ~20 τ (τ ≈ 25 steps)
    c.steps = 4;
    c.threads = 1;
    const PosteriorPart part = run_sampler(t, c);
    return part.status == SamplerStatus::Ok && independent_draws(part, 99, 25, draws);
  };
  SbcConfig cfg;
  cfg.seed = 42;
  cfg.replications = replications;
  return run_sbc(p, cfg);
}

TEST(Sbc, TheSlidePosteriorIsCalibrated) {
  const SbcResult r = slide_sbc(kNoise, 200);
  ASSERT_EQ(r.failed, 0u);
  const SbcParameter& v = r.parameters[0];
  ASSERT_EQ(v.ranks.size(), 200u);
  // Measured histogram (20 bins of 5 ranks): 10 4 8 10 13 9 6 14 14 13 7 7 16 11 10 12 10 9 7 10.
  EXPECT_TRUE(v.uniform()) << v.p_value;             // measured p = 0.549
  EXPECT_TRUE(v.band_50.contains(v.coverage_50)) << v.coverage_50;  // measured 0.535
  EXPECT_TRUE(v.band_90.contains(v.coverage_90)) << v.coverage_90;  // measured 0.900
}

TEST(Sbc, DetectsAMisSpecifiedSigma) {
  // 100 replications each (the failures are far outside the bands). σ assumed 0.5 m for noise of 1 m: the posterior is half as wide as it should be, so the truth
  // falls in the outer ranks: ∪-shaped. The 90 % interval then covers Pr(|Z| < 1.645·0.5) = 0.59.
  const SbcParameter narrow = slide_sbc(0.5, 100).parameters[0];
  EXPECT_LT(narrow.p_value, 0.01);                       // measured 1.4e-10
  EXPECT_LT(narrow.coverage_90, narrow.band_90.lo);      // measured 0.650
  EXPECT_LT(narrow.coverage_50, narrow.band_50.lo);      // measured 0.250
  const std::uint64_t outer = narrow.histogram.front() + narrow.histogram.back();
  EXPECT_GT(outer, 2u * 2u * 100u / 20u);                // twice the uniform's 10: measured 18 + 17
  // σ assumed 2 m: twice too wide, the truth sits in the middle ranks: ∩-shaped, 90 % covers
  // Pr(|Z| < 1.645·2) = 0.999.
  const SbcParameter wide = slide_sbc(2.0, 100).parameters[0];
  EXPECT_LT(wide.p_value, 0.01);                         // measured 4.5e-6
  EXPECT_GT(wide.coverage_90, wide.band_90.hi);          // measured 1.000
  EXPECT_LT(wide.histogram.front() + wide.histogram.back(), 100u / 20u);  // half the uniform's 10: measured 0 + 0
}

}  // namespace uncertainty_sbc_test
}  // namespace crashfit::uncertainty

// The KDE move's proposal density (uncertainty/kde_proposal.h):
//   - two groups apart in one coordinate, with a wide spread in another that dominates the whole
//     covariance, are found as the two clusters;
//   - the density is the kernel mixture up to a constant, against a direct sum in 1-D;
//   - draws have the mixture's mean and variance;
//   - too few walkers for a covariance give no fit; a fit, a draw and a density allocate nothing.
#include "uncertainty/kde_proposal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/allocation_counter.h"

namespace crashfit::uncertainty {
namespace uncertainty_kde_proposal_test {

// n walkers in 3-D: the first n_left at x ≈ −1, the others at x ≈ +1 (sd 0.1), y uniform on
// [−20, 20] (the spread of a parameter the evidence leaves open), z ~ N(0, 1).
std::vector<double> two_groups(std::size_t n, std::size_t n_left) {
  Stream g(2024);
  std::vector<double> x(n * 3);
  for (std::size_t k = 0; k < n; ++k) {
    x[k * 3 + 0] = (k < n_left ? -1.0 : 1.0) + 0.1 * sample_standard_normal(g);
    x[k * 3 + 1] = sample_uniform(g, -20.0, 20.0);
    x[k * 3 + 2] = sample_standard_normal(g);
  }
  return x;
}

TEST(KdeProposal, TwoGroupsApartAreTheTwoClusters) {
  const std::size_t n = 20, d = 3;
  const std::vector<double> x = two_groups(n, 12);
  KdeProposal q;
  resize(q, n, d);
  fit_kde(q, x.data(), n, d, 1.0);
  ASSERT_EQ(q.clusters, 2u);
  // Every walker of the first 12 in one cluster, the other 8 in the other.
  for (std::size_t k = 1; k < n; ++k) EXPECT_EQ(q.cluster[k] == q.cluster[0], k < 12) << k;
  EXPECT_EQ(q.size[q.cluster[0]], 12u);
  // Each cluster's mean is its group's: x ≈ ∓1.
  EXPECT_NEAR(q.centre[q.cluster[0] * d], -1.0, 0.1);
  EXPECT_NEAR(q.centre[q.cluster[n - 1] * d], 1.0, 0.1);
  // With fewer than d + 2 walkers in a group, the split is refused and one cluster is kept.
  const std::vector<double> few = two_groups(n, 4);
  fit_kde(q, few.data(), n, d, 1.0);
  EXPECT_EQ(q.clusters, 1u);
  // And d + 1 walkers in all have no covariance to fit.
  KdeProposal none;
  resize(none, 4, d);
  fit_kde(none, x.data(), 4, d, 1.0);
  EXPECT_EQ(none.clusters, 0u);
}

// 1-D, 4 walkers (one cluster: a split needs more than 2 in each): q(y) ∝ Σ_k exp(−(y − x_k)²/(2s²))
// with s² = b²h²σ², σ² the sample variance, h² = 4^(−2/5) and b the bandwidth's scale (1 and 1.5).
TEST(KdeProposal, TheDensityIsTheKernelMixture) {
  const std::vector<double> x = {0.3, 1.1, 1.9, 4.0};
  for (double b : {1.0, 1.5}) {
    KdeProposal q;
    resize(q, 4, 1);
    fit_kde(q, x.data(), 4, 1, b);
    ASSERT_EQ(q.clusters, 1u);
    const double mean = (0.3 + 1.1 + 1.9 + 4.0) / 4.0;
    double var = 0.0;
    for (double v : x) var += (v - mean) * (v - mean) / 3.0;
    const double s2 = b * b * std::pow(4.0, -0.4) * var;
    auto direct = [&](double y) {
      double sum = 0.0;
      for (double v : x) sum += std::exp(-(y - v) * (y - v) / (2.0 * s2));
      return std::log(sum);
    };
    double u = 0.0, w = 0.0;
    const double y0 = 1.0;
    const double at_y0 = kde_log_density(q, &y0, x.data(), 4, 1, &u, &w);
    for (double y : {-3.0, 0.0, 2.5, 4.0, 9.0}) {
      // Differences, so the constant cancels; to rounding (measured within 2.3e-16).
      EXPECT_NEAR(kde_log_density(q, &y, x.data(), 4, 1, &u, &w) - at_y0, direct(y) - direct(y0), 1e-12) << b << " " << y;
    }
    // Far in a tail the log-sum-exp keeps its value where the sum of exponentials underflows.
    const double far = 400.0;
    EXPECT_TRUE(std::isfinite(kde_log_density(q, &far, x.data(), 4, 1, &u, &w)));
  }
}

// Draws of the 1-D mixture: mean x̄ and variance s² + (1/n)Σ(x_k − x̄)².
TEST(KdeProposal, DrawsHaveTheMixturesMoments) {
  const std::vector<double> x = {0.3, 1.1, 1.9, 4.0};
  KdeProposal q;
  resize(q, 4, 1);
  fit_kde(q, x.data(), 4, 1, 1.0);
  const double mean = 1.825;
  double var = 0.0, spread = 0.0;
  for (double v : x) var += (v - mean) * (v - mean) / 3.0, spread += (v - mean) * (v - mean) / 4.0;
  const double want_var = std::pow(4.0, -0.4) * var + spread;
  Stream g(7);
  const int N = 200000;
  double s = 0.0, ss = 0.0, n = 0.0, y = 0.0;
  for (int i = 0; i < N; ++i) {
    const std::size_t j = static_cast<std::size_t>(i % 4);  // each kernel equally often
    sample_kde(q, x.data(), j, 1, g, &n, &y);
    s += y, ss += y * y;
  }
  const double m = s / N, v = ss / N - m * m;
  // Standard errors: √(v/N) = 0.0041 for the mean and about v·√(2/N) = 0.0106 for the variance
  // (more for a mixture, hence 6 of them). Measured: mean 1.82122 (0.9 of its standard error from
  // 1.825), variance 3.3510 against 3.3495 (0.1).
  EXPECT_NEAR(m, mean, 4.0 * std::sqrt(want_var / N));
  EXPECT_NEAR(v, want_var, 6.0 * want_var * std::sqrt(2.0 / N));
}

TEST(KdeProposal, AFitADrawAndADensityAllocateNothing) {
  const std::size_t n = 20, d = 3;
  const std::vector<double> x = two_groups(n, 12);
  KdeProposal q;
  resize(q, n, d);
  std::vector<double> scratch(2 * d), y(d);
  Stream g(3);
  const long before = crashfit::test::allocations();
  fit_kde(q, x.data(), n, d, 1.0);
  sample_kde(q, x.data(), 5, d, g, scratch.data(), y.data());
  const double l = kde_log_density(q, y.data(), x.data(), n, d, scratch.data(), scratch.data() + d);
  EXPECT_EQ(crashfit::test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(l));
}

}  // namespace uncertainty_kde_proposal_test
}  // namespace crashfit::uncertainty

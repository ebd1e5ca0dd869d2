// The mergeable statistics (uncertainty/histogram.h): bins in value order with a relative width of
// at most 2^-12, nearest-rank percentiles within half a bin, exact merges in any order.
#include "uncertainty/histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace crashfit::uncertainty {
namespace uncertainty_histogram_test {

QuantityStats stats_of(const std::vector<double>& v) {
  QuantityStats s;
  std::vector<std::uint32_t> keys;
  for (double x : v) {
    ++s.count;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    keys.push_back(bin_key(x));
  }
  std::sort(keys.begin(), keys.end());
  add_sorted_keys(s.hist, keys);
  return s;
}

std::vector<double> sample(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0.3, 2.0);
  std::vector<double> v(n);
  for (double& x : v) x = d(g);
  return v;
}

TEST(Histogram, KeysFollowTheValues) {
  std::vector<double> v = sample(20000, 1);
  v.insert(v.end(), {0.0, -0.0, 5e-324, -5e-324, 1e-300, -1e300, 1e300, 1.0, -1.0});
  std::sort(v.begin(), v.end());
  // (-0.0 == 0.0 sorts either way; its bin is the one just below +0.0's.)
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i - 1] < v[i]) {
      EXPECT_LE(bin_key(v[i - 1]), bin_key(v[i])) << v[i - 1] << " " << v[i];
    }
  }
  EXPECT_EQ(bin_key(-0.0) + 1, bin_key(0.0));
  double worst = 0.0;
  for (double x : v) {
    const std::uint32_t k = bin_key(x);
    ASSERT_LE(bin_lowest(k), x);
    ASSERT_GE(bin_highest(k), x);
    if (std::abs(x) > 1e-300) worst = std::max(worst, (bin_highest(k) - bin_lowest(k)) / std::abs(x));
  }
  EXPECT_LE(worst, std::ldexp(1.0, -12));  // measured 2.44e-4 = 2^-12 at the bottom of a binade
}

TEST(Histogram, NearestRankPercentiles) {
  const std::vector<double> v = sample(100000, 2);
  const QuantityStats s = stats_of(v);
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (int q : {1, 25, 159, 500, 841, 975, 999}) {
    const std::size_t rank = (static_cast<std::size_t>(q) * sorted.size() + 999) / 1000;  // ⌈q·n/1000⌉
    const double exact = sorted[rank - 1];
    const double p = *percentile(s, q);
    EXPECT_LE(std::abs(p - exact), std::ldexp(std::abs(exact), -13) + 1e-300) << q;  // half a bin
  }
  EXPECT_EQ(*percentile(s, 0), sorted.front());
  EXPECT_EQ(*percentile(s, 1000), sorted.back());
  EXPECT_FALSE(percentile(QuantityStats{}, 500));
  // The rank is integer arithmetic: the 2.5 % of 1..100000 is the 2500th value, not the 2501st.
  std::vector<double> ints;
  for (int i = 1; i <= 100000; ++i) ints.push_back(i);
  const QuantityStats si = stats_of(ints);
  EXPECT_NEAR(*percentile(si, 25), 2500.0, 0.31);  // bin half-width at 2500: 0.31; measured 2500.15
  EXPECT_NEAR(*percentile(si, 975), 97500.0, 12.0);
}

TEST(Histogram, RadixSortOfKeys) {
  std::vector<std::uint32_t> keys, scratch;
  for (double x : sample(50000, 4)) keys.push_back(bin_key(x));
  keys.push_back(0);
  keys.push_back((1u << 24) - 1);
  std::vector<std::uint32_t> expected = keys;
  std::sort(expected.begin(), expected.end());
  sort_keys(keys, scratch);
  EXPECT_EQ(keys, expected);
  std::vector<std::uint32_t> same(100, 77u);  // one digit in every pass
  sort_keys(same, scratch);
  EXPECT_EQ(same, std::vector<std::uint32_t>(100, 77u));
}

TEST(Histogram, MergeIsExactInAnyOrder) {
  const std::vector<double> v = sample(30000, 3);
  const QuantityStats whole = stats_of(v);
  std::vector<QuantityStats> parts;
  for (std::size_t a = 0; a < v.size(); a += 7000) {
    parts.push_back(stats_of(std::vector<double>(v.begin() + static_cast<long>(a),
                                                 v.begin() + static_cast<long>(std::min(v.size(), a + 7000)))));
  }
  QuantityStats forward, backward;
  for (const auto& p : parts) merge_into(forward, p);
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) merge_into(backward, *it);
  EXPECT_EQ(forward, whole);
  EXPECT_EQ(backward, whole);
  std::uint64_t total = 0;
  for (const Bin& b : whole.hist.bins) total += b.count;
  EXPECT_EQ(total, whole.count);
}

}  // namespace uncertainty_histogram_test
}  // namespace crashfit::uncertainty

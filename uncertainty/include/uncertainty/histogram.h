#pragma once
// Order statistics of a Monte Carlo output that are exact to merge: a sample's count, its exact
// minimum and maximum, and a histogram of fixed relative resolution with integer counts. Two
// partial results (threads, shards) merge by adding counts and taking the min of the minima and the
// max of the maxima, which is associative and commutative, so the merged statistics are bit for bit
// those of one pass over all the trials, in any order.
//
// The bins are the doubles' own binary layout: a value's bin is its sign, its 11-bit exponent and
// the top kMantissaBits bits of its mantissa. A bin therefore spans at most 2^-12 ≈ 0.024 % of the
// magnitude of the values in it, whatever the range of the data (no range has to be known before
// the run), and only bins that received a trial are stored. A percentile is located to its bin
// and reported as the bin's centre, clamped to the exact minimum and maximum: its error is at most
// half a bin, 2^-13 ≈ 0.012 % of its value. Memory grows with the number of distinct bins (at most
// 2^24 per quantity; about 10^3 to 10^5 in practice), not with the number of trials.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace crashfit::uncertainty {

inline constexpr int kMantissaBits = 12;

// The bin of a finite double, in the order of the values: x < y implies bin_key(x) <= bin_key(y).
std::uint32_t bin_key(double x);
// The smallest and the largest double in a bin, and its centre.
double bin_lowest(std::uint32_t key);
double bin_highest(std::uint32_t key);
double bin_centre(std::uint32_t key);

struct Bin {
  std::uint32_t key = 0;
  std::uint64_t count = 0;
  bool operator==(const Bin&) const = default;
};

// Bins sorted by key, every count > 0.
struct Histogram {
  std::vector<Bin> bins;
  bool operator==(const Histogram&) const = default;
};

// Sorts bin keys ascending in linear time (LSD radix sort, 8 bits per pass over the 24-bit keys;
// a pass is skipped when every key has the same digit). `scratch` is working memory.
void sort_keys(std::vector<std::uint32_t>& keys, std::vector<std::uint32_t>& scratch);

// Adds a run of keys, sorted ascending (a chunk of trials), to h.
void add_sorted_keys(Histogram& h, std::span<const std::uint32_t> keys);
// h += other (counts added bin by bin).
void merge_into(Histogram& h, const Histogram& other);

struct QuantityStats {
  std::uint64_t count = 0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  Histogram hist;
  bool operator==(const QuantityStats&) const = default;
};

void merge_into(QuantityStats& s, const QuantityStats& other);

// The nearest-rank percentile at `per_mille`/1000 (25 for 2.5 %, 500 for the median, 975 for
// 97.5 %): the ⌈q·n/1000⌉-th smallest value (the first for q = 0), located to its bin and reported
// as the bin's centre clamped to [min, max]. 0 gives min and 1000 gives max exactly. nullopt when
// the sample is empty. Integer arithmetic for the rank, so 2.5 % of 100000 is exactly rank 2500.
std::optional<double> percentile(const QuantityStats& s, int per_mille);

}  // namespace crashfit::uncertainty

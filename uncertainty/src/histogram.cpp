#include "uncertainty/histogram.h"

#include <algorithm>
#include <bit>
#include <cassert>

namespace crashfit::uncertainty {
namespace {

constexpr int kDropBits = 52 - kMantissaBits;  // mantissa bits below the bin resolution
constexpr std::uint64_t kSign = 1ull << 63;

// IEEE-754 bits to an unsigned integer in the order of the values: positive numbers above the
// negative ones, and the negatives' order reversed.
std::uint64_t ordered(double x) {
  const auto b = std::bit_cast<std::uint64_t>(x);
  return (b & kSign) != 0 ? ~b : (b | kSign);
}

double from_ordered(std::uint64_t u) {
  const std::uint64_t b = (u & kSign) != 0 ? (u & ~kSign) : ~u;
  return std::bit_cast<double>(b);
}

}  // namespace

std::uint32_t bin_key(double x) { return static_cast<std::uint32_t>(ordered(x) >> kDropBits); }

double bin_lowest(std::uint32_t key) { return from_ordered(static_cast<std::uint64_t>(key) << kDropBits); }

double bin_highest(std::uint32_t key) {
  return from_ordered((static_cast<std::uint64_t>(key) << kDropBits) | ((1ull << kDropBits) - 1));
}

double bin_centre(std::uint32_t key) { return 0.5 * bin_lowest(key) + 0.5 * bin_highest(key); }

void sort_keys(std::vector<std::uint32_t>& keys, std::vector<std::uint32_t>& scratch) {
  constexpr int kKeyBits = 1 + 11 + kMantissaBits;
  static_assert(kKeyBits <= 32);
  scratch.resize(keys.size());
  for (int shift = 0; shift < kKeyBits; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (std::uint32_t k : keys) ++start[((k >> shift) & 0xFFu) + 1];
    if (std::find(start.begin() + 1, start.end(), keys.size()) != start.end()) continue;  // one digit only
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    for (std::uint32_t k : keys) scratch[start[(k >> shift) & 0xFFu]++] = k;
    keys.swap(scratch);
  }
}

void add_sorted_keys(Histogram& h, std::span<const std::uint32_t> keys) {
  if (keys.empty()) return;
  assert(std::is_sorted(keys.begin(), keys.end()));
  Histogram run;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i + 1;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    run.bins.push_back({keys[i], static_cast<std::uint64_t>(j - i)});
    i = j;
  }
  merge_into(h, run);
}

void merge_into(Histogram& h, const Histogram& other) {
  if (other.bins.empty()) return;
  if (h.bins.empty()) {
    h.bins = other.bins;
    return;
  }
  std::vector<Bin> out;
  out.reserve(h.bins.size() + other.bins.size());
  auto a = h.bins.begin();
  auto b = other.bins.begin();
  while (a != h.bins.end() || b != other.bins.end()) {
    if (b == other.bins.end() || (a != h.bins.end() && a->key < b->key)) {
      out.push_back(*a++);
    } else if (a == h.bins.end() || b->key < a->key) {
      out.push_back(*b++);
    } else {
      out.push_back({a->key, a->count + b->count});
      ++a;
      ++b;
    }
  }
  h.bins = std::move(out);
}

void merge_into(QuantityStats& s, const QuantityStats& other) {
  s.count += other.count;
  s.min = std::min(s.min, other.min);
  s.max = std::max(s.max, other.max);
  merge_into(s.hist, other.hist);
}

std::optional<double> percentile(const QuantityStats& s, int per_mille) {
  assert(per_mille >= 0 && per_mille <= 1000);
  if (s.count == 0) return std::nullopt;
  if (per_mille <= 0) return s.min;
  if (per_mille >= 1000) return s.max;
  const std::uint64_t q = static_cast<std::uint64_t>(per_mille);
  // ⌈q·n/1000⌉ without overflow for n up to 2^64/1000 (the trial limit is 10^9).
  const std::uint64_t rank = std::max<std::uint64_t>(1, (q * s.count + 999) / 1000);
  std::uint64_t cumulative = 0;
  for (const Bin& b : s.hist.bins) {
    cumulative += b.count;
    if (cumulative >= rank) return std::clamp(bin_centre(b.key), s.min, s.max);
  }
  return s.max;  // unreachable when the counts add up to count
}

}  // namespace crashfit::uncertainty

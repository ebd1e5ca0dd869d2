#pragma once
// Counter-based random numbers for the Monte Carlo (CONVENTIONS.md, Reproducibility): every trial
// has its own generator, a pure function of (scenario seed, EDR index, trial index, stream), so a
// trial's numbers do not depend on which thread ran it, on how many threads there were, or on
// which shard it belonged to.
//
// The generator is SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014; the reference code is Vigna's splitmix64.c): a Weyl sequence
// x += 0x9E3779B97F4A7C15 passed through a 64-bit finaliser. Its output passes BigCrush. The
// starting state of a stream is the same finaliser chained over the seed, the EDR index, the trial
// index and the stream number, so distinct tuples give unrelated streams.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace crashfit::uncertainty {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

// The SplitMix64 output function (Stafford's "Mix13" variant), a bijection of 64-bit words.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The starting state of one stream of one trial, chained in three steps so that a caller drawing
// many streams of one trial (the Monte Carlo) computes the common part once:
// stream_key(s, e, t, n) = stream_key_of(trial_key(edr_key(s, e), t), n).
constexpr std::uint64_t edr_key(std::uint64_t seed, std::uint64_t edr_index) {
  return mix64(mix64(seed + kGoldenGamma) ^ (edr_index + 0x632BE59BD9B4E019ull));
}
constexpr std::uint64_t trial_key(std::uint64_t edr_key_value, std::uint64_t trial) {
  return mix64(edr_key_value ^ (trial + 0x8CB92BA72F3D8DD7ull));
}
constexpr std::uint64_t stream_key_of(std::uint64_t trial_key_value, std::uint64_t stream) {
  return mix64(trial_key_value ^ (stream + 0xD1B54A32D192ED03ull));
}
constexpr std::uint64_t stream_key(std::uint64_t seed, std::uint64_t edr_index, std::uint64_t trial,
                                   std::uint64_t stream) {
  return stream_key_of(trial_key(edr_key(seed, edr_index), trial), stream);
}

// One stream: SplitMix64 from its key. Plain data, no allocation.
class Stream {
 public:
  constexpr explicit Stream(std::uint64_t key) : state_(key) {}
  constexpr std::uint64_t next() {
    state_ += kGoldenGamma;
    return mix64(state_);
  }
  // Uniform on [0, 1): the top 53 bits, exactly representable.
  constexpr double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform on (0, 1]: for logarithms.
  constexpr double uniform01_open_low() { return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

// Uniform on [lo, hi] (hi itself has probability zero); lo == hi gives lo exactly.
inline double sample_uniform(Stream& g, double lo, double hi) { return lo + (hi - lo) * g.uniform01(); }

// Triangular on [lo, hi] with its mode at c (lo <= c <= hi), by the inverse CDF: with F(c) =
// (c − lo)/(hi − lo), x = lo + √(u·(hi − lo)·(c − lo)) below it, hi − √((1 − u)·(hi − lo)·(hi − c))
// above. A zero width gives lo exactly.
inline double sample_triangular(Stream& g, double lo, double c, double hi) {
  const double w = hi - lo;
  if (!(w > 0.0)) return lo;
  const double u = g.uniform01();
  const double fc = (c - lo) / w;
  if (u < fc) return lo + std::sqrt(u * w * (c - lo));
  return hi - std::sqrt((1.0 - u) * w * (hi - c));
}

// A standard normal by the Box–Muller transform (Box & Muller 1958), the cosine branch only, so
// each draw uses two uniforms.
inline double sample_standard_normal(Stream& g) {
  const double u1 = g.uniform01_open_low();
  const double u2 = g.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// A standard normal truncated to [−k, k] (k >= 1), by rejection of draws beyond ±k (accepted with
// probability >= 0.68 at k = 1).
inline double sample_truncated_standard_normal(Stream& g, double k) {
  for (;;) {
    const double z = sample_standard_normal(g);
    if (std::abs(z) <= k) return z;
  }
}

}  // namespace crashfit::uncertainty

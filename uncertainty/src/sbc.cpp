#include "uncertainty/sbc.h"

#include <cassert>
#include <cmath>

#include "geom/special_functions.h"

namespace crashfit::uncertainty {
namespace {

// e's first 64 fractional bits: separates the calibration's streams from the sampler's and the
// Monte Carlo's under the same seed.
constexpr std::uint64_t kSbcDomain = 0xB7E151628AED2A6Bull;

double fraction_inside(const std::vector<std::uint32_t>& ranks, std::size_t cut, std::size_t draws) {
  if (ranks.empty()) return 0.0;
  std::size_t inside = 0;
  for (std::uint32_t r : ranks) inside += (r >= cut && r <= draws - cut) ? 1 : 0;
  return static_cast<double>(inside) / static_cast<double>(ranks.size());
}

}  // namespace

std::uint64_t sbc_stream_key(std::uint64_t seed, std::uint64_t replication, std::uint64_t stream) {
  return stream_key(mix64(seed ^ kSbcDomain), replication, stream, 0);
}

void check_sbc_config(const SbcConfig& cfg) {
  assert(cfg.replications >= 1 && cfg.draws >= 1 && cfg.bins >= 2 && (cfg.draws + 1) % cfg.bins == 0);
  (void)cfg;
}

std::uint32_t sbc_rank(double truth, const double* draws, std::size_t count, std::size_t stride) {
  std::uint32_t r = 0;
  for (std::size_t l = 0; l < count; ++l) r += draws[l * stride] < truth ? 1 : 0;
  return r;
}

std::size_t coverage_cut(double level, std::size_t draws) {
  return static_cast<std::size_t>(std::lround(static_cast<double>(draws + 1) * (1.0 - level) / 2.0));
}

CoverageBand coverage_band(double level, std::size_t draws, std::uint64_t replications) {
  const std::size_t c = coverage_cut(level, draws);
  CoverageBand b;
  b.nominal = static_cast<double>(draws + 1 - 2 * c) / static_cast<double>(draws + 1);
  if (replications == 0) {  // nothing ran: no band
    b.hi = 1.0;
    return b;
  }
  // Φ⁻¹(0.995) = 2.5758: the normal approximation of the binomial's 99 % band.
  const double half = geom::normal_quantile(0.995) * std::sqrt(b.nominal * (1.0 - b.nominal) / static_cast<double>(replications));
  b.lo = b.nominal - half;
  b.hi = b.nominal + half;
  return b;
}

SbcParameter sbc_statistics(std::vector<std::uint32_t> ranks, std::size_t draws, std::size_t bins) {
  assert(bins >= 2 && (draws + 1) % bins == 0);
  SbcParameter p;
  p.ranks = std::move(ranks);
  p.histogram.assign(bins, 0);
  const std::size_t per_bin = (draws + 1) / bins;
  for (std::uint32_t r : p.ranks) {
    assert(r <= draws);
    ++p.histogram[r / per_bin];
  }
  const double N = static_cast<double>(p.ranks.size());
  const double expected = N / static_cast<double>(bins);
  for (std::uint64_t o : p.histogram) {
    const double dev = static_cast<double>(o) - expected;
    p.chi_square += dev * dev / expected;
  }
  p.p_value = p.ranks.empty() ? 0.0 : geom::chi_square_sf(p.chi_square, static_cast<double>(bins - 1));
  p.coverage_50 = fraction_inside(p.ranks, coverage_cut(0.5, draws), draws);
  p.coverage_90 = fraction_inside(p.ranks, coverage_cut(0.9, draws), draws);
  p.band_50 = coverage_band(0.5, draws, p.ranks.size());
  p.band_90 = coverage_band(0.9, draws, p.ranks.size());
  return p;
}

}  // namespace crashfit::uncertainty

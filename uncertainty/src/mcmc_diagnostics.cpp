#include "uncertainty/mcmc_diagnostics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <unsupported/Eigen/FFT>

#include "geom/special_functions.h"

namespace crashfit::uncertainty {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The split chains' series: 2M series of n values, each value the average over the G walkers of
// one step. An odd step count N drops the middle step, so both halves have n = ⌊N/2⌋ steps.
struct Series {
  std::size_t count = 0;  // 2M
  std::size_t n = 0;
  std::vector<double> y;  // y[s·n + t]
  double draws_var_plus = 0.0;  // var⁺ of the draws themselves over the same split (G·n per half)
};

Series split_series(std::span<const double> x, const ChainLayout& L) {
  assert(x.size() == L.size() && L.steps >= 4 && L.walkers >= 1 && L.chains >= 1);
  Series s;
  s.count = 2 * L.chains;
  s.n = L.steps / 2;
  s.y.resize(s.count * s.n);
  // Within-half variances and half means of the draws, for draws_var_plus.
  double w_draws = 0.0;
  std::vector<double> half_means(s.count);
  const double G = static_cast<double>(L.walkers);
  for (std::size_t c = 0; c < L.chains; ++c) {
    for (std::size_t h = 0; h < 2; ++h) {
      const std::size_t first = h == 0 ? 0 : L.steps - s.n;
      const std::size_t sidx = 2 * c + h;
      const double* base = x.data() + (c * L.steps + first) * L.walkers;
      double sum = 0.0;
      for (std::size_t t = 0; t < s.n; ++t) {
        double a = 0.0;
        for (std::size_t w = 0; w < L.walkers; ++w) a += base[t * L.walkers + w];
        s.y[sidx * s.n + t] = a / G;
        sum += a;
      }
      const double m = sum / (G * s.n);
      double ss = 0.0;
      for (std::size_t i = 0; i < s.n * L.walkers; ++i) ss += (base[i] - m) * (base[i] - m);
      half_means[sidx] = m;
      w_draws += ss / (G * s.n - 1.0);
    }
  }
  w_draws /= s.count;
  const double gm = std::accumulate(half_means.begin(), half_means.end(), 0.0) / s.count;
  double b = 0.0;
  for (double m : half_means) b += (m - gm) * (m - gm);
  b /= (s.count - 1.0);
  const double m_draws = G * s.n;
  s.draws_var_plus = (m_draws - 1.0) / m_draws * w_draws + b;
  return s;
}

struct Moments {
  std::vector<double> mean;  // per series
  std::vector<double> var;   // unbiased, per series
  double W = 0.0;            // mean within-series variance
  double B_over_n = 0.0;     // variance of the series means
  double var_plus = 0.0;
};

Moments moments(const Series& s) {
  Moments m;
  m.mean.resize(s.count);
  m.var.resize(s.count);
  for (std::size_t i = 0; i < s.count; ++i) {
    const double* y = s.y.data() + i * s.n;
    const double mu = std::accumulate(y, y + s.n, 0.0) / s.n;
    double ss = 0.0;
    for (std::size_t t = 0; t < s.n; ++t) ss += (y[t] - mu) * (y[t] - mu);
    m.mean[i] = mu;
    m.var[i] = ss / (s.n - 1.0);
  }
  m.W = std::accumulate(m.var.begin(), m.var.end(), 0.0) / s.count;
  const double gm = std::accumulate(m.mean.begin(), m.mean.end(), 0.0) / s.count;
  for (double mu : m.mean) m.B_over_n += (mu - gm) * (mu - gm);
  m.B_over_n /= (s.count - 1.0);
  const double n = static_cast<double>(s.n);
  m.var_plus = (n - 1.0) / n * m.W + m.B_over_n;
  return m;
}

double rhat_of(const Series& s) {
  const Moments m = moments(s);
  if (!(m.W > 0.0)) return kNaN;
  return std::sqrt(m.var_plus / m.W);
}

// The biased autocovariance γ̂_t = (1/n) Σ_{i<n−t} (y_i − ȳ)(y_{i+t} − ȳ) of every series, for
// t = 0..n−1, by FFT with zero padding to a power of two >= 2n (no circular wrap-around).
std::vector<double> autocovariances(const Series& s, const Moments& m) {
  std::size_t nfft = 1;
  while (nfft < 2 * s.n) nfft *= 2;
  Eigen::FFT<double> fft;
  std::vector<double> acov(s.count * s.n);
  std::vector<std::complex<double>> buf(nfft), spec(nfft);
  for (std::size_t i = 0; i < s.count; ++i) {
    for (std::size_t t = 0; t < nfft; ++t) buf[t] = t < s.n ? s.y[i * s.n + t] - m.mean[i] : 0.0;
    fft.fwd(spec.data(), buf.data(), static_cast<Eigen::Index>(nfft));
    for (auto& z : spec) z = std::norm(z);
    fft.inv(buf.data(), spec.data(), static_cast<Eigen::Index>(nfft));  // Eigen's inverse divides by nfft
    for (std::size_t t = 0; t < s.n; ++t) acov[i * s.n + t] = buf[t].real() / s.n;
  }
  return acov;
}

// ESS and τ of a series (Vehtari et al. 2021, eq. 10 and §3.2): ρ̂_t = 1 − (W − mean_m γ̂_{m,t})/var⁺,
// the pair sums P_k = ρ̂_{2k} + ρ̂_{2k+1} up to the first negative one (Geyer's initial positive
// sequence), made non-increasing (initial monotone sequence), τ̂ = −1 + 2 Σ P_k. The series' ESS
// is M·n/τ̂; the draws' ESS scales it by σ̂²_draws/var⁺_series (see the header).
Ess ess_of(const Series& s) {
  const Moments m = moments(s);
  if (!(m.W > 0.0) || !(m.var_plus > 0.0)) return {kNaN, kNaN};
  const std::vector<double> acov = autocovariances(s, m);
  // ρ̂_0 = 1 by definition (the formula gives 1 − W/(n·var⁺) there, from γ̂'s divisor n).
  auto rho = [&](std::size_t t) {
    if (t == 0) return 1.0;
    double g = 0.0;
    for (std::size_t i = 0; i < s.count; ++i) g += acov[i * s.n + t];
    return 1.0 - (m.W - g / s.count) / m.var_plus;
  };
  double sum = 0.0;
  double prev = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; 2 * k + 1 < s.n; ++k) {
    double p = rho(2 * k) + rho(2 * k + 1);
    if (p < 0.0) break;
    p = std::min(p, prev);
    prev = p;
    sum += p;
  }
  const double total = static_cast<double>(s.count * s.n);
  const double tau = std::max(-1.0 + 2.0 * sum, 1.0 / std::log10(total));
  const double ess_series = total / tau;
  return {ess_series * s.draws_var_plus / m.var_plus, tau};
}

std::vector<double> indicator_below(std::span<const double> x, double q) {
  std::vector<double> I(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) I[i] = x[i] <= q ? 1.0 : 0.0;
  return I;
}

std::vector<double> sorted_copy(std::span<const double> x) {
  std::vector<double> s(x.begin(), x.end());
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

std::vector<double> rank_normalise(std::span<const double> x) {
  const std::size_t S = x.size();
  std::vector<std::size_t> order(S);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> z(S);
  for (std::size_t i = 0; i < S;) {
    std::size_t j = i + 1;
    while (j < S && x[order[j]] == x[order[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + 1 + j);  // the average of ranks i+1 .. j
    const double v = geom::normal_quantile((r - 0.375) / (static_cast<double>(S) + 0.25));
    for (std::size_t k = i; k < j; ++k) z[order[k]] = v;
    i = j;
  }
  return z;
}

double split_rhat(std::span<const double> x, const ChainLayout& layout) { return rhat_of(split_series(x, layout)); }

Ess effective_sample_size(std::span<const double> x, const ChainLayout& layout) {
  return ess_of(split_series(x, layout));
}

double quantile_sorted(std::span<const double> sorted, double p) {
  assert(!sorted.empty() && p >= 0.0 && p <= 1.0);
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

double mcse_quantile(std::span<const double> x, std::span<const double> sorted, const ChainLayout& layout,
                     double p) {
  const double ess = effective_sample_size(indicator_below(x, quantile_sorted(sorted, p)), layout).ess;
  if (!std::isfinite(ess)) return kNaN;
  const double a = ess * p + 1.0, b = ess * (1.0 - p) + 1.0;
  const double S = static_cast<double>(sorted.size());
  auto at = [&](double u) {
    const double k = std::clamp(std::ceil(geom::beta_quantile(u, a, b) * S), 1.0, S);
    return sorted[static_cast<std::size_t>(k) - 1];
  };
  // Φ(−1) and Φ(1).
  return 0.5 * (at(0.8413447460685429) - at(0.15865525393145707));
}

Summary summarise(std::span<const double> x, const ChainLayout& layout) {
  assert(x.size() == layout.size());
  Summary r;
  r.draws = x.size();
  const double S = static_cast<double>(x.size());
  r.mean = std::accumulate(x.begin(), x.end(), 0.0) / S;
  double ss = 0.0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  r.sd = std::sqrt(ss / (S - 1.0));
  const std::vector<double> sorted = sorted_copy(x);
  for (std::size_t i = 0; i < kSummaryProbabilities.size(); ++i) {
    r.quantiles[i] = quantile_sorted(sorted, kSummaryProbabilities[i]);
    r.mcse_quantiles[i] = mcse_quantile(x, sorted, layout, kSummaryProbabilities[i]);
  }
  const Ess mean_ess = effective_sample_size(x, layout);
  r.ess_mean = mean_ess.ess;
  r.mcse_mean = r.sd / std::sqrt(r.ess_mean);

  const Series bulk = split_series(rank_normalise(x), layout);
  r.rhat_bulk = rhat_of(bulk);
  const Ess bulk_ess = ess_of(bulk);
  r.ess_bulk = bulk_ess.ess;
  r.tau = bulk_ess.tau;

  const double median = quantile_sorted(sorted, 0.5);
  std::vector<double> folded(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) folded[i] = std::abs(x[i] - median);
  r.rhat_folded = rhat_of(split_series(rank_normalise(folded), layout));
  r.rhat = std::isnan(r.rhat_bulk) || std::isnan(r.rhat_folded) ? kNaN : std::max(r.rhat_bulk, r.rhat_folded);

  const double e05 = effective_sample_size(indicator_below(x, quantile_sorted(sorted, 0.05)), layout).ess;
  const double e95 = effective_sample_size(indicator_below(x, quantile_sorted(sorted, 0.95)), layout).ess;
  r.ess_tail = std::isnan(e05) || std::isnan(e95) ? kNaN : std::min(e05, e95);
  return r;
}

Probability estimate_probability(std::span<const double> indicator, const ChainLayout& layout) {
  Probability r;
  r.draws = indicator.size();
  r.p = std::accumulate(indicator.begin(), indicator.end(), 0.0) / static_cast<double>(indicator.size());
  if (r.p == 0.0 || r.p == 1.0) {
    r.ess = r.mcse = kNaN;
    return r;
  }
  r.ess = effective_sample_size(indicator, layout).ess;
  r.mcse = std::sqrt(r.p * (1.0 - r.p) / r.ess);
  return r;
}

}  // namespace crashfit::uncertainty

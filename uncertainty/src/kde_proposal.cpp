#include "uncertainty/kde_proposal.h"

#include <algorithm>
#include <cmath>

namespace crashfit::uncertainty {
namespace {

// Cholesky–Banachiewicz of the symmetric d × d matrix whose lower triangle is in a (row-major), in
// place; the upper triangle is zeroed. False when it is not positive definite, judged by a pivot
// below 1e-12 of its diagonal element.
bool cholesky(double* a, std::size_t d) {
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      double s = a[i * d + j];
      for (std::size_t k = 0; k < j; ++k) s -= a[i * d + k] * a[j * d + k];
      if (i == j) {
        if (!(s > 1e-12 * a[i * d + i]) || !std::isfinite(s)) return false;
        a[i * d + i] = std::sqrt(s);
      } else {
        a[i * d + j] = s / a[j * d + j];
      }
    }
    for (std::size_t j = i + 1; j < d; ++j) a[i * d + j] = 0.0;
  }
  return true;
}

// u = L⁻¹ v (forward substitution); returns |u|².
double whiten(const double* chol, const double* v, std::size_t d, double* u) {
  double q = 0.0;
  for (std::size_t i = 0; i < d; ++i) {
    double s = v[i];
    for (std::size_t j = 0; j < i; ++j) s -= chol[i * d + j] * u[j];
    u[i] = s / chol[i * d + i];
    q += u[i] * u[i];
  }
  return q;
}

// The covariance factor of cluster c's kernels: h²Σ_c, with Σ_c the sample covariance of its n_c
// walkers (divisor n_c − 1) and h = s·n_c^(−1/(d+4)), Scott's factor times the scale s.
bool fit_cluster(KdeProposal& q, const double* x, std::size_t n, std::size_t d, std::size_t c, double s) {
  const std::size_t nc = q.size[c];
  if (nc <= d + 1) return false;
  double* mean = q.centre.data() + c * d;
  for (std::size_t i = 0; i < d; ++i) {
    double m = 0.0;
    for (std::size_t k = 0; k < n; ++k) if (q.cluster[k] == c) m += x[k * d + i];
    mean[i] = m / static_cast<double>(nc);
  }
  const double h2 = s * s * std::pow(static_cast<double>(nc), -2.0 / (static_cast<double>(d) + 4.0));
  double* a = q.chol.data() + c * d * d;
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        if (q.cluster[k] == c) s += (x[k * d + i] - mean[i]) * (x[k * d + j] - mean[j]);
      }
      a[i * d + j] = h2 * s / static_cast<double>(nc - 1);
    }
  }
  if (!cholesky(a, d)) return false;
  double ld = 0.0;
  for (std::size_t i = 0; i < d; ++i) ld += std::log(a[i * d + i]);
  q.log_det[c] = ld;
  return true;
}

}  // namespace

void resize(KdeProposal& q, std::size_t n, std::size_t d) {
  q.metric.assign(d * d, 0.0);
  q.chol.assign(KdeProposal::kMaxClusters * d * d, 0.0);
  q.log_det.assign(KdeProposal::kMaxClusters, 0.0);
  q.cluster.assign(n, 0);
  q.size.assign(KdeProposal::kMaxClusters, 0);
  q.centre.assign(KdeProposal::kMaxClusters * d, 0.0);
  q.white.assign(n * d, 0.0);
  q.label.assign(n, 0);
  q.scratch.assign(3 * d, 0.0);
  q.clusters = 0;
}

void fit_kde(KdeProposal& q, const double* x, std::size_t n, std::size_t d, double bandwidth) {
  std::fill(q.cluster.begin(), q.cluster.end(), 0);
  q.size[0] = n;
  q.clusters = fit_cluster(q, x, n, d, 0, bandwidth) ? 1 : 0;
  if (q.clusters == 0) return;
  std::copy_n(q.chol.begin(), d * d, q.metric.begin());
  double* z = q.white.data();  // n × d: the walkers in the metric's whitened coordinates
  double* v = q.scratch.data();
  double* centres = v + d;  // 2 × d
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < d; ++i) v[i] = x[k * d + i] - q.centre[i];
    whiten(q.metric.data(), v, d, z + k * d);
  }
  auto dist2 = [&](const double* p, const double* r) {
    double s = 0.0;
    for (std::size_t i = 0; i < d; ++i) s += (p[i] - r[i]) * (p[i] - r[i]);
    return s;
  };
  double best_ss = INFINITY;
  const std::size_t starts = std::min(n, KdeProposal::kMaxStartWalkers);
  for (std::size_t a = 0; a < starts; ++a) {
    for (std::size_t b = a + 1; b < starts; ++b) {
      std::copy_n(z + a * d, d, centres);
      std::copy_n(z + b * d, d, centres + d);
      std::size_t* label = q.label.data();
      double ss = 0.0;
      for (int iter = 0; iter < 100; ++iter) {
        bool changed = iter == 0;
        ss = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
          const double r0 = dist2(z + k * d, centres), r1 = dist2(z + k * d, centres + d);
          const std::size_t c = r1 < r0 ? 1 : 0;
          ss += std::min(r0, r1);
          changed = changed || c != label[k];
          label[k] = c;
        }
        if (!changed) break;
        std::size_t m[2] = {0, 0};
        std::fill(centres, centres + 2 * d, 0.0);
        for (std::size_t k = 0; k < n; ++k) {
          ++m[label[k]];
          for (std::size_t i = 0; i < d; ++i) centres[label[k] * d + i] += z[k * d + i];
        }
        if (m[0] == 0 || m[1] == 0) break;
        for (std::size_t c = 0; c < 2; ++c) {
          for (std::size_t i = 0; i < d; ++i) centres[c * d + i] /= static_cast<double>(m[c]);
        }
      }
      if (ss < best_ss) {
        best_ss = ss;
        std::copy_n(label, n, q.cluster.begin());
      }
    }
  }
  q.size[0] = q.size[1] = 0;
  for (std::size_t k = 0; k < n; ++k) ++q.size[q.cluster[k]];
  if (q.size[0] > 0 && q.size[1] > 0 && fit_cluster(q, x, n, d, 0, bandwidth) && fit_cluster(q, x, n, d, 1, bandwidth)) {
    q.clusters = 2;
    return;
  }
  std::fill(q.cluster.begin(), q.cluster.end(), 0);
  q.size[0] = n;
  q.size[1] = 0;
  q.clusters = fit_cluster(q, x, n, d, 0, bandwidth) ? 1 : 0;
}

void sample_kde(const KdeProposal& q, const double* x, std::size_t j, std::size_t d, Stream& g, double* n, double* y) {
  const double* L = q.chol.data() + q.cluster[j] * d * d;
  for (std::size_t i = 0; i < d; ++i) n[i] = sample_standard_normal(g);
  for (std::size_t i = 0; i < d; ++i) {
    double s = x[j * d + i];
    for (std::size_t l = 0; l <= i; ++l) s += L[i * d + l] * n[l];
    y[i] = s;
  }
}

double kde_log_density(const KdeProposal& q, const double* y, const double* x, std::size_t n, std::size_t d, double* u, double* v) {
  double top = -INFINITY;
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c = q.cluster[k];
    for (std::size_t i = 0; i < d; ++i) v[i] = y[i] - x[k * d + i];
    const double l = -0.5 * whiten(q.chol.data() + c * d * d, v, d, u) - q.log_det[c];
    // A running log-sum-exp: the sum is kept relative to the largest term so far.
    if (l > top) {
      sum = sum * std::exp(top - l) + 1.0;
      top = l;
    } else {
      sum += std::exp(l - top);
    }
  }
  return top + std::log(sum);
}


}  // namespace crashfit::uncertainty

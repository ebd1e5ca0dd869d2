#pragma once
// The proposal density q of the KDE move (ensemble_sampler.h, SamplerDef::kde_fraction): a
// Gaussian kernel density estimate of n walkers, one kernel on each walker, after emcee 3's
// moves.KDEMove (Foreman-Mackey et al., "emcee v3", JOSS 4(43):1864, 2019), with the kernels in
// one or two clusters of their own covariance (fit_kde). Plain data sized once (resize), so that a
// fit, a draw and a density allocate nothing.
#include <cstddef>
#include <vector>

#include "uncertainty/rng.h"

namespace crashfit::uncertainty {

struct KdeProposal {
  static constexpr std::size_t kMaxClusters = 2;
  static constexpr std::size_t kMaxStartWalkers = 32;  // 2-means starts from their 496 pairs
  std::size_t clusters = 0;           // 0: no fit (the move falls back to a stretch)
  std::vector<double> metric;         // d × d: the factor of the whole half's covariance
  std::vector<double> chol;           // clusters × d × d: each cluster's kernel factor, lower, row-major
  std::vector<double> log_det;        // clusters: log det of the kernel factor
  std::vector<std::size_t> cluster;   // n: the cluster of each walker
  std::vector<std::size_t> size;      // clusters: walkers in each
  std::vector<double> centre;         // clusters × d: each cluster's mean
  std::vector<double> white;          // n × d: the fit's whitened walkers
  std::vector<std::size_t> label;     // n: the fit's labels of one start
  std::vector<double> scratch;        // 3d: the fit's v and two centres
};

// Sizes q for n walkers in d dimensions.
void resize(KdeProposal& q, std::size_t n, std::size_t d);

// Fits q to the n walkers at x (n × d, row-major). First one cluster; then two, by 2-means (Lloyd's
// algorithm) in the metric of the walkers' whole covariance, started from every pair of walkers
// among the first kMaxStartWalkers (the walkers of a half are exchangeable), keeping the split of
// least within-cluster sum of squares (the first on a tie). The split is kept when both clusters
// have more than d + 1 walkers and a positive definite covariance, else one cluster; no cluster
// (clusters = 0) when even the whole covariance is not positive definite (n <= d + 1, or walkers in
// a subspace). Each cluster's kernels have its sample covariance (divisor n_c − 1) times h², with
// h = bandwidth·n_c^(−1/(d+4)): Scott's factor (Scott, "Multivariate Density Estimation", 1992,
// eq. 6.42; scipy's gaussian_kde default) times a scale (1: Scott's; SamplerDef::kde_bandwidth). Two clusters give each mode of a bimodal posterior kernels of its own
// shape, where one cluster's kernels would span the gap between the modes. (One start from the two
// walkers farthest apart found the IPTM posterior's two modes in 19 % of its halves, the best of all
// pairs in all of them: the spread of the parameters the evidence leaves open dominates one start.)
// Any q fitted to the other half keeps the target invariant: the fit sets only the move's efficiency.
void fit_kde(KdeProposal& q, const double* x, std::size_t n, std::size_t d, double bandwidth);

// Y ~ q, from the kernel of walker j: Y = x_j + L_c(j)·n with n standard normal (d draws from g
// into the scratch n).
void sample_kde(const KdeProposal& q, const double* x, std::size_t j, std::size_t d, Stream& g, double* n, double* y);

// log q(y) up to a constant that is the same for every point: log Σ_k N(y; x_k, h²Σ_c(k)) over
// the n kernels centred on the walkers x[0..n). u, v: d doubles of scratch each.
double kde_log_density(const KdeProposal& q, const double* y, const double* x, std::size_t n, std::size_t d, double* u,
                       double* v);

}  // namespace crashfit::uncertainty

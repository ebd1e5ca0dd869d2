#pragma once
// Convergence diagnostics and Monte Carlo errors of MCMC draws, after Vehtari, Gelman, Simpson,
// Carpenter & Bürkner, "Rank-normalization, folding, and localization: an improved R̂ for
// assessing convergence of MCMC", Bayesian Analysis 16(2):667-718 (2021):
//   - rank-normalised split-R̂, bulk and folded, and their maximum (§4.1-4.2);
//   - bulk ESS (on the rank-normalised draws) and tail ESS (the smaller ESS of the indicators
//     I(θ <= q_0.05) and I(θ <= q_0.95)), with the autocorrelations combined over chains and
//     Geyer's initial monotone sequence (§3.2, Geyer 1992);
//   - the mean's ESS on the draws themselves and its MCSE sd/√ESS; a quantile's MCSE from the ESS
//     of its indicator and the Beta distribution of the indicator's mean (§4.3).
//
// Chains of an ensemble sampler (docs/posterior-design.md). The walkers of one ensemble are not
// independent chains: a walker moves along the line through another walker of the ensemble. The
// whole ensemble is one Markov chain, so the "chain" of these diagnostics is an ensemble, and
// its scalar series is the ensemble's average at each step of whatever function of the draws a
// diagnostic needs (the rank-normalised value, the folded one, an indicator). R̂ compares the
// split halves of K independent ensembles; the autocorrelation time τ is that of the ensemble
// average, in steps; and ESS = σ̂²/Var(mean), with Var(mean) = var⁺(average)·τ/(number of
// averages), which is the G·M·n/τ of G walkers that are independent at one step (as they are at
// stationarity, where the ensemble's law is the product of the target's) and smaller when they
// are not. An ordinary chain is an ensemble of one walker, and then every formula is the paper's.
//
// The draws of one scalar are a flat array laid out chain-major, then step, then walker:
// x[(c·steps + t)·walkers + w].
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace crashfit::uncertainty {

struct ChainLayout {
  std::size_t chains = 0;   // M: independent chains (ensembles)
  std::size_t steps = 0;    // N: draws per chain and walker; at least 4
  std::size_t walkers = 1;  // G: walkers per ensemble (1 for an ordinary chain)
  std::size_t size() const { return chains * steps * walkers; }
};

// The probabilities of the summary's quantiles: 2.5, 5, 50, 95 and 97.5 %.
inline constexpr std::array<double, 5> kSummaryProbabilities{0.025, 0.05, 0.5, 0.95, 0.975};

// Rank normalisation (Vehtari et al. 2021, eq. 14): the rank r of each value among all S draws
// (ties get their average rank, from 1), mapped to z = Φ⁻¹((r − 3/8)/(S + 1/4)).
std::vector<double> rank_normalise(std::span<const double> x);

// The classic split-R̂ (Gelman et al., BDA3 §11.4) of x itself, without rank normalisation: each
// chain split into halves (an odd step count drops its middle step), the chains' series as above,
// R̂ = √(var⁺/W) with W the mean within-chain variance and var⁺ = (n−1)/n·W + B/n.
double split_rhat(std::span<const double> x, const ChainLayout& layout);

// The ESS of the mean of x itself (no rank normalisation) over the split chains, and the
// integrated autocorrelation time τ of its series, in steps. ESS is at most S·log10(S) (τ is
// floored at 1/log10 of the number of series values, as the paper does for antithetic chains).
struct Ess {
  double ess = 0.0;
  double tau = 0.0;
};
Ess effective_sample_size(std::span<const double> x, const ChainLayout& layout);

// The quantile of sorted draws by linear interpolation between order statistics (Hyndman & Fan
// 1996, type 7, R's default): h = (S − 1)·p, x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]).
double quantile_sorted(std::span<const double> sorted, double p);

// What the posterior's report gives of one scalar. NaN for every diagnostic of a constant scalar
// (it has no within-chain variance).
struct Summary {
  std::size_t draws = 0;
  double mean = 0.0;
  double sd = 0.0;                       // divisor S − 1
  std::array<double, 5> quantiles{};     // at kSummaryProbabilities
  double mcse_mean = 0.0;                // sd/√ess_mean
  std::array<double, 5> mcse_quantiles{};
  double rhat_bulk = 0.0;                // split-R̂ of the rank-normalised draws
  double rhat_folded = 0.0;              // of the rank-normalised |θ − median|
  double rhat = 0.0;                     // max(rhat_bulk, rhat_folded): require <= 1.01
  double ess_bulk = 0.0;
  double ess_tail = 0.0;
  double ess_mean = 0.0;                 // of the draws themselves: the mean's MCSE
  double tau = 0.0;                      // integrated autocorrelation time of the bulk, in steps
};
Summary summarise(std::span<const double> x, const ChainLayout& layout);

// The MCSE of the p-quantile (Vehtari et al. 2021, §4.3): with S_p the ESS of I(θ <= θ_p), the
// draws' order statistics at the Beta(S_p·p + 1, S_p·(1 − p) + 1) quantiles Φ(−1) and Φ(1) bound a
// ±1 standard error interval; the MCSE is half its width. `sorted` is x sorted.
double mcse_quantile(std::span<const double> x, std::span<const double> sorted, const ChainLayout& layout,
                     double p);

// The posterior probability of a statement from its indicator per draw (1 true, 0 false): the
// fraction p, and its MCSE √(p(1 − p)/ESS) with the indicator's ESS. When every draw agrees
// (p = 0 or 1) the ESS is undefined: ess and mcse are NaN, and the draws only say that the
// probability is within about 1/S of p.
struct Probability {
  double p = 0.0;
  double mcse = 0.0;
  double ess = 0.0;
  std::size_t draws = 0;
};
Probability estimate_probability(std::span<const double> indicator, const ChainLayout& layout);

}  // namespace crashfit::uncertainty

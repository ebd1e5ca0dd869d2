#pragma once
// Special functions for the posterior's diagnostics and calibration tests and the fit's χ² limit: the standard normal's
// CDF and quantile (rank normalisation, Vehtari et al. 2021), the regularised incomplete gamma
// function (the χ² test of simulation-based calibration, Talts et al. 2018) and the regularised
// incomplete beta function with its inverse (the Monte Carlo standard error of a quantile,
// Vehtari et al. 2021, §4.3). Each is accurate to about 1e-14 relative (tests/geom_special_functions_test.cpp).
// Out-of-domain arguments are internal errors (assert), not user input.

namespace crashfit::geom {

// Φ(x) = ½·erfc(−x/√2), accurate in both tails.
double normal_cdf(double x);

// Φ⁻¹(p) for 0 < p < 1: Abramowitz & Stegun 26.2.23 (|error| < 4.5e-4) as the start, then three
// Halley steps on Φ(x) − p (cubic convergence, so the start's error 4.5e-4 becomes ~1e-16).
double normal_quantile(double p);

// P(a, x) = γ(a, x)/Γ(a) and Q(a, x) = 1 − P(a, x), for a > 0 and x >= 0: the power series of
// γ for x < a + 1 and the continued fraction of Γ(a, x) (modified Lentz) otherwise, each used where
// it converges fast and without cancellation (Abramowitz & Stegun 6.5.29 and 6.5.31).
double regularized_gamma_p(double a, double x);
double regularized_gamma_q(double a, double x);

// The upper tail of the χ² distribution with k degrees of freedom: Pr(X >= x) = Q(k/2, x/2).
double chi_square_sf(double x, double k);

// The (1 − p) quantile of the χ² distribution with k degrees of freedom (k >= 1): the x with
// Q(k/2, x/2) = p (Abramowitz & Stegun 26.4.19), by bisection on a bracket grown until it holds p.
double chi_square_quantile(int k, double p);

// I_x(a, b) for a, b > 0 and 0 <= x <= 1: the continued fraction of Abramowitz & Stegun 26.5.8
// (modified Lentz), on I_x(a, b) itself when x < (a + 1)/(a + b + 2) and on 1 − I_{1−x}(b, a)
// otherwise, where it converges fast.
double regularized_beta(double x, double a, double b);

// The x with I_x(a, b) = p, for 0 <= p <= 1: bisection on [0, 1] to the resolution of a double
// (I_x is increasing in x).
double beta_quantile(double p, double a, double b);

}  // namespace crashfit::geom

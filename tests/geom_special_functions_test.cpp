// The special functions (geom/special_functions.h) against exact identities and against
// values computed at 30 digits with mpmath 1.3 (gammainc, betainc, erfinv), and the χ² table's
// critical values (19 degrees of freedom: 30.1435 at 5 %, 36.1909 at 1 %).
#include "geom/special_functions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crashfit::geom {
namespace geom_special_functions_test {

// Relative error, for values that span many decades.
double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

TEST(SpecialFunctions, NormalQuantileInvertsTheCdf) {
  // mpmath: √2·erfinv(2p − 1).
  EXPECT_LT(rel(normal_quantile(0.975), 1.95996398454005423552), 1e-14);        // measured ~1e-16
  EXPECT_LT(rel(normal_quantile(0.3), -0.52440051270804078404), 1e-14);
  EXPECT_LT(rel(normal_quantile(1e-10), -6.36134090240405620470), 1e-14);
  EXPECT_LT(rel(normal_quantile(1e-300), -37.047096299361199237), 1e-13);       // the far tail
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-16);  // measured 1.9e-18
  // p and 1 − p both exact in binary, so the symmetry is a test of the function alone.
  for (double p : {0x1p-40, 0x1p-17, 0.01, 0.2, 0.5, 0.7, 0.99, 1 - 0x1p-30}) {
    EXPECT_NEAR(normal_quantile(p), -normal_quantile(1.0 - p), 1e-9 * (1 + std::abs(normal_quantile(p))));
    EXPECT_LT(rel(normal_cdf(normal_quantile(p)), p), 1e-13) << p;
  }
}

TEST(SpecialFunctions, IncompleteGammaMeetsItsClosedForms) {
  // P(1, x) = 1 − e^{−x}; Q(½, x) = erfc(√x); Q(n, x) = e^{−x} Σ_{k<n} x^k/k! (Poisson tail).
  for (double x : {1e-8, 0.3, 1.0, 2.5, 10.0, 40.0}) {
    EXPECT_LT(rel(regularized_gamma_p(1.0, x), -std::expm1(-x)), 1e-14) << x;
    EXPECT_LT(rel(regularized_gamma_q(0.5, x), std::erfc(std::sqrt(x))), 1e-13) << x;
    double term = std::exp(-x), poisson = 0.0;
    for (int k = 0; k < 7; ++k) {
      poisson += term;
      term *= x / (k + 1);
    }
    EXPECT_LT(rel(regularized_gamma_q(7.0, x), poisson), 1e-13) << x;
    EXPECT_NEAR(regularized_gamma_p(3.3, x) + regularized_gamma_q(3.3, x), 1.0, 1e-15);
  }
  // mpmath, on both sides of x = a + 1 where the method switches, and for large a.
  EXPECT_LT(rel(regularized_gamma_p(100.0, 100.0), 0.51329879827914866486), 1e-12);
  EXPECT_LT(rel(regularized_gamma_q(3.7, 0.4), 0.99840226684424060048), 1e-14);
  EXPECT_LT(rel(regularized_gamma_q(0.1, 5.0), 1.4393896584673399492e-4), 1e-12);
  EXPECT_LT(rel(regularized_gamma_p(1000.0, 950.0), 0.055054686230738034495), 1e-11);
  EXPECT_LT(rel(regularized_gamma_p(0.5, 1e-3), 0.035670591729679885417), 1e-14);
}

TEST(SpecialFunctions, ChiSquareTailMatchesTheTable) {
  // mpmath at the table's rounded critical values: 0.04999997 and 0.00999999753.
  EXPECT_NEAR(chi_square_sf(30.14353, 19.0), 0.0499999655293772, 1e-13);
  EXPECT_NEAR(chi_square_sf(36.19087, 19.0), 0.0099999975292449, 1e-13);
  // 2 dof: the exponential, sf = e^{−x/2}.
  EXPECT_LT(rel(chi_square_sf(13.8, 2.0), std::exp(-6.9)), 1e-14);
  EXPECT_EQ(chi_square_sf(0.0, 19.0), 1.0);
}

TEST(SpecialFunctions, IncompleteBetaMeetsItsClosedForms) {
  for (double x : {1e-6, 0.05, 0.3, 0.5, 0.77, 0.999}) {
    EXPECT_LT(rel(regularized_beta(x, 1.0, 1.0), x), 1e-14) << x;
    EXPECT_LT(rel(regularized_beta(x, 3.5, 1.0), std::pow(x, 3.5)), 1e-13) << x;
    EXPECT_LT(rel(regularized_beta(x, 1.0, 4.0), -std::expm1(4.0 * std::log1p(-x))), 1e-13) << x;
    EXPECT_NEAR(regularized_beta(x, 2.2, 5.1), 1.0 - regularized_beta(1.0 - x, 5.1, 2.2), 1e-15);
  }
  EXPECT_NEAR(regularized_beta(0.5, 7.3, 7.3), 0.5, 1e-15);
  // The binomial tail: I_p(k, n − k + 1) = Pr(Binomial(n, p) >= k); n = 20, p = 0.3, k = 9.
  double tail = 0.0;
  for (int j = 9; j <= 20; ++j) {
    tail += std::exp(std::lgamma(21.0) - std::lgamma(j + 1.0) - std::lgamma(21.0 - j) + j * std::log(0.3) +
                     (20 - j) * std::log(0.7));
  }
  EXPECT_LT(rel(regularized_beta(0.3, 9.0, 12.0), tail), 1e-13);
  // mpmath.
  EXPECT_LT(rel(regularized_beta(0.3, 2.5, 7.25), 0.66048227358190722180), 1e-13);
  EXPECT_LT(rel(regularized_beta(0.9, 50.0, 3.0), 0.096633285137252208871), 1e-12);
  EXPECT_LT(rel(regularized_beta(0.001, 0.5, 0.5), 0.020135041633377491182), 1e-13);
}

TEST(SpecialFunctions, BetaQuantileInvertsTheIncompleteBeta) {
  // The quantile that the MCSE of a 2.5 % quantile at ESS 4000 needs (mpmath: 0.022761872934498).
  EXPECT_LT(rel(beta_quantile(0.1586553, 101.0, 3901.0), 0.0227618729344984311), 1e-12);
  for (double p : {0.001, 0.1586553, 0.5, 0.8413447, 0.999}) {
    EXPECT_NEAR(regularized_beta(beta_quantile(p, 3.0, 8.5), 3.0, 8.5), p, 1e-14) << p;
  }
  EXPECT_NEAR(beta_quantile(0.37, 1.0, 1.0), 0.37, 1e-15);
  EXPECT_EQ(beta_quantile(0.0, 2.0, 2.0), 0.0);
  EXPECT_EQ(beta_quantile(1.0, 2.0, 2.0), 1.0);
}

// The χ² quantiles against their printed values (Abramowitz & Stegun, Table 26.8) and the closed
// form of two degrees of freedom, Q = exp(−x/2), x = −2 ln p.
TEST(SpecialFunctions, ChiSquareQuantiles) {
  EXPECT_NEAR(chi_square_quantile(1, 1e-3), 10.828, 5e-4);
  EXPECT_NEAR(chi_square_quantile(4, 1e-3), 18.467, 5e-4);
  EXPECT_NEAR(chi_square_quantile(10, 1e-3), 29.588, 5e-4);
  EXPECT_NEAR(chi_square_quantile(30, 0.05), 43.773, 5e-4);
  EXPECT_NEAR(chi_square_quantile(2, 0.05), -2.0 * std::log(0.05), 1e-9);
}

}  // namespace geom_special_functions_test
}  // namespace crashfit::geom

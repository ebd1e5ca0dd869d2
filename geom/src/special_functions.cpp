#include "geom/special_functions.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace crashfit::geom {
namespace {

constexpr double kEps = 1e-16;     // relative step at which a series or continued fraction stops
constexpr double kTiny = 1e-300;   // Lentz's guard against a zero denominator
constexpr int kMaxIterations = 100000;  // far beyond what a >= 1e6 needs (O(√a) terms)

// The continued fraction b0 + a1/(b1 + a2/(b2 + ...)) by the modified Lentz method (Thompson &
// Barnett 1986), with the partial numerator and denominator n -> (a_n, b_n) given by `terms`.
template <class Terms>
double lentz(double b0, Terms terms) {
  double f = b0 == 0.0 ? kTiny : b0;
  double c = f;
  double d = 0.0;
  for (int n = 1; n < kMaxIterations; ++n) {
    const auto [an, bn] = terms(n);
    d = bn + an * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = bn + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return f;
}

// e^{−x}·x^a/Γ(a), the common factor of the series and the continued fraction.
double gamma_prefactor(double a, double x) { return std::exp(a * std::log(x) - x - std::lgamma(a)); }

// P(a, x) by its series (A&S 6.5.29): γ(a, x) = e^{−x} x^a Σ_n x^n / (a (a+1) ... (a+n)).
double gamma_p_series(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * gamma_prefactor(a, x);
}

// Q(a, x) by the continued fraction of Γ(a, x) (A&S 6.5.31 in its even form):
// Γ(a, x) = e^{−x} x^a / (x + 1 − a − 1·(1 − a)/(x + 3 − a − 2·(2 − a)/(x + 5 − a − ...))).
double gamma_q_fraction(double a, double x) {
  const double f = lentz(x + 1.0 - a, [&](int n) {
    return std::pair<double, double>{-n * (n - a), x + 2.0 * n + 1.0 - a};
  });
  return gamma_prefactor(a, x) / f;
}

// I_x(a, b) by A&S 26.5.8: x^a (1−x)^b / (a B(a, b)) / (1 + d1/(1 + d2/(1 + ...))), with
// d_{2m+1} = −(a+m)(a+b+m) x / ((a+2m)(a+2m+1)) and d_{2m} = m(b−m) x / ((a+2m−1)(a+2m)).
double beta_fraction(double x, double a, double b) {
  const double f = lentz(1.0, [&](int n) {
    const int m = n / 2;
    const double d = (n % 2 == 1) ? -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))
                                  : m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    return std::pair<double, double>{d, 1.0};
  });
  const double log_front =
      a * std::log(x) + b * std::log1p(-x) - (std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
  return std::exp(log_front) / (a * f);
}

}  // namespace

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double normal_quantile(double p) {
  assert(p > 0.0 && p < 1.0);
  // A&S 26.2.23 for the lower tail q = min(p, 1 − p), then the sign.
  const double q = p < 0.5 ? p : 1.0 - p;
  const double t = std::sqrt(-2.0 * std::log(q));
  double x = t - (2.515517 + t * (0.802853 + t * 0.010328)) / (1.0 + t * (1.432788 + t * (0.189269 + t * 0.001308)));
  if (p < 0.5) x = -x;
  // Halley on f(x) = Φ(x) − p, with f' = φ(x) and f''/f' = −x: x ← x − u/(1 + x·u/2), u = f/φ.
  // Φ(x) − p is formed in the tail that x lies in, so a tail p keeps its relative precision.
  for (int i = 0; i < 3; ++i) {
    const double f = x < 0.0 ? normal_cdf(x) - p : (1.0 - p) - normal_cdf(-x);
    const double phi = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    if (phi == 0.0) break;
    const double u = f / phi;
    x -= u / (1.0 + 0.5 * x * u);
  }
  return x;
}

double regularized_gamma_p(double a, double x) {
  assert(a > 0.0 && x >= 0.0);
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? gamma_p_series(a, x) : 1.0 - gamma_q_fraction(a, x);
}

double regularized_gamma_q(double a, double x) {
  assert(a > 0.0 && x >= 0.0);
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

double chi_square_sf(double x, double k) {
  assert(k > 0.0);
  if (!(x > 0.0)) return 1.0;
  return regularized_gamma_q(0.5 * k, 0.5 * x);
}

double chi_square_quantile(int k, double p) {
  assert(k >= 1 && p > 0.0 && p < 1.0);
  // Q(k/2, x/2) falls from 1 at x = 0 to 0; bisect on a bracket grown until it holds p.
  double lo = 0.0, hi = std::max(1.0, 2.0 * k);
  while (regularized_gamma_q(0.5 * k, 0.5 * hi) > p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (regularized_gamma_q(0.5 * k, 0.5 * mid) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double regularized_beta(double x, double a, double b) {
  assert(a > 0.0 && b > 0.0 && x >= 0.0 && x <= 1.0);
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  return x < (a + 1.0) / (a + b + 2.0) ? beta_fraction(x, a, b) : 1.0 - beta_fraction(1.0 - x, b, a);
}

double beta_quantile(double p, double a, double b) {
  assert(p >= 0.0 && p <= 1.0);
  if (p == 0.0) return 0.0;
  if (p == 1.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (regularized_beta(mid, a, b) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace crashfit::geom

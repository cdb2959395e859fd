#include "skidpad/estimation/chi_square.hpp"

#include <cmath>

namespace skidpad {

double chi_square_cdf(double x, int k) {
  if (!(x > 0.0)) return 0.0;
  // Regularised lower incomplete gamma P(a, z), a = k / 2, z = x / 2: its power series
  // z^a e^-z / Gamma(a + 1) * sum_n z^n / ((a + 1) ... (a + n)), for z < a + 1; else the
  // continued fraction of Q = 1 - P (Numerical Recipes' gcf, modified Lentz).
  const double a = 0.5 * k, z = 0.5 * x;
  const double log_prefix = a * std::log(z) - z - std::lgamma(a);
  if (z < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > 1e-17 * std::abs(sum); ++n) {
      term *= z / (a + n);
      sum += term;
    }
    return sum * std::exp(log_prefix);
  }
  constexpr double tiny = 1e-300;
  double b = z + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 1000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(log_prefix) * h;
}

double chi_square_quantile(double p, int k) {
  double lo = 0.0, hi = k + 10.0 * std::sqrt(2.0 * k) + 50.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, k) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace skidpad

#include "skidpad/control/twisting_implicit.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "skidpad/core/checks.hpp"

namespace skidpad {

double twisting_implicit(const TwistingGains& g, double s, double ds, double h) {
  require_positive("twisting_implicit: h", h);
  if (!(g.lambda_m > 0.0 && g.lambda_M > g.lambda_m && std::isfinite(g.lambda_M)))
    throw std::invalid_argument("twisting_implicit: 0 < lambda_m < lambda_M (finite) violated: "
                                "lambda_m = " + number_text(g.lambda_m) + ", lambda_M = " +
                                number_text(g.lambda_M));
  const double k1 = 0.5 * (g.lambda_M + g.lambda_m);  // gain on Sgn(s+) [m/s^3]
  const double k2 = 0.5 * (g.lambda_M - g.lambda_m);  // gain on Sgn(ds+) [m/s^3]

  // s+ and ds+ increase with w and vanish at w = -(s + h ds) / h^2 and w = -ds / h, so the
  // inclusion reads 0 in G(w) = w + k1 Sgn(w - w_s) + k2 Sgn(w - w_ds): a line with two
  // upward jumps, strictly increasing, one root.
  struct Jump {
    double at;    // w where the jump sits [m/s^3]
    double size;  // half its height [m/s^3]
  };
  Jump lo{-(s + h * ds) / (h * h), k1};  // s+ = 0
  Jump hi{-ds / h, k2};                  // ds+ = 0
  if (hi.at < lo.at) std::swap(lo, hi);

  // The pieces of G left to right; the root is on the first that reaches 0.
  if (k1 + k2 < lo.at) return k1 + k2;                      // G = w - k1 - k2
  if (lo.at + lo.size - hi.size >= 0.0) return lo.at;       // jump at lo covers 0
  if (hi.size - lo.size < hi.at) return hi.size - lo.size;  // G = w + lo.size - hi.size
  if (hi.at + k1 + k2 >= 0.0) return hi.at;                 // jump at hi covers 0
  return -(k1 + k2);                                        // G = w + k1 + k2
}

}  // namespace skidpad

#include "skidpad/control/smc1.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "skidpad/control/gain_error.hpp"

namespace skidpad {

void Smc1Gains::validate(std::string_view key, double te, double K) const {
  auto fail = [&](std::string_view field, std::string_view what) { fail_gain(key, field, what); };
  require_sigma_decay(key, c);
  std::ostringstream os;
  if (!(std::isfinite(k) && k > K)) {
    os << "k > K violated: the gain must dominate the perturbation |g| <= K (k = " << k
       << ", K = " << K << ")";
    fail("k", os.str());
  }
  if (!(std::isfinite(phi) && phi > 0.0)) {
    os << "phi > 0 violated (phi = " << phi << ")";
    fail("phi", os.str());
  }
  if (!(te * k < 2.0 * phi)) {
    os << "te k / phi < 2 violated: the sampled loop inside the layer is unstable and chatters"
       << " (te = " << te << ", k = " << k << ", phi = " << phi << ", te k / phi = " << te * k / phi
       << ")";
    fail("phi", os.str());
  }
}

double smc1(const Smc1Gains& g, double s, double ds) {
  const double sigma = ds + g.c * s;
  return -g.k * std::clamp(sigma / g.phi, -1.0, 1.0);
}

}  // namespace skidpad

#include "skidpad/control/super_twisting.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "skidpad/control/gain_error.hpp"

namespace skidpad {

void SuperTwistingGains::validate(std::string_view key) const {
  auto fail = [&](std::string_view field, std::string_view what) { fail_gain(key, field, what); };
  require_sigma_decay(key, c);
  std::ostringstream os;
  if (!(std::isfinite(L) && L >= 0.0)) {
    os << "L >= 0 violated (L = " << L << ")";
    fail("L", os.str());
  }
  if (!(std::isfinite(k2) && k2 > L)) {
    os << "k2 > L violated: the integral term must outgrow the perturbation (k2 = " << k2
       << ", L = " << L << ")";
    fail("k2", os.str());
  }
  const double k1_min_sq = 4.0 * L * (k2 + L) / (k2 - L);
  if (!(std::isfinite(k1) && k1 > 0.0 && k1 * k1 >= k1_min_sq)) {
    os << "k1^2 >= 4 L (k2 + L) / (k2 - L) violated: Levant (1998) (k1 = " << k1
       << ", k1^2 = " << k1 * k1 << ", bound = " << k1_min_sq << ", k2 = " << k2 << ", L = " << L
       << ")";
    fail("k1", os.str());
  }
}

namespace {
const SuperTwistingGains& validated(const SuperTwistingGains& gains) {
  gains.validate("controller.super_twisting");
  return gains;
}
}  // namespace

SuperTwisting::SuperTwisting(const SuperTwistingGains& gains) : gains_(validated(gains)) {}

void SuperTwisting::reset(double v0) {
  v_ = v0;
  sigma_ = 0.0;
}

double SuperTwisting::step(double s, double ds, double te) {
  sigma_ = ds + gains_.c * s;
  const double sgn = (sigma_ > 0.0) - (sigma_ < 0.0);
  const double w = -gains_.k1 * std::sqrt(std::abs(sigma_)) * sgn + v_;
  v_ -= te * gains_.k2 * sgn;
  return w;
}

}  // namespace skidpad

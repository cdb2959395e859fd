#include "skidpad/control/slip_control.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "skidpad/control/gain_error.hpp"

namespace skidpad {

void SlipControlGains::validate(std::string_view key, double dt) const {
  auto fail = [&](std::string_view field, std::string_view what) { fail_gain(key, field, what); };
  std::ostringstream os;
  if (!(std::isfinite(slip_max) && slip_max > 0.0 && slip_max < 1.0)) {
    os << "0 < slip_max < 1 violated (slip_max = " << slip_max << ")";
    fail("slip_max", os.str());
  }
  if (!(std::isfinite(k) && k > 0.0)) {
    os << "k > 0 violated (k = " << k << ")";
    fail("k", os.str());
  }
  if (!(std::isfinite(v_min) && v_min > 0.0)) {
    os << "v_min > 0 violated (v_min = " << v_min << ")";
    fail("v_min", os.str());
  }
  if (!(std::isfinite(phi) && phi > 0.0 && dt * k < 2.0 * phi)) {
    os << "dt k / phi < 2 violated: the sampled boundary layer is unstable (dt = " << dt
       << ", k = " << k << ", phi = " << phi << ")";
    fail("phi", os.str());
  }
}

double SlipControlGains::band(double v_g, double resolved) const {
  return std::max(slip_max * std::max(std::abs(v_g), v_min), resolved);
}

SlipController::SlipController(const SlipControlGains& gains, double r, double I_w,
                               double omega_res)
    : gains_(gains), r_(r), I_w_(I_w), resolved_(r * omega_res) {}

Eigen::Vector2d SlipController::limit(const Eigen::Vector2d& tau, const Eigen::Vector2d& sigma,
                                      const Eigen::Vector2d& v_g, double dt) const {
  if (!started_) return tau;  // no slip rate yet
  Eigen::Vector2d out;
  for (int i = 0; i < 2; ++i) {
    const double band = gains_.band(v_g[i], resolved_);  // [m/s]
    const double rate = (sigma[i] - sigma_prev_[i]) / dt;  // measured dsigma/dt [m/s^2]
    auto torque = [&](double s) {  // tau_s of the header [N m]
      return tau_prev_[i] - I_w_ / r_ * (rate + gains_.k * std::clamp(s / gains_.phi, -1.0, 1.0));
    };
    const double upper = torque(sigma[i] - band), lower = torque(sigma[i] + band);
    out[i] = std::clamp(tau[i], std::min(lower, upper), upper);
  }
  return out;
}

void SlipController::record(const Eigen::Vector2d& applied, const Eigen::Vector2d& sigma) {
  tau_prev_ = applied;
  sigma_prev_ = sigma;
  started_ = true;
}

}  // namespace skidpad

#include "skidpad/estimation/wheel_observer.hpp"

#include <cmath>

namespace skidpad {

double speed_resolution(double step, double bandwidth) { return step * bandwidth; }

WheelObserver::WheelObserver(const WheelObserverParams& params, long long counts0, double omega0)
    : p_(params),
      theta_((static_cast<double>(counts0) + 0.5) * params.step),
      omega_(omega0) {
  const double z = std::exp(-p_.bandwidth * p_.period), T = p_.period;  // pole [-], [s]
  l1_ = 1.0 - z * z * z;
  l2_ = 1.5 * (1.0 - z) * (1.0 - z) * (1.0 + z) / T;
  l3_ = (1.0 - z) * (1.0 - z) * (1.0 - z) / (T * T);
}

void WheelObserver::predict(double tau, double dt) {
  const double a = (tau - p_.damping * omega_) / p_.I_w + d_;  // [rad/s^2]
  theta_ += dt * omega_ + 0.5 * dt * dt * a;
  omega_ += dt * a;
}

void WheelObserver::correct(long long counts) {
  const double e = (static_cast<double>(counts) + 0.5) * p_.step - theta_;  // [rad]
  theta_ += l1_ * e;
  omega_ += l2_ * e;
  d_ += l3_ * e;
}

}  // namespace skidpad

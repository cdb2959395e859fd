#include "skidpad/control/acceleration_bound.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skidpad {

void AccelerationBound::validate() const {
  if (!(std::isfinite(mu_design) && mu_design > 0.0)) {
    std::ostringstream os;
    os << "controller.mu_design: must be finite and > 0 (" << mu_design << ")";
    throw std::invalid_argument(os.str());
  }
}

Eigen::Vector2d bound_acceleration(const AccelerationBound& b, double h, double l, double v_y,
                                   double omega, const Eigen::Vector2d& a) {
  const double grip = b.mu_design * b.g;   // friction circle radius [m/s^2]
  const double lateral = v_y * omega;      // centripetal acceleration [m/s^2]
  const double A = std::sqrt(std::max(0.0, grip * grip - lateral * lateral));
  const double demand = std::abs(a.x()) + h * std::abs(a.y()) / l;  // [m/s^2]
  return demand <= A ? a : Eigen::Vector2d(a * (A / demand));
}

AccelerationBounded::AccelerationBounded(std::unique_ptr<Controller> law,
                                         const AccelerationBound& bound, double te,
                                         const RobotParams& robot)
    : law_(std::move(law)), bound_(bound), te_(te), robot_(robot) {
  bound_.validate();
}

ControllerOutput AccelerationBounded::do_step(const ControllerInput& in) {
  ControllerInput law_in = in;  // the law realised what the bound let through (anti-windup)
  if (!in.realised_jerk && bounded_ != raw_) law_in.realised_jerk = bounded_;
  ControllerOutput out = law_->step(law_in);
  const double h = 0.5 * robot_.track, l = robot_.l;
  const double omega = in.body.v_theta / l;  // [rad/s]
  Eigen::Vector2d& u = out.command.u;
  if (out.command.level == CommandLevel::jerk) {
    const Eigen::Vector2d a(in.body.a_y, in.body.a_theta);  // [m/s^2]
    raw_ = u;
    u = (bound_acceleration(bound_, h, l, in.body.v_y, omega, a + te_ * u) - a) / te_;
    bounded_ = u;
  } else {
    if (!started_) previous_ = {in.body.v_y, in.body.v_theta};
    const Eigen::Vector2d rate = (u - previous_) / te_;  // [m/s^2]
    u = previous_ + te_ * bound_acceleration(bound_, h, l, in.body.v_y, omega, rate);
    previous_ = u;
  }
  started_ = true;
  return out;
}

}  // namespace skidpad

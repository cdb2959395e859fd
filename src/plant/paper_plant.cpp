#include "skidpad/plant/paper_plant.hpp"

#include <cmath>

#include "skidpad/core/checks.hpp"
#include "skidpad/core/frames.hpp"

namespace skidpad {

PaperPlant::PaperPlant(const RobotParams& robot, const BodyState& initial, double step,
                       double servo_bandwidth)
    : robot_(robot),
      step_(step),
      servo_bandwidth_(servo_bandwidth),
      p_WN_(initial.p_WM - robot.d * e_l(initial.theta)),
      theta_(initial.theta),
      v_x_(initial.v_x),
      v_y_(initial.v_y),
      v_theta_(initial.v_theta),
      a_y_(initial.a_y),
      a_theta_(initial.a_theta) {
  robot_.validate();
  require_positive("paper plant: step", step_);
  require_positive("paper plant: servo_bandwidth", servo_bandwidth_);
  for (const double x : {initial.p_WM.x(), initial.p_WM.y(), initial.theta, initial.v_x,
                         initial.v_y, initial.v_theta, initial.a_y, initial.a_theta})
    require_finite("paper plant: initial state", x);
}

BodyState PaperPlant::state() const {
  BodyState s;
  s.p_WM = p_WN_ + robot_.d * e_l(theta_);
  s.theta = theta_;
  s.v_x = v_x_;
  s.v_y = v_y_;
  s.v_theta = v_theta_;
  s.a_y = a_y_;
  s.a_theta = a_theta_;
  return s;
}

void PaperPlant::substep(const Eigen::Vector2d& w, double h) {
  const double v_x_next = skid_step(robot_, v_x_, v_y_, v_theta_, h);  // (6)
  // Velocities at the midpoint and the heading change, exact for constant jerk.
  const double v_y_mid = v_y_ + 0.5 * h * a_y_ + h * h / 8.0 * w(0);
  const double dtheta = (h * v_theta_ + 0.5 * h * h * a_theta_ + h * h * h / 6.0 * w(1)) / robot_.l;
  const double theta_mid = theta_ + 0.5 * dtheta;
  p_WN_ += h * (0.5 * (v_x_ + v_x_next) * e_t(theta_mid) + v_y_mid * e_l(theta_mid));
  theta_ += dtheta;
  v_x_ = v_x_next;
  v_y_ += h * a_y_ + 0.5 * h * h * w(0);
  v_theta_ += h * a_theta_ + 0.5 * h * h * w(1);
  a_y_ += h * w(0);
  a_theta_ += h * w(1);
}

void PaperPlant::advance(const Command& command, double duration) {
  if (!divides(step_, duration) || duration / step_ > 1e12)
    throw std::invalid_argument("paper plant: advance by " + number_text(duration) +
                                " s is not a whole number of steps (" + number_text(step_) +
                                " s)");
  const auto n = std::llround(duration / step_);
  const double wn = servo_bandwidth_;
  for (long long k = 0; k < n; ++k) {
    Eigen::Vector2d w = command.u;
    if (command.level == CommandLevel::velocity) {
      // Critically damped servo: dddv = wn^2 (v_cmd - v) - 2 wn a.
      w << wn * wn * (command.u(0) - v_y_) - 2.0 * wn * a_y_,
          wn * wn * (command.u(1) - v_theta_) - 2.0 * wn * a_theta_;
    }
    substep(w, step_);
    ++steps_;
  }
}

}  // namespace skidpad

#pragma once
// controller.mu_design: a design friction that bounds the accelerations a law commands, so
// that no law asks the ground for more grip than it was designed for.
//
// Each driven wheel's share of the robot is taken to accelerate with the wheel's own
// longitudinal acceleration a_y -+ h dv_theta/dt / l and the robot's lateral (centripetal)
// acceleration v_y omega; both must fit the friction circle of radius mu_design g:
//   |a_y| + h |dv_theta/dt| / l <= A = sqrt((mu_design g)^2 - (v_y omega)^2)   [m/s^2]
// (the two wheels' conditions together). A commanded acceleration outside is scaled back onto
// the boundary, keeping its direction. Jerk-level commands bound the acceleration they lead
// to after one sample, a + te u; velocity-level commands bound the change of the set-point
// over one sample. A jerk command the bound cut reaches the law as realised (its anti-windup)
// when the plant met the bounded one.

#include <memory>

#include "skidpad/control/controller.hpp"
#include "skidpad/core/robot.hpp"

namespace skidpad {

struct AccelerationBound {
  double mu_design = 1.0;  // [-]
  double g = 9.81;         // [m/s^2]

  // Throws std::invalid_argument("controller.mu_design: ...").
  void validate() const;
};

// The acceleration (dv_y/dt, dv_theta/dt) [m/s^2] `a` scaled into the set above at forward
// speed v_y [m/s] and yaw rate omega [rad/s]; h the half-track, l the scale of v_theta [m].
Eigen::Vector2d bound_acceleration(const AccelerationBound& b, double h, double l, double v_y,
                                   double omega, const Eigen::Vector2d& a);

// Any law with its commands bounded as above; it keeps the law's name and command level.
class AccelerationBounded final : public Controller {
 public:
  AccelerationBounded(std::unique_ptr<Controller> law, const AccelerationBound& bound, double te,
                      const RobotParams& robot);
  std::string name() const override { return law_->name(); }
  CommandLevel command_level() const override { return law_->command_level(); }

 private:
  ControllerOutput do_step(const ControllerInput& in) override;

  std::unique_ptr<Controller> law_;
  const AccelerationBound bound_;
  const double te_;  // [s]
  const RobotParams robot_;
  Eigen::Vector2d previous_ = Eigen::Vector2d::Zero();  // last velocity set-point [m/s]
  // The law's last jerk command and what the bound let through [m/s^3].
  Eigen::Vector2d raw_ = Eigen::Vector2d::Zero(), bounded_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

}  // namespace skidpad

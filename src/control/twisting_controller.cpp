#include "skidpad/control/twisting_controller.hpp"

namespace skidpad {

TwistingController::TwistingController(const ControllerConfig& config, const RobotParams& robot)
    : config_(config), robot_(robot.validated()) {
  config_.validate_as("twisting");
}

ControllerOutput TwistingController::do_step(const ControllerInput& in) {
  ControllerOutput out;
  out.sliding = sliding_state(robot_, config_.sliding, in.body, in.ref);
  const Eigen::Vector2d& s = out.sliding.s;
  // The sign of ds/dt: from the model, or from s(k) - s(k-1) (none at the first sample).
  const Eigen::Vector2d ds = config_.sdot == SdotSource::model ? out.sliding.ds
                             : has_prev_ ? Eigen::Vector2d(s - s_prev_)
                                         : Eigen::Vector2d::Zero();
  s_prev_ = s;
  has_prev_ = true;
  out.w_tilde << twisting(config_.twisting1, s(0), ds(0)),  // (9)
      twisting(config_.twisting2, s(1), ds(1));             // (10)
  // d2 v~/dt2 = w~ (5): the absolute input adds the reference's second derivatives.
  out.command.level = CommandLevel::jerk;
  out.command.u = out.w_tilde + Eigen::Vector2d(in.ref.ddv_yr, in.ref.ddv_thetar);
  return out;
}

}  // namespace skidpad

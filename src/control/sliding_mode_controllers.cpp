#include "skidpad/control/sliding_mode_controllers.hpp"

#include "skidpad/control/twisting_implicit.hpp"
#include "skidpad/core/checks.hpp"

namespace skidpad {
namespace {

// The output for w~ on the sliding state: d2 v~/dt2 = w~ (5), so the absolute input adds the
// reference's second derivatives.
ControllerOutput jerk_output(const SlidingState& sliding, const Eigen::Vector2d& w_tilde,
                             const ReferenceSample& ref) {
  ControllerOutput out;
  out.sliding = sliding;
  out.w_tilde = w_tilde;
  out.command.level = CommandLevel::jerk;
  out.command.u = w_tilde + Eigen::Vector2d(ref.ddv_yr, ref.ddv_thetar);
  return out;
}

// What every law on the sliding variables needs: a robot, sliding gains and a period.
void validate_sliding_law(const SlidingGains& sliding, double te, const RobotParams& robot) {
  robot.validate();
  sliding.validate();
  require_positive("controller.te", te);
}

}  // namespace

TwistingImplicitController::TwistingImplicitController(const ControllerConfig& config,
                                                       const RobotParams& robot)
    : config_(config), robot_(robot.validated()) {
  config_.validate_as("twisting-implicit");
}

ControllerOutput TwistingImplicitController::do_step(const ControllerInput& in) {
  const SlidingState sl = sliding_state(robot_, config_.sliding, in.body, in.ref);
  const Eigen::Vector2d w(twisting_implicit(config_.twisting1, sl.s(0), sl.ds(0), config_.te),
                          twisting_implicit(config_.twisting2, sl.s(1), sl.ds(1), config_.te));
  return jerk_output(sl, w, in.ref);
}

Qc3Controller::Qc3Controller(const SlidingGains& sliding, const std::array<Qc3Gains, 2>& gains,
                             double te, const RobotParams& robot)
    : sliding_(sliding), te_(te), robot_(robot), law_{Qc3(gains[0]), Qc3(gains[1])} {
  validate_sliding_law(sliding_, te_, robot_);
}

ControllerOutput Qc3Controller::do_step(const ControllerInput& in) {
  const SlidingState sl = sliding_state(robot_, sliding_, in.body, in.ref);
  if (!started_) {
    for (int i = 0; i < 2; ++i) law_[i].reset(sl.s(i), sl.ds(i));
    started_ = true;
  }
  const Eigen::Vector2d shortfall = jerk_shortfall(in, last_u_);
  const Eigen::Vector2d w(law_[0].step(sl.s(0), sl.ds(0), te_, shortfall(0)),
                          law_[1].step(sl.s(1), sl.ds(1), te_, shortfall(1)));
  ControllerOutput out = jerk_output(sl, w, in.ref);
  last_u_ = out.command.u;
  return out;
}

SuperTwistingController::SuperTwistingController(const SlidingGains& sliding,
                                                 const std::array<SuperTwistingGains, 2>& gains,
                                                 double te, const RobotParams& robot)
    : sliding_(sliding),
      te_(te),
      robot_(robot),
      law_{SuperTwisting(gains[0]), SuperTwisting(gains[1])} {
  validate_sliding_law(sliding_, te_, robot_);
}

ControllerOutput SuperTwistingController::do_step(const ControllerInput& in) {
  const SlidingState sl = sliding_state(robot_, sliding_, in.body, in.ref);
  const Eigen::Vector2d w(law_[0].step(sl.s(0), sl.ds(0), te_),
                          law_[1].step(sl.s(1), sl.ds(1), te_));
  return jerk_output(sl, w, in.ref);
}

Smc1Controller::Smc1Controller(const SlidingGains& sliding, const std::array<Smc1Gains, 2>& gains,
                               double te, const RobotParams& robot)
    : sliding_(sliding), gains_(gains), robot_(robot) {
  validate_sliding_law(sliding_, te, robot_);
  for (const Smc1Gains& g : gains_) g.validate("controller.smc1", te);
}

ControllerOutput Smc1Controller::do_step(const ControllerInput& in) {
  const SlidingState sl = sliding_state(robot_, sliding_, in.body, in.ref);
  const Eigen::Vector2d w(smc1(gains_[0], sl.s(0), sl.ds(0)), smc1(gains_[1], sl.s(1), sl.ds(1)));
  return jerk_output(sl, w, in.ref);
}

}  // namespace skidpad

#pragma once
// The sliding-mode laws beyond the paper as Controllers on the sliding variables (7), (8):
// one scalar law a channel (1: s1, v_y; 2: s2, v_theta), each returning the jerk-level
// command u = w~ + d2v_r/dt2 as the twisting controller does. s and ds/dt come from the model
// (sliding_state); qc3 differentiates ds/dt for s'' (derivatives = model) or only the
// samples of s for all three (derivatives = differentiator).

#include <array>

#include "skidpad/control/controller.hpp"
#include "skidpad/control/controller_config.hpp"
#include "skidpad/control/qc3.hpp"
#include "skidpad/control/smc1.hpp"
#include "skidpad/control/super_twisting.hpp"

namespace skidpad {

// Implicit twisting (twisting_implicit.hpp) with the twisting gains of the config.
class TwistingImplicitController final : public Controller {
 public:
  TwistingImplicitController(const ControllerConfig& config, const RobotParams& robot);
  std::string name() const override { return "twisting-implicit"; }

 private:
  ControllerOutput do_step(const ControllerInput& in) override;

  const ControllerConfig config_;
  const RobotParams robot_;
};

class Qc3Controller final : public Controller {
 public:
  // te: the sampling period the controller is stepped at [s].
  Qc3Controller(const SlidingGains& sliding, const std::array<Qc3Gains, 2>& gains, double te,
                const RobotParams& robot);
  std::string name() const override { return "qc3"; }

 private:
  ControllerOutput do_step(const ControllerInput& in) override;

  const SlidingGains sliding_;
  const double te_;  // [s]
  const RobotParams robot_;
  std::array<Qc3, 2> law_;
  bool started_ = false;  // the differentiators start from the first sample
  Eigen::Vector2d last_u_ = Eigen::Vector2d::Zero();  // the last command [m/s^3]
};

class SuperTwistingController final : public Controller {
 public:
  SuperTwistingController(const SlidingGains& sliding,
                          const std::array<SuperTwistingGains, 2>& gains, double te,
                          const RobotParams& robot);
  std::string name() const override { return "super-twisting"; }

 private:
  ControllerOutput do_step(const ControllerInput& in) override;

  const SlidingGains sliding_;
  const double te_;  // [s]
  const RobotParams robot_;
  std::array<SuperTwisting, 2> law_;
};

class Smc1Controller final : public Controller {
 public:
  // Validates the gains against te [s] (key "controller.smc1").
  Smc1Controller(const SlidingGains& sliding, const std::array<Smc1Gains, 2>& gains, double te,
                 const RobotParams& robot);
  std::string name() const override { return "smc1"; }

 private:
  ControllerOutput do_step(const ControllerInput& in) override;

  const SlidingGains sliding_;
  const std::array<Smc1Gains, 2> gains_;
  const RobotParams robot_;
};

}  // namespace skidpad

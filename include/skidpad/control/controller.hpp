#pragma once
// The one run-time choice of control law: every controller maps a sample of the robot and
// the reference to a command held (zero-order) until the next sample.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "skidpad/core/body_state.hpp"
#include "skidpad/core/reference.hpp"
#include "skidpad/core/sliding.hpp"

namespace skidpad {

enum class CommandLevel {
  jerk,      // u = (d2v_y/dt2, d2v_theta/dt2), the paper's input w = w~ + d2v_r/dt2 [m/s^3]
  velocity,  // u = (v_y, v_theta) set-points for an inner velocity loop [m/s]
};

struct Command {
  CommandLevel level = CommandLevel::jerk;
  Eigen::Vector2d u = Eigen::Vector2d::Zero();  // (longitudinal, angular), units by level
};

struct ControllerInput {
  double t = 0.0;         // sample time [s]
  BodyState body;         // measured or estimated robot state
  ReferenceSample ref;    // reference at t
  // When the plant's torque map could not realise the previous jerk-level command (torque
  // or traction limit): the mean jerk it realised instead over the previous period [m/s^3].
  // qc3 (inner or alone) takes it as its integrator's anti-windup; none when it was met.
  std::optional<Eigen::Vector2d> realised_jerk;
};

struct ControllerOutput {
  Command command;
  Eigen::Vector2d w_tilde = Eigen::Vector2d::Zero();  // auxiliary input w~ [m/s^3]
  SlidingState sliding;   // the sliding variables the law acted on (zero if none)
};

// What the plant fell short of the previous jerk command `last_u` by, per channel [m/s^3]:
// last_u - realised jerk, zero when it met the command.
inline Eigen::Vector2d jerk_shortfall(const ControllerInput& in, const Eigen::Vector2d& last_u) {
  return in.realised_jerk ? Eigen::Vector2d(last_u - *in.realised_jerk) : Eigen::Vector2d::Zero();
}

class Controller {
 public:
  virtual ~Controller() = default;
  // One sample: called every te with the state at that instant.
  ControllerOutput step(const ControllerInput& in) { return do_step(in); }
  virtual std::string name() const = 0;
  // The level of every command this controller returns.
  virtual CommandLevel command_level() const { return CommandLevel::jerk; }

 protected:
  virtual ControllerOutput do_step(const ControllerInput& in) = 0;
};

}  // namespace skidpad

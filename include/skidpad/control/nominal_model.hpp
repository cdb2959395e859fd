#pragma once
// The [nominal] section: the controller's and torque map's model of the robot as scale
// factors of the simulated robot's (1 = exact), so that robustness to model error can be
// tested. The estimator's encoder model uses the same nominal wheel radius and half-track.

#include "skidpad/control/wheel_torques.hpp"
#include "skidpad/core/robot.hpp"

namespace skidpad {

struct NominalScale {
  double mass = 1.0;          // total mass [-]
  double yaw_inertia = 1.0;   // yaw inertia about N [-]
  double wheel_radius = 1.0;  // [-]
  double half_track = 1.0;    // [-]
  double d = 1.0;             // N to M, and the centre of mass ahead of N (b = d here) [-]

  // Throws std::invalid_argument("nominal.<key>: must be finite and > 0 (value)").
  void validate() const;
};

// The robot as the controller and the reference's skid model (6) see it.
RobotParams nominal_robot(const RobotParams& robot, const NominalScale& scale);
// The torque map's model.
DriveParams nominal_drive(const DriveParams& drive, const NominalScale& scale);

}  // namespace skidpad

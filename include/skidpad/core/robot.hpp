#pragma once
// The robot's parameters as the paper's model (5), (6) uses them. Immutable during a run.

namespace skidpad {

struct RobotParams {
  double l = 1.0;      // scale of v_theta = l * dtheta/dt [m] (the paper's l)
  double d = 0.2;      // distance from N (axle middle) ahead to M (tracked point) [m]
  double r = 0.35;     // driven-wheel radius [m]
  double track = 1.0;  // distance between the two driven wheels [m]; half-track = track / 2
  double eps = 1e-4;   // singular-perturbation scale, inverse of the largest stiffness [-]
  double m = 30.0;     // total mass [kg]
  double Gx = 0.15;    // normalised cornering stiffness; physical stiffness Gx / eps [N/rad]

  // Throws std::invalid_argument naming the first non-finite or non-positive field.
  void validate() const;
  // *this once validate() passed: for the initialiser lists of the types that keep a robot.
  const RobotParams& validated() const {
    validate();
    return *this;
  }
};

}  // namespace skidpad

#pragma once
// The steps that turn a loaded MJCF model into the plant's model, each alone: find the
// elements skidpad drives, check the geometry against RobotParams, apply the [mujoco]
// options, rescale the chassis to robot.m, set up the wheel and caster contacts, and read
// the nominal drive model (control/wheel_torques.hpp) off the compiled model.
// Every step throws std::invalid_argument("<key>: <file>: problem") for a model or value
// that does not fit.

#include <mujoco/mujoco.h>

#include <string>

#include "skidpad/control/wheel_torques.hpp"
#include "skidpad/core/robot.hpp"
#include "skidpad/mujoco/estimator.hpp"
#include "skidpad/mujoco/mujoco_config.hpp"

namespace skidpad {

// Ids of the model's elements that skidpad drives and reads, found by name: body
// "chassis" with free joint "root" and sites "N", "M"; hinge joints "left_wheel",
// "right_wheel" on child bodies with sphere geoms of the same names; motors "left_motor",
// "right_motor" on those joints; geom "caster"; the sensors of SensorLayout.
struct RobotElements {
  int chassis = -1, site_N = -1, site_M = -1;
  int qpos = -1, dof = -1;  // the free joint's first qpos and dof addresses
  int wheel_body[2] = {-1, -1}, wheel_joint[2] = {-1, -1}, wheel_geom[2] = {-1, -1};
  int wheel_dof[2] = {-1, -1}, actuator[2] = {-1, -1};  // side 0 left, 1 right
  int caster_geom = -1;
  SensorLayout sensors;

  // Throws "mujoco.model: <file>: no <type> named '<name>'" or what is wrong with it.
  static RobotElements find(const mjModel* m, const std::string& file);
};

// robot.r and robot.track must equal the model's wheel radius and spacing.
void check_geometry(const mjModel* m, const RobotElements& e, const RobotParams& robot,
                    const std::string& file);

// Timestep, cone, impratio and noslip iterations from the config; RK4 is refused.
void apply_options(mjModel* m, const MujocoConfig& config, const std::string& file);

// Total mass robot_mass [kg]: scales the chassis's mass and inertia, keeping its shape;
// then mj_setConst.
void rescale_mass(mjModel* m, mjData* d, const RobotElements& e, double robot_mass,
                  const std::string& file);
// Puts site M robot_d [m] ahead of N along the body's forward axis (+y).
void place_site_M(mjModel* m, const RobotElements& e, double robot_d);

// The wheels decide the contact (friction, condim, solref, solimp); the caster shares the
// solver parameters and stays frictionless. Wheel torques limited to config.torque_limit.
void set_up_contacts(mjModel* m, const RobotElements& e, const MujocoConfig& config);

// The nominal drive model at qpos0 (resets d): total mass, centre of mass ahead of N, yaw
// inertia about N, wheel inertia with armature, damping, half-track; l [m] as given.
DriveParams extract_drive(const mjModel* m, mjData* d, const RobotElements& e, double l);

}  // namespace skidpad

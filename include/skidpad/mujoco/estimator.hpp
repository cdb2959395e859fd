#pragma once
// The state estimator of the MuJoCo plant: it reads only the model's sensors (never qpos or
// qvel) and produces the BodyState the controller sees.
//
// Accelerations: a_y, a_theta are the differences of the velocity estimates over the last
// controller period, i.e. the mean acceleration over it (a lag of te / 2). The alternative,
// an accelerometer, measures specific force through the contact springs: at 1 ms it carries
// the wheels' contact vibration, needs gravity and the centripetal term removed, and in
// MuJoCo is computed before the step it describes; the velocity difference is exact for the
// mean acceleration and costs nothing.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <random>
#include <string>

#include "skidpad/core/body_state.hpp"
#include "skidpad/mujoco/mujoco_config.hpp"

namespace skidpad {

// One reading of the sensors, in their own frames.
struct SensorReading {
  Eigen::Vector3d p_WM = Eigen::Vector3d::Zero();  // framepos of M, world [m]
  Eigen::Vector4d q_WM{1.0, 0.0, 0.0, 0.0};        // framequat of M (w, x, y, z), world
  Eigen::Vector3d v_N_B = Eigen::Vector3d::Zero();  // velocimeter at N, body frame [m/s]
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();    // gyro, body frame [rad/s]
  Eigen::Vector2d omega = Eigen::Vector2d::Zero();  // jointvel (left, right) [rad/s]
};

// The elements the sensors must be attached to (ids).
struct SensorMounts {
  int site_M = -1, site_N = -1, left_joint = -1, right_joint = -1;
};

// Where each sensor's data sits in mjData::sensordata, found by name and checked for type
// and attachment: M_pos (framepos) and M_quat (framequat) of site M in the world frame,
// N_vel (velocimeter) and N_gyro (gyro) at site N, left_omega and right_omega (jointvel) of
// the wheel joints. Throws std::invalid_argument("mujoco.model: <file>: no <type> sensor
// named '<name>'") or "...: sensor '<name>' must be attached to <what> (it is on <what>)".
struct SensorLayout {
  int M_pos = -1, M_quat = -1, N_vel = -1, N_gyro = -1, left_omega = -1, right_omega = -1;
  static SensorLayout find(const mjModel* m, const std::string& file, const SensorMounts& on);
};

SensorReading read_sensors(const SensorLayout& layout, const mjData* d);

// Pose and velocities (no accelerations) from a reading; l scales v_theta [m]. The heading
// is unwrapped to lie within pi of theta_near [rad].
BodyState body_state(const SensorReading& reading, double l, double theta_near);
// body_state's heading alone, from a reading's q_WM [rad].
double sensed_heading(const Eigen::Vector4d& q_WM, double theta_near);

class Estimator {
 public:
  // `initial` supplies the accelerations until a first difference exists.
  Estimator(const SensorNoise& noise, double l, const SensorReading& first,
            const BodyState& initial);

  // Folds in a reading taken dt [s] after the previous one.
  void update(const SensorReading& reading, double dt);
  const BodyState& state() const { return state_; }

 private:
  SensorReading noisy(SensorReading reading);

  const SensorNoise noise_;
  const double l_;  // [m]
  std::mt19937_64 rng_;
  BodyState state_;
};

}  // namespace skidpad

#pragma once
// The sensors of a real robot read from the model's MJCF sensors, with their noise models
// (estimation/sensor_models.hpp) applied here, at their own rates, feeding the EKF
// (estimation/ekf_estimator.hpp):
//  - encoders: jointpos "left_angle", "right_angle", quantised, every encoder period; the
//    torque map's wheel speeds from a tracking observer of each (estimation/wheel_observer.hpp);
//  - IMU: gyro "N_gyro" z and accelerometer "N_acc" y, every IMU period (each a filter step).
//    MuJoCo computes the accelerometer in mj_step2, so after mj_step1 it holds the
//    acceleration of the step just taken (the mean over the last 1 ms);
//  - fix: framepos (and framequat, for the heading) of the site sensors.fix_site, every fix
//    period (a whole number of IMU periods: the fix is time-stamped on the IMU clock), lost
//    in the dropouts, delivered fix_latency later.
// Periods are rounded to whole physics steps.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "skidpad/estimation/ekf_estimator.hpp"
#include "skidpad/estimation/sensor_models.hpp"
#include "skidpad/estimation/sensors_config.hpp"
#include "skidpad/estimation/wheel_observer.hpp"

namespace skidpad {

class SensorSuite {
 public:
  // Finds the sensors. Throws std::invalid_argument("mujoco.model: <file>: ...") for a missing
  // sensor and ("sensors.<key>: ...") for a rate above the physics rate.
  SensorSuite(const mjModel* m, const std::string& file, const SensorsConfig& config);

  // The fix site's offset from site M in the body frame (e_t, e_l) [m], for the filter.
  Eigen::Vector2d fix_arm(const mjModel* m, int site_M) const;
  double imu_period() const { return imu_steps_ * dt_; }  // [s]
  // Latches the encoders at the current state (time t [s]).
  EncoderCounts read_encoders(const mjData* d, double t) const;
  // At t = 0, before the first step: the encoders' first counts; the wheel observers (their
  // period and count step are filled in here) start at speeds omega0 [rad/s].
  void start(const mjData* d, WheelObserverParams wheel, const Eigen::Vector2d& omega0);
  const EncoderCounts& counts() const { return counts_; }

  // After the physics step that brought the state to step number `step` (time t [s]) under
  // wheel torques tau (left, right) [N m].
  void on_step(const mjData* d, long long step, double t, const Eigen::Vector2d& tau,
               EkfEstimator& estimator);

  Eigen::Vector2d wheel_speeds() const {  // the observers' [rad/s]
    return {wheels_[0].speed(), wheels_[1].speed()};
  }
  double gyro_bias() const { return gyro_.bias(); }    // true bias now [rad/s]
  double accel_bias() const { return accel_.bias(); }  // [m/s^2]
  GaussianSource& noise() { return noise_; }

 private:
  const SensorsConfig config_;
  const double dt_;  // physics step [s]
  int adr_angle_[2] = {-1, -1}, adr_gyro_ = -1, adr_acc_ = -1, adr_fix_pos_ = -1,
      adr_fix_quat_ = -1;
  int fix_site_ = -1;
  long long enc_steps_ = 1, imu_steps_ = 1, fix_ticks_ = 0;  // periods; fix_ticks_ 0: none
  EncoderModel encoder_;
  GaussianSource noise_;
  KalibrAxis gyro_, accel_;
  EncoderCounts counts_;
  std::vector<WheelObserver> wheels_;  // left, right
  long long imu_ticks_ = 0;
};

}  // namespace skidpad

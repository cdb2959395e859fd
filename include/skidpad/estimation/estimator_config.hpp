#pragma once
// The [estimator] section: which estimator feeds the controller, and the EKF's tuning. Plain
// data.

#include <optional>
#include <string>

#include "skidpad/estimation/sensors_config.hpp"

namespace skidpad {

enum class EstimatorType {
  oracle,  // today's: reads the oracle profile's ideal sensors sample by sample
  ekf,     // planar_ekf.hpp with delayed_fusion.hpp, on encoders, IMU and position fixes
};

// How the EKF propagates the skid v_x between fixes.
enum class SkidModel {
  skid,         // the paper's skid equation (6): dv_x/dt = -2 Gx / (eps m v) v_x + v_y v_theta / l
  random_walk,  // dv_x/dt = white noise
};

struct EstimatorConfig {
  std::optional<EstimatorType> type;  // unset: oracle with the oracle profile, else ekf
  SkidModel skid_model = SkidModel::skid;
  double vx_noise = 0.05;       // process noise on v_x [m/s^2/sqrt(Hz)] (model error of (6))
  double vy_noise = 0.005;      // on v_y beyond the accelerometer's white noise [m/s^2/sqrt(Hz)]
  double pose_noise = 0.002;    // on the position of M [m/sqrt(s)]
  double encoder_slip = 0.01;   // rim speed minus ground speed, one sigma [m/s]
  // The encoders' count differences are fused once per encoder_period [s] (rounded to whole
  // IMU periods, at least one), over the whole window since the last fused counts.
  double encoder_period = 0.01;
  double wheel_bandwidth = 60.0;  // the torque map's wheel-speed observers [rad/s]
  double gate = 0.9999;         // Mahalanobis gate: chi-square probability, in (0, 1)
  double init_position = 0.01;  // initial one-sigma of the estimate: position [m]
  double init_theta = 0.01;     // heading [rad]
  double init_velocity = 0.05;  // v_x, v_y [m/s]
  double init_encoder_scale = 0.02;  // encoder scale error [-]
  // Gate reset: once fixes have been gated this long [s] (0: never), the position is reset
  // to the next gated fix with its covariance; without a heading fix the heading's one-sigma
  // is raised to reset_theta [rad] and the velocities' to init_velocity, if below. The filter
  // then takes the tyres to slide (v_x a random walk of density slide_noise [m/s^2/sqrt(Hz)];
  // 0: keep the skid model) until the encoders have been accepted for reset_after.
  double reset_after = 1.0;
  double reset_theta = 0.05;
  double slide_noise = 1.0;

  // Throws std::invalid_argument("estimator.<key>: problem (value)"), also for an oracle
  // estimator with a sensor profile that has no ideal sensors.
  void validate(const SensorsConfig& sensors) const;
  EstimatorType resolved(const SensorsConfig& sensors) const;
};

}  // namespace skidpad

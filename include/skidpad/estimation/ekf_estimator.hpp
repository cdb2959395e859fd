#pragma once
// The estimator a real robot runs: samples of the IMU (each one a filter step), the wheel
// encoders' counts and late position fixes in; what the controller uses out (pose of M, v_x,
// v_y, v_theta, a_y, a_theta) and the covariance. Plain maths: the MuJoCo side
// (mujoco/sensor_suite.hpp) only reads the sensors and calls this.

#include <array>
#include <deque>

#include "skidpad/core/body_state.hpp"
#include "skidpad/estimation/delayed_fusion.hpp"
#include "skidpad/estimation/sensor_models.hpp"

namespace skidpad {

// The encoders' geometry as the filter knows it (nominal).
struct EncoderGeometry {
  double r = 0.35;  // wheel radius [m]
  double h = 0.5;   // half-track [m]
  int cpr = 4096;   // counts per revolution [-]
};

// Counts of both wheels (left, right) latched at time t [s].
struct EncoderCounts {
  std::array<long long, 2> counts = {0, 0};
  double t = 0.0;
};

struct FusionCounters {
  long long fixes_fused = 0, fixes_gated = 0, fixes_too_old = 0;
  long long encoders_gated = 0;  // readings the gate rejected when their step was made
  long long gate_resets = 0;  // estimator.reset_after: resets to a gated fix
  long long slides_ended = 0;  // returns from slide mode to the skid model
};

class EkfEstimator {
 public:
  // imu_dt: the IMU period [s]. The initial estimate is `initial` plus an error drawn from the
  // initial covariance with `noise` (so that it is consistent with it); biases start at 0 with
  // one-sigma |sensors.gyro_bias|, |sensors.accel_bias|.
  EkfEstimator(const EstimatorConfig& config, const SensorsConfig& sensors, const EkfModel& model,
               const EncoderGeometry& encoders, double imu_dt, const BodyState& initial,
               const EncoderCounts& counts0, GaussianSource& noise);

  // One IMU sample (a filter step) with the encoders' latest counts.
  void on_imu(const ImuInput& u, const EncoderCounts& counts);
  // A fix sampled at the latest IMU sample (fix.tick is set here), delivered `latency` [s]
  // later: at the first IMU sample at or after it, before that sample's step.
  void on_fix(FixMeasurement fix, double latency);

  // Called once per controller period te [s]: the state the controller sees now.
  BodyState sample(double te);
  // Now, for the torque map between samples: pose and velocities (no accelerations).
  BodyState current() const;

  const EkfState& x() const { return fusion_.ekf().x(); }
  const EkfCov& P() const { return fusion_.ekf().P(); }
  const FusionCounters& counters() const { return counters_; }

 private:
  void deliver(long long by);  // the pending fixes due by tick `by`

  const double imu_dt_;  // [s]
  const double l_;       // [m]
  const EncoderGeometry enc_;
  const double gyro_var_;  // white-noise variance of one gyro sample [rad^2/s^2]
  const double slip_;      // [m/s]
  const long long encoder_every_;  // IMU samples per encoder reading fused (>= 1)
  long long samples_since_counts_ = 0;  // IMU samples since the last fused counts
  const double reset_after_, reset_theta_, reset_velocity_;  // [s], [rad], [m/s]
  const double slide_noise_;    // [m/s^2/sqrt(Hz)]
  long long gated_since_ = -1;  // sampling tick of the first fix gated since one was used
  long long gripping_since_ = -1;  // in slide mode: first tick of the encoders' accepted run
  DelayedFusion fusion_;
  EncoderCounts last_counts_;
  double gyro_z_ = 0.0;    // latest gyro sample [rad/s]
  std::deque<std::pair<long long, FixMeasurement>> pending_;  // (arrival tick, fix)
  // Over the current controller period: sums of a_y and omega, and their count.
  double sum_a_y_ = 0.0, sum_omega_ = 0.0;
  int period_samples_ = 0;
  double last_mean_omega_;  // [rad/s]
  BodyState out_;
  FusionCounters counters_;
};

}  // namespace skidpad

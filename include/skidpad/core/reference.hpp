#pragma once
// The reference trajectory: v_yr(t), v_thetar(t) from profiles, v_xr from the skid
// equation (6), and the reference pose of M_r integrated from them on a fixed grid: one
// sample at a time (ReferenceStream, what a run needs, in constant memory), or all at once
// and read at any time by interpolation (ReferenceTrajectory).

#include <Eigen/Core>
#include <vector>

#include "skidpad/core/profile.hpp"
#include "skidpad/core/robot.hpp"

namespace skidpad {

struct ReferenceSample {
  double t = 0.0;                                   // time [s]
  Eigen::Vector2d p_WMr = Eigen::Vector2d::Zero();  // reference point M_r, world [m]
  double theta_r = 0.0;                             // reference heading [rad]
  double v_xr = 0.0, v_yr = 0.0, v_thetar = 0.0;    // reference velocities of N_r [m/s]
  double dv_xr = 0.0, dv_yr = 0.0, dv_thetar = 0.0;  // their time derivatives [m/s^2]
  double ddv_yr = 0.0, ddv_thetar = 0.0;            // second derivatives [m/s^3]
};

struct ReferenceSpec {
  Profile v_yr = ConstantProfile{1.0};      // longitudinal speed of N_r [m/s]
  Profile v_thetar = ConstantProfile{0.0};  // l * yaw rate [m/s]
  Eigen::Vector2d p_WMr0 = Eigen::Vector2d::Zero();  // initial M_r [m]
  double theta_r0 = 0.0;                    // initial heading [rad]
  double v_xr0 = 0.0;                       // initial lateral velocity of N_r [m/s]
};

// The most grid points a reference has (a trajectory holds each in about 100 bytes).
inline constexpr double max_reference_samples = 1e8;

// The grid's samples in order: pose with RK4, v_xr exactly per step (6). Throws as
// ReferenceTrajectory does for bad inputs.
class ReferenceStream {
 public:
  ReferenceStream(const ReferenceSpec& spec, const RobotParams& robot, double duration, double dt);

  std::size_t size() const { return n_ + 1; }  // samples on [0, duration]
  bool done() const { return k_ > n_; }
  // The next sample; then the state steps on. Only while !done().
  ReferenceSample next();
  // max |a| of M_r over the samples given so far [m/s^2].
  double max_acceleration() const { return max_acceleration_; }

 private:
  ReferenceSpec spec_;
  RobotParams robot_;
  double dt_;
  std::size_t n_, k_ = 0;
  Eigen::Vector2d p_WN_;  // N_r, world [m]
  double theta_;          // [rad]
  double v_xr_;           // [m/s]
  double max_acceleration_ = 0.0;
};

class ReferenceTrajectory {
 public:
  // Integrates over [0, duration] with step dt: pose with RK4, v_xr exactly per step (6).
  // Throws std::invalid_argument for a bad robot or profile, dt <= 0, duration < 0, or more
  // than max_reference_samples grid points.
  ReferenceTrajectory(const ReferenceSpec& spec, const RobotParams& robot, double duration,
                      double dt);

  // The sample at t, linearly interpolated between grid points; clamped to [0, duration].
  ReferenceSample at(double t) const;
  const std::vector<ReferenceSample>& samples() const { return samples_; }
  double dt() const { return dt_; }

  // max |a| of M_r over the trajectory [m/s^2]: what the path demands of the ground grip.
  double max_acceleration() const { return max_acceleration_; }

 private:
  double dt_;
  std::vector<ReferenceSample> samples_;
  double max_acceleration_ = 0.0;
};

// One exact step of the skid equation (6) dv_x/dt = -a v_x + b with a, b frozen over h,
// a = 2 Gx / (eps m v), b = v_y v_theta / l, v = sqrt(v_x^2 + v_y^2 + v_theta^2).
double skid_step(const RobotParams& robot, double v_x, double v_y, double v_theta, double h);

}  // namespace skidpad

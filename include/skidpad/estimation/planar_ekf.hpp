#pragma once
// An extended Kalman filter on the planar state of a unicycle that skids. Plain maths.
//
// State x (frames: world W for positions, the body's (e_t, e_l) for velocities):
//   0, 1  p_x, p_y   position of M, world [m]
//   2     theta      heading [rad] (not wrapped: continuous)
//   3     v_x        lateral (skid) velocity of N, body [m/s]
//   4     v_y        longitudinal velocity of N, body [m/s]
//   5     b_g        gyro z bias [rad/s]
//   6     b_a        accelerometer forward (y) bias [m/s^2]
//   7     k_e        encoder scale error [-]: the encoders read (1 + k_e) times the rim-free
//                    truth (a wrong nominal wheel radius, a loaded tyre's rolling radius)
// Inputs (an IMU at N, each sample): gyro z and accelerometer y; the yaw rate is
// omega = gyro_z - b_g. Over a step dt (the IMU period), with theta_m = theta + omega dt / 2:
//   p+     = p + dt ((v_x - d omega) e_t(theta_m) + v_y e_l(theta_m))   M = N + d e_l
//   theta+ = theta + omega dt
//   v_x+   = skid: the exact step of (6) with its rate frozen over dt, as core's skid_step;
//            random walk: v_x
//   v_y+   = v_y + dt (accel_y - b_a - omega v_x)   (N's forward acceleration, turning frame)
//   b+     = b, k_e+ = k_e
// Measurements: the encoders' (v_y, omega) (1 + k_e) from count differences; a fix of a site
// at a fixed offset from M in the body frame, optionally with the heading.

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "skidpad/estimation/estimator_config.hpp"

namespace skidpad {

inline constexpr int ekf_dim = 8;
using EkfState = Eigen::Matrix<double, ekf_dim, 1>;
using EkfCov = Eigen::Matrix<double, ekf_dim, ekf_dim>;

// The robot as the filter knows it (its nominal model).
struct EkfModel {
  double d = 0.2;    // N to M [m]
  double l = 1.0;    // v_theta = l * yaw rate [m]
  double eps = 1e-4, m = 30.0, Gx = 0.35;  // skid equation (6) [-], [kg], [N/rad]
  SkidModel skid = SkidModel::skid;
  Eigen::Vector2d fix_arm = Eigen::Vector2d::Zero();  // fix site from M, body (e_t, e_l) [m]
};

struct ImuInput {
  double gyro_z = 0.0;   // [rad/s]
  double accel_y = 0.0;  // specific force along e_l [m/s^2]
};

// Continuous-time white-noise densities of the process, per state [unit/sqrt(s)].
struct EkfProcessNoise {
  double pose = 0.002;     // p_x, p_y [m/sqrt(s)]
  double theta = 8.7e-5;   // heading: the gyro's white noise [rad/sqrt(s)]
  double v_x = 0.05;       // [m/s/sqrt(s)]
  double v_y = 0.005;      // [m/s/sqrt(s)]
  double b_g = 1e-6;       // gyro bias walk [rad/s/sqrt(s)]
  double b_a = 1e-5;       // accelerometer bias walk [m/s^2/sqrt(s)]
  double k_e = 1e-5;       // encoder scale [1/sqrt(s)]
};

EkfState ekf_transition(const EkfModel& model, const EkfState& x, const ImuInput& u, double dt);
// d ekf_transition / dx.
EkfCov ekf_transition_jacobian(const EkfModel& model, const EkfState& x, const ImuInput& u,
                               double dt);

// The fix site's world position and its Jacobian.
Eigen::Vector2d fix_position(const EkfModel& model, const EkfState& x);
Eigen::Matrix<double, 2, ekf_dim> fix_position_jacobian(const EkfModel& model, const EkfState& x);

class PlanarEkf {
 public:
  // gate: chi-square probability of the Mahalanobis gate.
  PlanarEkf(const EkfModel& model, const EkfProcessNoise& q, double gate, const EkfState& x0,
            const EkfCov& P0);

  void predict(const ImuInput& u, double dt);
  // Encoders: z = (v_y [m/s], omega [rad/s]) with covariance R; u is the IMU sample of this
  // step (predicted: (1 + k_e) (v_y, gyro_z - b_g)). Returns false when gated out.
  bool update_encoders(const Eigen::Vector2d& z, const Eigen::Matrix2d& R, const ImuInput& u);
  // A fix of the site's position (sigma per axis [m]) and, if heading_sigma > 0, the heading.
  bool update_fix(const Eigen::Vector2d& p, double sigma, double heading, double heading_sigma);
  // Gate reset to a fix (no gate): M's position to the fix's less the lever arm, with the
  // fix's covariance (and the arm's share of the heading's); the heading to the fix's if
  // heading_sigma > 0, else kept with its one-sigma raised to theta_sigma [rad] if below;
  // v_x, v_y kept, their one-sigma raised to v_sigma [m/s] if below.
  void reset_to_fix(const Eigen::Vector2d& p, double sigma, double heading, double heading_sigma,
                    double theta_sigma, double v_sigma);

  // Slide mode (after a gate reset: the tyres have left model (6)): v_x a random walk of
  // density noise [m/s^2/sqrt(Hz)]; 0 returns to the configured skid model.
  void set_slide(double noise) { slide_noise_ = noise; }
  bool sliding() const { return slide_noise_ > 0.0; }
  double slide_noise() const { return slide_noise_; }

  const EkfState& x() const { return x_; }
  const EkfCov& P() const { return P_; }
  void set(const EkfState& x, const EkfCov& P) { x_ = x, P_ = P; }
  const EkfModel& model() const { return model_; }

 private:
  // A measurement Jacobian by its nonzero entries (row, col, value), at most two a row.
  struct SparseEntry {
    int row, col;
    double value;
  };
  template <std::size_t N>
  using SparseRows = std::array<SparseEntry, N>;
  // The generic update with gating; innovation nu = z - h(x), Jacobian H.
  template <int M, std::size_t N>
  bool update(const Eigen::Matrix<double, M, 1>& nu, const SparseRows<N>& H,
              const Eigen::Matrix<double, M, M>& R);

  const EkfModel model_;
  const EkfModel slide_model_;  // model_ with v_x a random walk
  const EkfProcessNoise q_;
  const double gate_chi2_[3];  // thresholds for 1, 2, 3 dimensions
  EkfState x_;
  EkfCov P_;
  double slide_noise_ = 0.0;  // [m/s^2/sqrt(Hz)], 0: not sliding
};

}  // namespace skidpad

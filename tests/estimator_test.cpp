// The estimator on a known motion: the sensor readings of a robot on a circle that speeds
// up at a known rate, as MuJoCo's sensors would give them, against the motion's own values.
#include "skidpad/mujoco/estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "skidpad/core/frames.hpp"

namespace skidpad {
namespace {

constexpr double l = 1.0;     // [m]
constexpr double a = 0.5;     // forward acceleration of N [m/s^2]
constexpr double v0 = 1.0;    // initial forward speed [m/s]
constexpr double w = 0.8;     // yaw rate [rad/s]
constexpr double alpha = 0.2; // yaw acceleration [rad/s^2]
constexpr double d = 0.2;     // M ahead of N [m]

double heading_at(double t) { return 0.3 + w * t + 0.5 * alpha * t * t; }

// What the sensors read at t: framepos and framequat of M (world), velocimeter and gyro at N
// (body frame: x right, y forward, z up), no skid (v_x = 0).
SensorReading reading_at(double t) {
  const double theta = heading_at(t);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  SensorReading r;
  r.p_WM << 1.0 + t, -2.0 + 0.5 * t * t, 0.35;  // any path: the estimator passes it through
  r.p_WM.head<2>() += d * e_l(theta);
  r.q_WM << q.w(), q.x(), q.y(), q.z();
  r.v_N_B << 0.0, v0 + a * t, 0.0;
  r.w_B << 0.0, 0.0, w + alpha * t;
  return r;
}

TEST(Estimator, ReadsPoseAndVelocitiesOfAKnownMotion) {
  BodyState initial;
  initial.a_y = 7.0, initial.a_theta = -3.0;  // used until a first difference exists
  Estimator est(SensorNoise{}, l, reading_at(0.0), initial);
  EXPECT_EQ(est.state().a_y, 7.0);
  EXPECT_EQ(est.state().a_theta, -3.0);
  const double dt = 0.01;
  for (int k = 1; k <= 2000; ++k) {  // 20 s: the heading passes several full turns
    const double t = k * dt;
    est.update(reading_at(t), dt);
    const BodyState& s = est.state();
    ASSERT_NEAR(s.theta, heading_at(t), 1e-12) << t;  // unwrapped, not wrapped to (-pi, pi]
    ASSERT_NEAR(s.p_WM.x(), reading_at(t).p_WM.x(), 1e-15);
    ASSERT_NEAR(s.v_x, 0.0, 1e-12);
    ASSERT_NEAR(s.v_y, v0 + a * t, 1e-12);
    ASSERT_NEAR(s.v_theta, l * (w + alpha * t), 1e-12);
    // Differences of linear velocities: the accelerations exactly, up to rounding.
    ASSERT_NEAR(s.a_y, a, 1e-9);
    ASSERT_NEAR(s.a_theta, l * alpha, 1e-9);
  }
  EXPECT_GT(heading_at(20.0), 4.0 * std::numbers::pi);
}

TEST(Estimator, RejectsABadScaleOrNoise) {
  SensorNoise noise;
  EXPECT_THROW(Estimator(noise, 0.0, reading_at(0.0), BodyState{}), std::invalid_argument);
  noise.gyro = -1.0;
  EXPECT_THROW(Estimator(noise, l, reading_at(0.0), BodyState{}), std::invalid_argument);
}

}  // namespace
}  // namespace skidpad

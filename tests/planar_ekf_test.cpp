// The EKF's maths: Jacobians against central differences (property test over random states),
// the transition against exact kinematics, updates and the Mahalanobis gate.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "skidpad/core/frames.hpp"
#include "skidpad/core/reference.hpp"
#include "skidpad/estimation/planar_ekf.hpp"

namespace skidpad {
namespace {

EkfModel model(SkidModel skid) {
  EkfModel m;
  m.skid = skid;
  m.fix_arm = {0.1, -0.2};
  return m;
}

EkfState random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  EkfState x;
  x << 5 * u(rng), 5 * u(rng), 3 * u(rng), 0.05 * u(rng), 2.0 * u(rng), 0.01 * u(rng),
      0.1 * u(rng), 0.02 * u(rng);
  return x;
}

TEST(PlanarEkf, TransitionJacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (SkidModel skid : {SkidModel::skid, SkidModel::random_walk}) {
    const EkfModel m = model(skid);
    for (int trial = 0; trial < 50; ++trial) {
      const EkfState x = random_state(rng);
      const ImuInput in{1.0 * u(rng), 2.0 * u(rng)};
      for (double dt : {1e-3, 5e-3}) {
        const EkfCov F = ekf_transition_jacobian(m, x, in, dt);
        for (int j = 0; j < ekf_dim; ++j) {
          const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
          EkfState xp = x, xm = x;
          xp[j] += h, xm[j] -= h;
          const EkfState fd =
              (ekf_transition(m, xp, in, dt) - ekf_transition(m, xm, in, dt)) / (2 * h);
          for (int i = 0; i < ekf_dim; ++i)
            EXPECT_NEAR(F(i, j), fd[i], 1e-6 * std::max(1.0, std::abs(fd[i])))
                << "F(" << i << "," << j << ") trial " << trial << " dt " << dt;
        }
      }
    }
  }
}

TEST(PlanarEkf, FixJacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(9);
  const EkfModel m = model(SkidModel::skid);
  for (int trial = 0; trial < 20; ++trial) {
    const EkfState x = random_state(rng);
    const auto H = fix_position_jacobian(m, x);
    for (int j = 0; j < ekf_dim; ++j) {
      EkfState xp = x, xm = x;
      xp[j] += 1e-6, xm[j] -= 1e-6;
      const Eigen::Vector2d fd = (fix_position(m, xp) - fix_position(m, xm)) / 2e-6;
      EXPECT_NEAR(H(0, j), fd.x(), 1e-8);
      EXPECT_NEAR(H(1, j), fd.y(), 1e-8);
    }
  }
}

// Steady turning with the skid of (6): the mean propagation follows the exact circle of N
// (yaw rate omega, speed v_y, skid v_x at (6)'s equilibrium) and the skid matches core's
// skid_step for the same step.
TEST(PlanarEkf, TransitionFollowsTheCircleAndTheSkidEquation) {
  EkfModel m = model(SkidModel::skid);
  const double omega = 0.5, v_y = 1.5, dt = 1e-3;  // [rad/s], [m/s], [s]
  RobotParams robot;
  robot.Gx = m.Gx, robot.eps = m.eps, robot.m = m.m, robot.l = m.l;
  EkfState x = EkfState::Zero();
  x[4] = v_y;
  for (int i = 0; i < 5; ++i) x[3] = skid_step(robot, x[3], v_y, m.l * omega, 1.0);  // (6) settled
  EXPECT_NEAR(ekf_transition(m, x, {omega, 0.0}, dt)[3],
              skid_step(robot, x[3], v_y, m.l * omega, dt), 1e-15);
  const Eigen::Vector2d p_N0 = x.head<2>() - m.d * e_l(x[2]);
  const ImuInput in{omega, omega * x[3]};  // accel_y = dv_y/dt + omega v_x with dv_y/dt = 0
  const int steps = 4000;
  for (int k = 0; k < steps; ++k) x = ekf_transition(m, x, in, dt);
  // The exact motion of N under constant body velocities (v_x, v_y) and yaw rate omega.
  const double T = steps * dt, th = omega * T;
  const double vx = x[3];
  const Eigen::Vector2d p_N = p_N0 + (vx * Eigen::Vector2d(std::sin(th), 1.0 - std::cos(th)) +
                                      v_y * Eigen::Vector2d(std::cos(th) - 1.0, std::sin(th))) /
                                         omega;
  const Eigen::Vector2d p_M = p_N + m.d * e_l(th);
  EXPECT_NEAR(x[2], th, 1e-12);
  EXPECT_NEAR((x.head<2>() - p_M).norm(), 0.0, 1e-6);
  EXPECT_NEAR(x[4], v_y, 1e-12);
}

TEST(PlanarEkf, FixUpdateShrinksCovarianceAndGateRejectsOutliers) {
  const EkfModel m = model(SkidModel::skid);
  const EkfState x0 = EkfState::Zero();
  const EkfCov P0 = EkfCov::Identity() * 0.01;
  PlanarEkf ekf(m, EkfProcessNoise{}, 0.999, x0, P0);
  const Eigen::Vector2d truth = fix_position(m, x0);
  EXPECT_TRUE(ekf.update_fix(truth + Eigen::Vector2d(0.05, -0.02), 0.02, 0.0, 0.0));
  EXPECT_LT(ekf.P()(0, 0), P0(0, 0));
  EXPECT_LT(ekf.P()(1, 1), P0(1, 1));
  EXPECT_NEAR((ekf.P() - ekf.P().transpose()).norm(), 0.0, 1e-15);
  const EkfState after = ekf.x();
  // 10 m off with sigma 2 cm and P ~ 0.1 m: far outside the 99.9% gate.
  EXPECT_FALSE(ekf.update_fix(truth + Eigen::Vector2d(10.0, 0.0), 0.02, 0.0, 0.0));
  EXPECT_EQ(ekf.x(), after);
  // The heading update wraps its innovation: a heading of 2 pi - 0.01 is 0.01 away from 0.
  PlanarEkf h(m, EkfProcessNoise{}, 0.999, x0, P0);
  EXPECT_TRUE(h.update_fix(truth, 0.02, 2.0 * std::numbers::pi - 0.01, 0.01));
  EXPECT_LT(h.x()[2], 0.0);
  EXPECT_GT(h.x()[2], -0.01);
}

// A gate reset: M goes where the fix says (less the lever arm), with the fix's covariance plus
// the arm's share of the heading's; the heading and velocities are kept, their one-sigma
// raised to the floors given; the reset states lose their correlation with the others except
// through the heading. A heading fix replaces the heading (wrapped to the nearest turn).
TEST(PlanarEkf, GateResetPutsThePositionOnTheFixWithItsCovariance) {
  const EkfModel m = model(SkidModel::skid);
  std::mt19937_64 rng(3);
  const EkfState x0 = random_state(rng);
  EkfCov A = EkfCov::Random();
  const EkfCov P0 = A * A.transpose() * 1e-4 + EkfCov::Identity() * 1e-6;  // correlated
  PlanarEkf ekf(m, EkfProcessNoise{}, 0.9999, x0, P0);
  const Eigen::Vector2d fix = fix_position(m, x0) + Eigen::Vector2d(3.0, -2.0);
  ekf.reset_to_fix(fix, 0.02, 0.0, 0.0, 0.05, 0.5);
  const EkfState& x = ekf.x();
  const EkfCov& P = ekf.P();
  EXPECT_LT((fix_position(m, x) - fix).norm(), 1e-12);
  EXPECT_EQ(x.tail<6>(), x0.tail<6>());  // heading, velocities, biases, scale kept
  EXPECT_NEAR(P(2, 2), std::max(P0(2, 2), 0.05 * 0.05), 1e-15);
  EXPECT_NEAR(P(3, 3), 0.25, 1e-15);
  EXPECT_NEAR(P(4, 4), 0.25, 1e-15);
  const Eigen::Vector2d J = fix_position_jacobian(m, x).col(2);
  const Eigen::Matrix2d Ppp = 0.02 * 0.02 * Eigen::Matrix2d::Identity() + P(2, 2) * J * J.transpose();
  EXPECT_LT((P.topLeftCorner<2, 2>() - Ppp).norm(), 1e-15);
  for (int k = 2; k < ekf_dim; ++k)  // the position's error is the fix's less J times theta's
    EXPECT_LT((P.block<2, 1>(0, k) + J * P(2, k)).norm(), 1e-15) << k;
  EXPECT_EQ(P, P.transpose());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<EkfCov>(P).eigenvalues().minCoeff(), 0.0);
  // The covariance says where the fix's site is: its predicted one-sigma is the fix's.
  const Eigen::Matrix<double, 2, ekf_dim> H = fix_position_jacobian(m, x);
  EXPECT_LT((H * P * H.transpose() - 0.02 * 0.02 * Eigen::Matrix2d::Identity()).norm(), 1e-15);

  PlanarEkf h(m, EkfProcessNoise{}, 0.9999, x0, P0);
  h.reset_to_fix(fix, 0.02, x0[2] + 2.0 * std::numbers::pi + 0.3, 0.01, 0.05, 0.5);
  EXPECT_NEAR(h.x()[2], x0[2] + 0.3, 1e-12);
  EXPECT_NEAR(h.P()(2, 2), 1e-4, 1e-18);
  for (int k = 3; k < ekf_dim; ++k) EXPECT_EQ(h.P()(2, k), 0.0) << k;
  EXPECT_LT((fix_position(m, h.x()) - fix).norm(), 1e-12);
}

// Slide mode: v_x is a random walk (no pull towards the skid of (6)) with the given density.
TEST(PlanarEkf, SlideModeMakesTheSkidARandomWalk) {
  const EkfModel m = model(SkidModel::skid);
  EkfState x0 = EkfState::Zero();
  x0[3] = 0.5, x0[4] = 2.0;  // sliding 0.5 m/s sideways at 2 m/s
  PlanarEkf grip(m, EkfProcessNoise{}, 0.9999, x0, EkfCov::Identity() * 1e-4), slide = grip;
  slide.set_slide(2.0);
  EXPECT_TRUE(slide.sliding());
  const ImuInput u{1.0, 0.0};
  for (int k = 0; k < 100; ++k) grip.predict(u, 5e-3), slide.predict(u, 5e-3);
  EXPECT_LT(grip.x()[3], 0.05);  // (6) pulls it to the gripping skid in ~10 ms
  EXPECT_EQ(slide.x()[3], 0.5);
  EXPECT_NEAR(slide.P()(3, 3), 1e-4 + 4.0 * 0.5, 1e-9);  // density^2 t
  slide.set_slide(0.0);
  EXPECT_FALSE(slide.sliding());
}

TEST(PlanarEkf, EncodersObserveTheForwardSpeedAndTheGyroBias) {
  const EkfModel m = model(SkidModel::skid);
  EkfCov P0 = EkfCov::Identity() * 1e-4;
  P0(5, 5) = 1e-4;  // gyro bias sigma 0.01 rad/s
  PlanarEkf ekf(m, EkfProcessNoise{}, 0.9999, EkfState::Zero(), P0);
  const double bias = 0.005;  // the true gyro bias [rad/s]; the robot stands still
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * 1e-6;
  for (int k = 0; k < 2000; ++k) {
    const ImuInput u{bias, 0.0};
    ekf.predict(u, 1e-3);
    ekf.update_encoders({0.0, 0.0}, R, u);
  }
  EXPECT_NEAR(ekf.x()[5], bias, 1e-4);
  EXPECT_NEAR(ekf.x()[4], 0.0, 1e-3);
}

}  // namespace
}  // namespace skidpad

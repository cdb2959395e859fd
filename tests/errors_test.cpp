// The error model (5) against the absolute plant, and the coefficients p1, p2, p3.
#include "skidpad/core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "skidpad/core/frames.hpp"
#include "skidpad/plant/paper_plant.hpp"

namespace skidpad {
namespace {

// Check 1 of model.md: errors computed from an absolute simulation, differentiated by
// central differences, match the first three lines of (5).
TEST(ErrorModel, MatchesNumericalDerivativesOfAbsoluteSimulation) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const RobotParams robot;
  constexpr double h = 1e-5;   // integration step [s]
  constexpr double T = 0.5;    // simulated time per case [s]
  for (int trial = 0; trial < 6; ++trial) {
    ReferenceSpec spec;
    spec.v_yr = SinusoidProfile{1.0 + 0.5 * u(rng), 0.3 * u(rng), 2.0 + u(rng), u(rng)};
    spec.v_thetar = SinusoidProfile{0.5 * u(rng), 0.4 * u(rng), 3.0 + u(rng), u(rng)};
    spec.theta_r0 = u(rng);
    spec.v_xr0 = 0.05 * u(rng);
    const ReferenceTrajectory ref(spec, robot, T, h);

    BodyState init;
    init.p_WM = {0.5 * u(rng), 0.5 * u(rng)};
    init.theta = spec.theta_r0 + u(rng);
    init.v_x = 0.05 * u(rng);
    init.v_y = 1.0 + 0.5 * u(rng);
    init.v_theta = 0.5 * u(rng);
    PaperPlant plant(robot, init, h);
    // Smooth inputs: jerks as sinusoids of random amplitude, frequency and phase.
    const double A1 = 3 * u(rng), A2 = 3 * u(rng), f1 = 2 + u(rng), f2 = 3 + u(rng);

    std::vector<TrackingErrors> e;
    std::vector<ErrorRates> rhs;
    for (std::size_t k = 0; k < ref.samples().size(); ++k) {
      const double t = static_cast<double>(k) * h;
      const BodyState b = plant.truth();
      e.push_back(tracking_errors(b, ref.samples()[k]));
      rhs.push_back(error_rates(robot, e.back(), ref.samples()[k]));
      plant.advance({CommandLevel::jerk, {A1 * std::sin(f1 * t), A2 * std::cos(f2 * t)}}, h);
    }
    double worst = 0.0;
    for (std::size_t k = 1; k + 1 < e.size(); ++k) {
      const double dx = (e[k + 1].x - e[k - 1].x) / (2 * h);
      const double dy = (e[k + 1].y - e[k - 1].y) / (2 * h);
      const double dth = (e[k + 1].theta - e[k - 1].theta) / (2 * h);
      worst = std::max({worst, std::abs(dx - rhs[k].x), std::abs(dy - rhs[k].y),
                        std::abs(dth - rhs[k].theta)});
    }
    std::printf("trial %d: worst residual %.3g\n", trial, worst);
    EXPECT_LT(worst, 1e-6) << "trial " << trial;  // measured: below 3e-8
  }
}

TEST(ErrorModel, ErrorsAreInTheRobotFrame) {
  ReferenceSample ref;
  ref.p_WMr = {1.0, 2.0};
  ref.theta_r = 0.3;
  BodyState b;
  b.theta = std::numbers::pi / 2;          // heading along -x
  b.p_WM = ref.p_WMr + Eigen::Vector2d(-0.5, 0.0);  // 0.5 m ahead of M_r along the heading
  const TrackingErrors e = tracking_errors(b, ref);
  EXPECT_NEAR(e.y, 0.5, 1e-12);
  EXPECT_NEAR(e.x, 0.0, 1e-12);
  EXPECT_NEAR(e.theta, std::numbers::pi / 2 - 0.3, 1e-12);
}

TEST(Coefficients, SeriesAgreeWithClosedFormsAndLimits) {
  EXPECT_DOUBLE_EQ(sinc(0.0), 1.0);
  EXPECT_DOUBLE_EQ(cosc(0.0), 0.0);
  EXPECT_DOUBLE_EQ(dsinc(0.0), 0.0);
  EXPECT_DOUBLE_EQ(dcosc(0.0), 0.5);
  // Either side of the switch to the series the two forms agree.
  for (double a : {0.0099999, 0.0100001, -0.0100001}) {
    EXPECT_NEAR(sinc(a), std::sin(a) / a, 1e-15);
    EXPECT_NEAR(cosc(a), (1 - std::cos(a)) / a, 1e-13);
  }
  // The derivatives match central differences of the functions.
  for (double a : {-2.0, -0.3, -1e-3, 0.0, 1e-6, 5e-3, 0.02, 1.5}) {
    const double h = 1e-5;
    EXPECT_NEAR(dsinc(a), (sinc(a + h) - sinc(a - h)) / (2 * h), 1e-9) << a;
    EXPECT_NEAR(dcosc(a), (cosc(a + h) - cosc(a - h)) / (2 * h), 1e-9) << a;
  }
}

TEST(Coefficients, P2P3ContinuousThroughZero) {
  const RobotParams robot;
  ReferenceSample ref;
  ref.v_xr = 0.01;
  ref.v_yr = 1.0;
  ref.v_thetar = 0.1;
  const ErrorCoefficients at0 = error_coefficients(robot, ref, 0.0);
  EXPECT_DOUBLE_EQ(at0.p1, 0.1);
  EXPECT_DOUBLE_EQ(at0.p2, -ref.v_yr);                                  // limit -v_yr
  EXPECT_DOUBLE_EQ(at0.p3, ref.v_xr - robot.d / robot.l * ref.v_thetar);  // limit v_xr - d/l v_thetar
  for (double a = -1e-2; a <= 1e-2; a += 1e-4) {
    const ErrorCoefficients c = error_coefficients(robot, ref, a);
    EXPECT_NEAR(c.p2, at0.p2, std::abs(a));  // |dp2/dtheta~| <= |A|/2 + |B|/3
    EXPECT_NEAR(c.p3, at0.p3, std::abs(a));
  }
}

TEST(Frames, WrapAngleIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi + 0.1), -std::numbers::pi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * std::numbers::pi, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -std::numbers::pi);
    EXPECT_LE(w, std::numbers::pi);
    EXPECT_NEAR(std::remainder(w - a, 2 * std::numbers::pi), 0.0, 1e-12);
  }
  // Inside (-pi, pi) the angle itself, bit for bit what std::remainder gives there.
  const double below_pi = std::nextafter(std::numbers::pi, 0.0);
  for (const double a : {below_pi, -below_pi, 1e-300, -0.0, 0.0, 3.0, -3.1})
    EXPECT_EQ(wrap_angle(a), std::remainder(a, 2 * std::numbers::pi)) << a;
  EXPECT_TRUE(std::signbit(wrap_angle(-0.0)));
  // e_l and e_t: theta = 0 drives along +y, lateral axis to the right.
  EXPECT_NEAR((e_l(0.0) - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((e_t(0.0) - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace skidpad

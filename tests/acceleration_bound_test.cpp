// controller.mu_design: commanded accelerations stay in the design friction's set, commands
// inside pass unchanged, the direction is kept, and the bounded law keeps its name and level.

#include "skidpad/control/acceleration_bound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "skidpad/control/kanayama.hpp"
#include "skidpad/control/sliding_mode_controllers.hpp"

namespace skidpad {
namespace {

TEST(AccelerationBound, CommandsInsidePassAndOutsideAreScaledOntoTheBoundary) {
  const AccelerationBound b{0.3};
  const double h = 0.5, l = 1.0;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d a(u(rng), u(rng));
    const double v = 0.2 * u(rng), omega = 0.1 * u(rng);
    const Eigen::Vector2d out = bound_acceleration(b, h, l, v, omega, a);
    const double A = std::sqrt(std::max(0.0, std::pow(0.3 * 9.81, 2) - std::pow(v * omega, 2)));
    const double demand = std::abs(a.x()) + h * std::abs(a.y()) / l;
    if (demand <= A) {
      EXPECT_EQ(out, a);
    } else {
      EXPECT_NEAR(std::abs(out.x()) + h * std::abs(out.y()) / l, A, 1e-12);
      EXPECT_NEAR(out.x() * a.y() - out.y() * a.x(), 0.0, 1e-9);  // same direction
      EXPECT_GE(out.dot(a), 0.0);
    }
  }
}

TEST(AccelerationBound, BoundedLawKeepsItsNameAndLevelAndRateLimitsSetPoints) {
  const RobotParams robot;
  AccelerationBounded c(std::make_unique<KanayamaController>(KanayamaGains{}, robot),
                        AccelerationBound{0.1}, 0.01, robot);
  EXPECT_EQ(c.name(), "kanayama");
  EXPECT_EQ(c.command_level(), CommandLevel::velocity);
  ControllerInput in;  // at rest, reference at 1 m/s: the set-point ramps at <= 0.981 m/s^2
  in.ref.v_yr = 1.0;
  double previous = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double v = c.step(in).command.u.x();
    EXPECT_NEAR(v - previous, 0.01 * 0.981, 1e-12);
    previous = v;
  }
}

TEST(AccelerationBound, Qc3sIntegratorHoldsOnceTheBoundCutsItsJerk) {
  // At rest with the reference at 1 m/s, qc3 ramps w~ by te alpha = 0.4 m/s^3 a sample. At
  // mu_design 0.01 the bound cuts the jerk once te |w~| (both channels' share) exceeds
  // 0.0981 m/s^2, at w~ = 4 here, before 9.8 at the latest: from then on its integrator
  // holds; alone it goes on to 40.
  const RobotParams robot;
  const std::array<Qc3Gains, 2> gains{};
  Qc3Controller alone(SlidingGains{}, gains, 0.01, robot);
  AccelerationBounded bounded(std::make_unique<Qc3Controller>(SlidingGains{}, gains, 0.01, robot),
                              AccelerationBound{0.01}, 0.01, robot);
  ControllerInput in;
  in.ref.v_yr = 1.0;
  double w_alone = 0.0, w_bounded = 0.0;
  std::vector<double> held;
  for (int k = 0; k < 100; ++k) {
    w_alone = alone.step(in).w_tilde.x();
    w_bounded = bounded.step(in).w_tilde.x();
    if (k >= 50) held.push_back(w_bounded);
  }
  EXPECT_NEAR(w_alone, 40.0, 1e-9);
  EXPECT_GT(w_bounded, 0.0);
  EXPECT_LT(w_bounded, 10.0);
  for (double w : held) EXPECT_EQ(w, w_bounded);
}

}  // namespace
}  // namespace skidpad

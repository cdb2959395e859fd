// Wheel-slip control on a single wheel against a Coulomb ground: I_w domega/dt = tau - r F,
// F = clamp(k_t sigma, -mu N, mu N), k_t = 400 N s/m (grip until the friction limit, then
// sliding), the wheel's share of mass m_w driven by F. Properties: a command within the grip passes
// untouched; a command that would spin the wheel is cut so the slip ratio stays within
// slip_max (traction) and likewise when braking (anti-lock); the band is no narrower than the
// speed measurement resolves; the gains are checked.

#include "skidpad/control/slip_control.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace skidpad {
namespace {

constexpr double r = 0.35, I_w = 0.13, m_w = 15.0, N = 100.0, dt = 1e-3;  // SI

struct Result {
  double peak_ratio = 0.0;     // max |sigma| / max(|r omega|, |v|) after 0.2 s [-]
  double final_speed = 0.0;    // [m/s]
  bool untouched = true;       // every applied torque equalled the command
};

// Both wheels identical (the controller runs two channels); torque `tau` held for 3 s from
// speed v0 [m/s] on ground of friction mu.
Result drive(double tau_cmd, double v0, double mu, bool control) {
  SlipControlGains g;
  SlipController slip(g, r, I_w);
  double v = v0, omega = v0 / r;
  Result out;
  for (int k = 0; k < 3000; ++k) {
    const double sigma = r * omega - v;
    Eigen::Vector2d tau(tau_cmd, tau_cmd);
    if (control) {
      tau = slip.limit(tau, {sigma, sigma}, {v, v}, dt);
      slip.record(tau, {sigma, sigma});
    }
    out.untouched = out.untouched && tau.x() == tau_cmd;
    const double F = std::clamp(400.0 * sigma, -mu * N, mu * N);  // ground force [N]
    omega += dt * (tau.x() - r * F) / I_w;
    v += dt * F / m_w;
    if (k >= 200)
      out.peak_ratio = std::max(out.peak_ratio, std::abs(r * omega - v) /
                                                    std::max({std::abs(r * omega), std::abs(v), 0.01}));
  }
  out.final_speed = v;
  return out;
}

TEST(SlipControl, GripCommandsPassAndSpinningIsHeldWithinTheBound) {
  // 3 N m on mu = 0.8 grips (r F = 3 N m < r mu N = 28 N m): untouched.
  const Result grip = drive(3.0, 1.0, 0.8, true);
  EXPECT_TRUE(grip.untouched);
  // 10 N m on ice (mu = 0.05, r mu N = 1.75 N m): without control the wheel spins up.
  const Result spin = drive(10.0, 1.0, 0.05, false);
  const Result held = drive(10.0, 1.0, 0.05, true);
  std::printf("ice: peak slip ratio %.3g without control, %.3g with; speed %.3g vs %.3g m/s\n",
              spin.peak_ratio, held.peak_ratio, spin.final_speed, held.final_speed);
  EXPECT_GT(spin.peak_ratio, 0.5);
  EXPECT_LE(held.peak_ratio, SlipControlGains{}.slip_max * 1.05);
  // Holding the slip at the bound keeps the full Coulomb force: the same speed-up.
  EXPECT_NEAR(held.final_speed, spin.final_speed, 0.02 * spin.final_speed);
}

TEST(SlipControl, BrakingIsHeldWithinTheBound) {
  const Result lock = drive(-10.0, 2.0, 0.05, false);
  const Result held = drive(-10.0, 2.0, 0.05, true);
  std::printf("braking on ice: peak slip ratio %.3g without control, %.3g with\n",
              lock.peak_ratio, held.peak_ratio);
  EXPECT_GT(lock.peak_ratio, 0.5);
  EXPECT_LE(held.peak_ratio, SlipControlGains{}.slip_max * 1.05);
}

// The band is never narrower than what the speed measurement resolves: at 0.05 m/s (band
// 2 cm/s from v_min) a seen slip rippling 2.6 cm/s at 10 Hz, as encoder quantisation reads at
// low speed, trims a gripping command; with the floor of 4096-count encoders behind a 60 rad/s
// observer (0.092 rad/s, 3.2 cm/s at the rim) it passes. Without the floor the band is as before.
TEST(SlipControl, TheBandIsNoNarrowerThanTheMeasurementResolves) {
  const SlipControlGains g;
  const double omega_res = 0.092, floor = r * omega_res;  // [rad/s], [m/s]
  EXPECT_EQ(g.band(0.05), g.slip_max * g.v_min);
  EXPECT_EQ(g.band(-1.5), g.slip_max * 1.5);
  EXPECT_EQ(g.band(0.05, floor), floor);
  EXPECT_EQ(g.band(1.5, floor), g.slip_max * 1.5);
  auto untouched = [&](double res) {
    SlipController slip(g, r, I_w, res);
    const double v = 0.05, tau = 1.0;  // [m/s], [N m]
    bool passed = true;
    for (int k = 0; k < 1000; ++k) {
      const double sigma = 0.026 * std::sin(2.0 * std::numbers::pi * 10.0 * dt * k);  // [m/s]
      const Eigen::Vector2d out = slip.limit({tau, tau}, {sigma, sigma}, {v, v}, dt);
      slip.record(out, {sigma, sigma});
      passed = passed && out.x() == tau;
    }
    return passed;
  };
  EXPECT_FALSE(untouched(0.0));
  EXPECT_TRUE(untouched(omega_res));
}

TEST(SlipControl, ValidateNamesTheKey) {
  EXPECT_NO_THROW(SlipControlGains{}.validate("mujoco.traction", dt));
  SlipControlGains g;
  g.phi = 0.005;  // dt k / phi = 4
  try {
    g.validate("mujoco.traction", dt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mujoco.traction.phi: dt k / phi < 2 violated", 0), 0u)
        << e.what();
  }
  g = {};
  g.slip_max = 1.5;
  EXPECT_THROW(g.validate("mujoco.traction", dt), std::invalid_argument);
}

}  // namespace
}  // namespace skidpad

// Wheel-slip control on a single wheel against a Coulomb ground: I_w domega/dt = tau - r F,
// F = clamp(k_t sigma, -mu N, mu N), k_t = 400 N s/m (grip until the friction limit, then
// sliding), the wheel's share of mass m_w driven by F. Properties: a command within the grip passes
// untouched; a command that would spin the wheel is cut so the slip ratio stays within
// slip_max (traction) and likewise when braking (anti-lock); the gains are checked.

#include "skidpad/control/slip_control.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The wheel-speed observer on a simulated wheel with a quantised encoder: convergence from a
// wrong start at the designed rate, no steady error under an unknown constant ground torque,
// speed errors far below the count-difference quantum, immediate response to torque, and at
// low speed an error up to (within) its speed_resolution.
#include "skidpad/estimation/wheel_observer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace skidpad {
namespace {

constexpr double dt = 0.001;                          // physics and encoder period [s]
constexpr double step = 2.0 * std::numbers::pi / 4096;  // one count [rad]

WheelObserverParams params(double bandwidth) { return {0.13, 0.01, bandwidth, dt, step}; }

// A wheel of the params' inertia and damping under torque tau and ground torque load [N m].
struct Wheel {
  double theta = 0.0, omega = 0.0;  // [rad], [rad/s]
  void advance(const WheelObserverParams& p, double tau, double load) {
    const double a = (tau - load - p.damping * omega) / p.I_w;
    theta += dt * omega + 0.5 * dt * dt * a;
    omega += dt * a;
  }
  long long counts() const { return static_cast<long long>(std::floor(theta / step)); }
};

TEST(WheelObserver, ConvergesAtTheDesignedRateWithoutSteadyErrorUnderAnUnknownLoad) {
  const WheelObserverParams p = params(60.0);
  Wheel w;
  w.omega = 5.0;
  WheelObserver o(p, w.counts(), 0.0);  // 5 rad/s wrong
  double worst_late = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const double tau = 2.0 + std::sin(0.01 * k), load = 1.5;  // load unknown to the observer
    w.advance(p, tau, load);
    o.predict(tau, dt);
    o.correct(w.counts());
    // Triple error pole at exp(-60 dt): after 12 / bandwidth the start error is down to
    // (1 + 12 + 12^2 / 2) e^-12 = 5e-4 of itself, plus the load's transient.
    if (k == 200) {
      EXPECT_LT(std::abs(o.speed() - w.omega), 0.05) << "after 12 / bandwidth";
    }
    if (k > 1000) worst_late = std::max(worst_late, std::abs(o.speed() - w.omega));
  }
  // The count-difference speed over 1 ms moves in steps of 1.53 rad/s; measured 0.036 rad/s.
  EXPECT_LT(worst_late, 0.05 * step / dt);
  EXPECT_NEAR(o.disturbance(), -1.5 / p.I_w, 0.05 * 1.5 / p.I_w);
}

TEST(WheelObserver, ATorqueStepShowsInTheSpeedAtOnce) {
  const WheelObserverParams p = params(60.0);
  Wheel w;
  WheelObserver o(p, w.counts(), 0.0);
  for (int k = 0; k < 500; ++k) {
    w.advance(p, 0.0, 0.0);
    o.predict(0.0, dt);
    o.correct(w.counts());
  }
  const double before = o.speed();
  w.advance(p, 10.0, 0.0);  // a free wheel spins up at 77 rad/s^2
  o.predict(10.0, dt);
  o.correct(w.counts());
  EXPECT_NEAR(o.speed() - before, 10.0 / p.I_w * dt, 0.1 * 10.0 / p.I_w * dt);
}

// Below a count per time constant the counts are a staircase that the observer follows: its
// speed error reaches a good part of speed_resolution (step x bandwidth, the floor of the
// slip band the traction control keeps on encoders, slip_control.hpp) and stays within it.
// Measured: 0.047 and 0.033 rad/s (0.51 and 0.36 of it).
TEST(WheelObserver, AtLowSpeedTheErrorReachesButStaysWithinTheResolution) {
  const WheelObserverParams p = params(60.0);
  const double resolution = speed_resolution(step, p.bandwidth);  // 0.092 rad/s
  for (const double speed : {0.02, 0.05}) {  // a count every 77 ms, 31 ms [rad/s]
    Wheel w;
    w.omega = speed;
    WheelObserver o(p, w.counts(), speed);
    const double tau = p.damping * speed;  // holds the speed, known to the observer [N m]
    double worst = 0.0;
    for (int k = 1; k <= 3000; ++k) {
      w.advance(p, tau, 0.0);
      o.predict(tau, dt);
      o.correct(w.counts());
      if (k > 500) worst = std::max(worst, std::abs(o.speed() - w.omega));
    }
    std::printf("speed %.3g rad/s: worst speed error %.3g rad/s, resolution %.3g\n", speed, worst,
                resolution);
    EXPECT_GT(worst, 0.2 * resolution) << speed;
    EXPECT_LT(worst, resolution) << speed;
  }
}

TEST(WheelObserver, HigherBandwidthConvergesFaster) {
  auto error_after = [](double bandwidth, int steps) {
    const WheelObserverParams p = params(bandwidth);
    Wheel w;
    w.omega = 3.0;
    WheelObserver o(p, w.counts(), 0.0);
    for (int k = 0; k < steps; ++k) {
      w.advance(p, 0.0, 0.0);
      o.predict(0.0, dt);
      o.correct(w.counts());
    }
    return std::abs(o.speed() - w.omega);
  };
  EXPECT_LT(error_after(120.0, 60), error_after(30.0, 60));
}

}  // namespace
}  // namespace skidpad

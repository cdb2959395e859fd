#pragma once
// A wheel's speed from its quantised encoder, for the 1 kHz torque map (traction control and
// the wheel-speed loop): a third-order tracking observer on the wheel angle with the applied
// torque as its input, the model-based angle tracking observer of motor drives (e.g.
// Harnefors & Nee, "A general algorithm for speed and position estimation of AC motors",
// IEEE TIE 47(1), 2000). A count difference over 1 ms of a 4096-count encoder moves in steps
// of 1.53 rad/s (0.54 m/s at the rim of a 0.35 m wheel), ten times the slip band the traction
// control keeps; this observer filters the quantisation while the torque term keeps the
// speed's response to a torque change immediate, so the traction law's one-step model holds.
//
// State: angle theta [rad], speed omega [rad/s], disturbance acceleration d [rad/s^2] (the
// ground's reaction torque over I_w, unknown, modelled constant). Every physics step dt:
//   theta += dt omega + dt^2/2 (a), omega += dt a,   a = (tau - c omega) / I_w + d.
// Every encoder period T: e = (counts + 1/2) step - theta (the middle of the count), and
// (theta, omega, d) += (l1, l2, l3) e with the gains that put the three poles of the
// estimation error at z = p = exp(-bandwidth T):
//   l1 = 1 - p^3,  l2 = 3 (1 - p)^2 (1 + p) / (2 T),  l3 = (1 - p)^3 / T^2.
// Plain maths, MuJoCo-free.

namespace skidpad {

struct WheelObserverParams {
  double I_w = 0.0;        // wheel spin inertia [kg m^2]
  double damping = 0.0;    // viscous damping c of the wheel joint [N m s/rad]
  double bandwidth = 0.0;  // error poles' rate [rad/s]
  double period = 0.0;     // encoder period T [s]
  double step = 0.0;       // one count [rad]
};

// The finest wheel speed the observer resolves [rad/s]: one count `step` [rad] over its time
// constant 1 / `bandwidth` [rad/s] (4096 counts, 60 rad/s: 0.092 rad/s, 3.2 cm/s at a 0.35 m
// rim). Below about a count per time constant the counts come as a staircase and the observer
// follows each step: its speed error reaches half of this (tests/wheel_observer_test.cpp), the
// slip the torque map sees (with the EKF's ground speed) all of it (3.3 cm/s on the tight
// circle's ramp, field).
double speed_resolution(double step, double bandwidth);

class WheelObserver {
 public:
  // Starts at the middle of count `counts0`, turning at omega0 [rad/s], no disturbance.
  WheelObserver(const WheelObserverParams& params, long long counts0, double omega0);

  void predict(double tau, double dt);  // torque tau [N m] applied over dt [s]
  void correct(long long counts);       // a new count, one encoder period after the last

  double angle() const { return theta_; }        // [rad]
  double speed() const { return omega_; }        // [rad/s]
  double disturbance() const { return d_; }      // [rad/s^2]

 private:
  WheelObserverParams p_;
  double l1_, l2_, l3_;
  double theta_, omega_, d_ = 0.0;
};

}  // namespace skidpad

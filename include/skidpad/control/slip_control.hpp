#pragma once
// Wheel-slip control (traction and anti-lock): a sliding mode on each wheel's slip velocity
// that keeps the slip ratio within a bound, after the sliding-mode slip control of
// Kachroo & Tomizuka (1996), "Chattering reduction and error convergence in the sliding-mode
// control of a class of nonlinear systems", IEEE TAC 41(7), and its ABS/TCS use. Plain maths:
// the MuJoCo plant calls it in its torque map every physics step.
//
// Per wheel: slip velocity sigma = r omega - v_g [m/s] (v_g the ground speed of the wheel
// centre along the heading, from the estimator), allowed band |sigma| <= b,
// b = max(slip_max max(|v_g|, v_min), r omega_res) [m/s]: the slip ratio
// sigma / max(|r omega|, |v_g|) stays within slip_max wherever the first term is the larger;
// the second, r times the finest wheel speed the measurement resolves (0 for exact speeds;
// 3.2 cm/s for 4096-count encoders and a 60 rad/s observer, the larger below 0.32 m/s at
// slip_max 0.1), keeps the law from acting on quantisation. Sliding variables
// s_up = sigma - b (spin) and s_low = sigma + b (lock).
// Wheel dynamics I_w domega/dt = tau - r F - c omega; with the ground force F and v_g's rate
// unchanged over one step dt, a torque tau gives
//   dsigma/dt(tau) = dsigma/dt|_measured + (r / I_w) (tau - tau_prev),
// so the law dsigma/dt = -k sat(s / phi) (reaching in finite time, then exponential inside
// the layer) is met by
//   tau_s = tau_prev - (I_w / r) (dsigma/dt|_measured + k sat(s / phi)),
// dsigma/dt|_measured = (sigma - sigma_prev) / dt. The applied torque is the command clamped
// to [tau_s(s_low), tau_s(s_up)]: inside the band both limits sit (I_w / r) k beyond the
// command's steady value and the command passes; at the band the limits take over. The
// sampled layer is stable for dt k / phi < 2 (checked).

#include <Eigen/Core>
#include <string_view>

namespace skidpad {

struct SlipControlGains {
  double slip_max = 0.1;  // bound on |slip ratio| [-]
  double k = 20.0;        // slip-velocity reaching rate [m/s^2]
  double phi = 0.05;      // boundary layer on s [m/s]
  double v_min = 0.2;     // speed floor of the band [m/s]

  // The band b [m/s] at ground speed v_g [m/s], no narrower than `resolved` [m/s].
  double band(double v_g, double resolved = 0.0) const;

  // Throws std::invalid_argument("<key>.<field>: ..."); dt the physics step [s].
  void validate(std::string_view key, double dt) const;
};

class SlipController {
 public:
  // r wheel radius [m], I_w spin inertia of one wheel [kg m^2], omega_res the finest wheel
  // speed the measured omega resolves [rad/s].
  SlipController(const SlipControlGains& gains, double r, double I_w, double omega_res = 0.0);

  // The torques (left, right) [N m] to apply instead of `tau` given each wheel's slip
  // velocity `sigma` and ground speed `v_g` [m/s] now, dt [s] after the previous call.
  // Call record() with what was finally applied.
  Eigen::Vector2d limit(const Eigen::Vector2d& tau, const Eigen::Vector2d& sigma,
                        const Eigen::Vector2d& v_g, double dt) const;
  void record(const Eigen::Vector2d& applied, const Eigen::Vector2d& sigma);

  double r() const { return r_; }      // [m]
  double I_w() const { return I_w_; }  // [kg m^2]

 private:
  SlipControlGains gains_;
  double r_, I_w_;  // [m], [kg m^2]
  double resolved_;  // r omega_res [m/s]
  Eigen::Vector2d tau_prev_ = Eigen::Vector2d::Zero();    // [N m]
  Eigen::Vector2d sigma_prev_ = Eigen::Vector2d::Zero();  // [m/s]
  bool started_ = false;
};

}  // namespace skidpad

#pragma once
// The cascade tracker: a kinematic outer law with an almost-global basin produces body-velocity
// references, an inner sliding mode on the velocity errors makes the robot follow them
// through the jerk-level input (docs/controllers.md, "cascade", gives the convergence
// argument).
//
// Outer law: Kanayama's rule (kanayama.hpp) on the posture of N, with bounded feedback terms
// and the reference's skid fed forward. Posture of N_r seen from N in the robot frame:
// e_x ahead, e_y to the left [m], e_theta = theta_r - theta [rad]; rho = sqrt(1 + e_x^2 + e_y^2):
//   v*     = v_r cos e_theta + v_xr sin e_theta + Kx e_x / rho                 [m/s]
//   omega* = omega_r + v_r (Ky e_y / rho + Ktheta sin e_theta)                   [rad/s]
// (v_r = v_yr, omega_r = v_thetar / l, v_xr the reference's lateral skid to the right.) With
// V = rho - 1 + (1 - cos e_theta) / Ky (radially unbounded; rho's 1 is 1 m^2) and
// v = v*, omega = omega*:
//   dV/dt = -Kx e_x^2 / rho^2 - v_r Ktheta sin^2 e_theta / Ky + e_y (v_x - v_xr cos e_theta) / rho,
// the last term the skid mismatch (zero once v_x = v_xr). Near zero this is Kanayama's law;
// far away the commands stay within |v* - v_r cos e_theta - v_xr sin e_theta| <= Kx and
// |omega* - omega_r| <= v_r (Ky + Ktheta).
//
// Posture rates (robot N: speed v, yaw rate omega, skid v_x to the right):
//   de_x/dt     = omega e_y + v_r cos e_theta + v_xr sin e_theta - v
//   de_y/dt     = -omega e_x + v_r sin e_theta - v_xr cos e_theta + v_x
//   de_theta/dt = omega_r - omega
// v*, omega* and their first two time derivatives are differentiated exactly along these with
// the measured accelerations (the skid's own rate dv_x/dt and d2v_xr/dt2 taken as zero: part
// of the inner law's perturbation).
//
// Inner law, per channel (1: v_y, 2: v_theta = l omega), on s = v - v* [m/s] with
// ds/dt = a - dv*/dt [m/s^2] from the model: s'' = w~ + phi, jerk u = w~ + d2v*/dt2 [m/s^3],
// w~ from twisting (9)-(10), twisting-implicit, qc3 or super-twisting.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "skidpad/control/controller.hpp"
#include "skidpad/control/kanayama.hpp"
#include "skidpad/control/qc3.hpp"
#include "skidpad/control/super_twisting.hpp"
#include "skidpad/control/twisting.hpp"
#include "skidpad/core/errors.hpp"
#include "skidpad/core/reference.hpp"
#include "skidpad/core/robot.hpp"

namespace skidpad {

enum class CascadeInner { twisting, twisting_implicit, qc3, super_twisting };

// The names of controller.cascade.inner, in the order of CascadeInner.
inline constexpr std::array<const char*, 4> cascade_inner_names = {
    "twisting", "twisting-implicit", "qc3", "super-twisting"};

struct CascadeGains {
  // Kx [1/s], Ky [1/m^2], Ktheta [1/m]; docs/controllers.md has the measurements behind them.
  KanayamaGains outer{2.0, 3.0, 3.0};
  CascadeInner inner = CascadeInner::twisting;
  // Twisting gains of the inner law (twisting, twisting-implicit) per channel [m/s^3].
  std::array<TwistingGains, 2> twisting = {TwistingGains{1.0, 16.0}, TwistingGains{1.0, 16.0}};

  // Throws std::invalid_argument("<key>.<field>: ...") (key "controller.cascade").
  void validate(std::string_view key) const;
};

// A body-velocity reference and its first two time derivatives, per channel
// (v_y [m/s], v_theta [m/s]).
struct VelocityReference {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();    // (v_y*, v_theta*) [m/s]
  Eigen::Vector2d dv = Eigen::Vector2d::Zero();   // their rates [m/s^2]
  Eigen::Vector2d ddv = Eigen::Vector2d::Zero();  // second derivatives [m/s^3]
};

// Kanayama's posture of N (e_x, e_y [m], e_theta [rad]) from skidpad's errors of M.
Eigen::Vector3d posture_of_N(const RobotParams& robot, const TrackingErrors& e);

// The outer law above at the measured state `body` and the reference sample.
VelocityReference cascade_outer(const KanayamaGains& g, const RobotParams& robot,
                                const BodyState& body, const ReferenceSample& ref);

class CascadeController final : public Controller {
 public:
  // qc3, super_twisting: the inner laws' gains when chosen; te the sampling period [s].
  CascadeController(const CascadeGains& gains, const std::array<Qc3Gains, 2>& qc3,
                    const std::array<SuperTwistingGains, 2>& super_twisting, double te,
                    const RobotParams& robot);
  std::string name() const override { return "cascade"; }

 private:
  ControllerOutput do_step(const ControllerInput& in) override;

  const CascadeGains gains_;
  const double te_;  // [s]
  const RobotParams robot_;
  std::optional<std::array<Qc3, 2>> qc3_;
  std::optional<std::array<SuperTwisting, 2>> super_twisting_;
  bool started_ = false;  // qc3's differentiators start from the first sample
  Eigen::Vector2d last_u_ = Eigen::Vector2d::Zero();  // the last command [m/s^3]
};

}  // namespace skidpad

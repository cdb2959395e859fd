#pragma once
// Controller choice and gains, as the scenario's [controller] section gives them.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "skidpad/control/acceleration_bound.hpp"
#include "skidpad/control/cascade.hpp"
#include "skidpad/control/controller.hpp"
#include "skidpad/control/kanayama.hpp"
#include "skidpad/control/qc3.hpp"
#include "skidpad/control/smc1.hpp"
#include "skidpad/control/super_twisting.hpp"
#include "skidpad/control/twisting.hpp"
#include "skidpad/core/robot.hpp"
#include "skidpad/core/sliding.hpp"

namespace skidpad {

// How the twisting law learns the sign of ds/dt.
enum class SdotSource {
  model,    // from the state, differentiating (7), (8) along (5)
  sampled,  // from s(k) - s(k-1) ("sampled twisting")
};

// The controller types make_controller knows.
inline constexpr std::array<const char*, 7> controller_types = {
    "twisting", "twisting-implicit", "qc3", "super-twisting", "smc1", "kanayama", "cascade"};

// Limits of controller.te [s]: below min_te counters and logs overflow, above max_te the
// sampled laws make no sense for these robots.
inline constexpr double min_te = 1e-6, max_te = 1.0;

struct ControllerConfig {
  std::string type = "twisting";  // one of controller_types
  double te = 0.01;               // sampling period [s], in [min_te, max_te]
  SlidingGains sliding;           // lambda1, lambda2, lambda3 of (7), (8)
  TwistingGains twisting1{1.0, 16.0};  // lambda_m1, lambda_M1
  TwistingGains twisting2{1.0, 17.0};  // lambda_m2, lambda_M2
  std::optional<double> K1, K2;   // bounds on |phi_1|, |phi_2| [m/s^3], when stated
  SdotSource sdot = SdotSource::model;
  // Gains of the other laws, one per channel (1: s1, v_y; 2: s2, v_theta).
  std::array<Qc3Gains, 2> qc3;                   // [controller.qc3] alpha, L
  std::array<double, 2> qc3_C = {0.0, 0.0};      // stated bounds on |dphi_i/dt| [m/s^4], 0: none
  std::array<SuperTwistingGains, 2> super_twisting;  // [controller.super_twisting] c, L, k1, k2
  std::array<Smc1Gains, 2> smc1;                 // [controller.smc1] c, k, phi
  std::array<double, 2> smc1_K = {0.0, 0.0};     // stated bounds on |phi_i| [m/s^3], 0: none
  KanayamaGains kanayama;                        // [controller.kanayama] Kx, Ky, Ktheta
  CascadeGains cascade;  // [controller.cascade] Kx, Ky, Ktheta, inner, lambda_m, lambda_M
  // controller.mu_design: bounds the accelerations of any law's commands (unset: no bound).
  std::optional<AccelerationBound> mu_design;

  // Throws std::invalid_argument("controller.<key>: ...") for an unknown type, or a bad
  // gain or violated inequality of the chosen type.
  void validate() const;
  // The same checks for the gains of `law` (a controller_types entry), whatever type says.
  void validate_as(const std::string& law) const;
};

std::unique_ptr<Controller> make_controller(const ControllerConfig& config,
                                            const RobotParams& robot);

}  // namespace skidpad

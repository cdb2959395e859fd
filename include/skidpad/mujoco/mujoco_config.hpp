#pragma once
// The [mujoco] section: the MJCF model, its contact parameters, the friction map and the
// wheel drives. Plain data: this header does not include MuJoCo.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/control/slip_control.hpp"

namespace skidpad {

enum class ConeType { pyramidal, elliptic };
enum class PatchShape {
  rectangle,  // centre (x, y), length along e_l(theta), width along e_t(theta)
  disc,       // centre (x, y), radius
  split,      // a rectangle whose left half (-e_t side) has mu and right half mu_right
};

// A region of the ground with its own wheel-ground friction. Later patches in the list
// cover earlier ones; outside every patch the ground has MujocoConfig::mu.
struct FrictionPatch {
  PatchShape shape = PatchShape::rectangle;
  double x = 0.0, y = 0.0;  // centre, world frame [m]
  double theta = 0.0;       // orientation: the patch's length runs along e_l(theta) [rad]
  double length = 1.0;      // extent along e_l(theta) [m] (rectangle, split)
  double width = 1.0;       // extent along e_t(theta) [m] (rectangle, split)
  double radius = 0.5;      // [m] (disc)
  double mu = 0.05;         // sliding friction inside; for split, its left half [-]
  double mu_right = 0.05;   // sliding friction of a split patch's right half [-]

  // key: "mujoco.patches[i]". Throws std::invalid_argument("<key>.<field>: problem (value)").
  void validate(const std::string& key) const;
  bool contains(double px, double py) const;       // (px, py) world [m]
  double mu_at(double px, double py) const;        // friction at a point inside [-]
};

// Standard deviations of the noise the estimator adds to each sensor reading (0 = exact);
// scenario keys mujoco.noise_<field>.
struct SensorNoise {
  double position = 0.0;  // framepos of M, each axis [m]
  double angle = 0.0;     // heading from framequat of M [rad]
  double velocity = 0.0;  // velocimeter at N, each axis [m/s]
  double gyro = 0.0;      // gyro, each axis [rad/s]
  double wheel = 0.0;     // jointvel of each wheel [rad/s]
  std::uint64_t seed = 1;  // of the noise generator
};

inline constexpr int max_noslip_iterations = 1000;  // MuJoCo's default is 0, typical 0-10

struct MujocoConfig {
  std::string model = "models/unicycle.xml";  // MJCF file; relative: to the working
                                              // directory, else to the source tree
  double timestep = 1e-3;   // MuJoCo step [s]; must divide controller.te
  // Wheel-ground contact (the wheels have the highest priority, so these decide).
  double mu = 0.8;              // sliding friction outside every patch [-]
  double mu_torsional = 0.0;    // torsional friction [m]; > 0 turns on condim 4
  double mu_rolling = 0.0;      // rolling friction [m]; > 0 turns on condim 6
  std::array<double, 2> solref = {0.02, 1.0};  // time constant [s], damping ratio [-]
  std::array<double, 5> solimp = {0.9, 0.95, 0.001, 0.5, 2.0};  // d0, dwidth, width [m],
                                                                 // midpoint, power [-]
  ConeType cone = ConeType::elliptic;
  double impratio = 10.0;       // friction-to-normal impedance ratio [-], >= 1
  int noslip_iterations = 0;    // noslip solver iterations [-], in [0, max_noslip_iterations]
  // Ground slope: gravity is tilted, the floor stays the world's z = 0 plane, so the
  // robot's planar kinematics are unchanged and only the load shifts.
  double slope = 0.0;           // inclination of the ground [rad], in [0, pi/3]
  double slope_direction = 0.0;  // downhill direction, from world +x towards +y [rad]
  std::vector<FrictionPatch> patches;
  // Wheel drives.
  double torque_limit = 20.0;   // |wheel torque| limit [N m]
  double wheel_kp = 10.0;       // velocity level: PI proportional gain [N m s/rad]
  double wheel_ki = 50.0;       // velocity level: PI integral gain [N m/rad]
  SensorNoise noise;
  // [mujoco.traction]: wheel-slip control in the torque map (control/slip_control.hpp).
  // enabled unset: on for controller.type = "cascade", off otherwise (resolved by make_plant).
  std::optional<bool> traction;
  SlipControlGains traction_gains;  // mujoco.traction.slip_max, k, phi, v_min

  // Throws std::invalid_argument("mujoco.<key>: problem (value)") for the first bad value.
  void validate() const;
  // Wheel-ground sliding friction at the world point (px, py) [m] [-].
  double mu_at(double px, double py) const;
};

}  // namespace skidpad

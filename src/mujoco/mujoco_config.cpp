#include "skidpad/mujoco/mujoco_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "skidpad/core/checks.hpp"

namespace skidpad {
namespace {

// (px, py) - centre in the patch's axes: (along e_t(theta), along e_l(theta)) [m].
std::pair<double, double> local(const FrictionPatch& p, double px, double py) {
  const double dx = px - p.x, dy = py - p.y;
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace

void FrictionPatch::validate(const std::string& key) const {
  require_finite(key + ".x", x);
  require_finite(key + ".y", y);
  require_finite(key + ".theta", theta);
  if (shape == PatchShape::disc) {
    require_positive(key + ".radius", radius);
  } else {
    require_positive(key + ".length", length);
    require_positive(key + ".width", width);
  }
  require_non_negative(key + ".mu", mu);
  if (shape == PatchShape::split) require_non_negative(key + ".mu_right", mu_right);
}

bool FrictionPatch::contains(double px, double py) const {
  // Far outside along x or y: out, as the tests below would say (hypot is at least either
  // leg; a rectangle lies within half its diagonal of its centre, < length + width), cheaply.
  const double far = std::max(std::abs(px - x), std::abs(py - y));  // [m]
  if (shape == PatchShape::disc) return far <= radius && std::hypot(px - x, py - y) <= radius;
  if (far > length + width) return false;
  const auto [t, l] = local(*this, px, py);
  return std::abs(l) <= 0.5 * length && std::abs(t) <= 0.5 * width;
}

double FrictionPatch::mu_at(double px, double py) const {
  if (shape != PatchShape::split) return mu;
  return local(*this, px, py).first < 0.0 ? mu : mu_right;
}

void MujocoConfig::validate() const {
  if (model.empty()) throw std::invalid_argument("mujoco.model: must name an MJCF file ()");
  require_positive("mujoco.timestep", timestep);
  require_non_negative("mujoco.mu", mu);
  require_non_negative("mujoco.mu_torsional", mu_torsional);
  require_non_negative("mujoco.mu_rolling", mu_rolling);
  require_positive("mujoco.solref[0]", solref[0]);
  require_positive("mujoco.solref[1]", solref[1]);
  for (int i : {0, 1}) {
    const double v = solimp[static_cast<std::size_t>(i)];
    if (!(v > 0.0 && v < 1.0)) fail_value("mujoco.solimp[" + std::to_string(i) + "]",
                                    "must be in (0, 1)", v);
  }
  if (!(solimp[0] <= solimp[1])) fail_value("mujoco.solimp[1]", "must be >= solimp[0]", solimp[1]);
  require_non_negative("mujoco.solimp[2]", solimp[2]);
  if (!(solimp[3] > 0.0 && solimp[3] < 1.0)) fail_value("mujoco.solimp[3]", "must be in (0, 1)",
                                                  solimp[3]);
  if (!(solimp[4] >= 1.0) || !std::isfinite(solimp[4]))
    fail_value("mujoco.solimp[4]", "must be finite and >= 1", solimp[4]);
  if (!(impratio >= 1.0) || !std::isfinite(impratio))
    fail_value("mujoco.impratio", "must be finite and >= 1", impratio);
  require_in("mujoco.noslip_iterations", noslip_iterations, 0, max_noslip_iterations);
  if (!(slope >= 0.0 && slope <= std::numbers::pi / 3.0))
    fail_value("mujoco.slope", "must be in [0, pi/3] rad", slope);
  require_finite("mujoco.slope_direction", slope_direction);
  for (std::size_t i = 0; i < patches.size(); ++i)
    patches[i].validate("mujoco.patches[" + std::to_string(i) + "]");
  require_positive("mujoco.torque_limit", torque_limit);
  require_non_negative("mujoco.wheel_kp", wheel_kp);
  require_non_negative("mujoco.wheel_ki", wheel_ki);
  require_non_negative("mujoco.noise_position", noise.position);
  require_non_negative("mujoco.noise_angle", noise.angle);
  require_non_negative("mujoco.noise_velocity", noise.velocity);
  require_non_negative("mujoco.noise_gyro", noise.gyro);
  require_non_negative("mujoco.noise_wheel", noise.wheel);
  traction_gains.validate("mujoco.traction", timestep);
}

double MujocoConfig::mu_at(double px, double py) const {
  for (auto it = patches.rbegin(); it != patches.rend(); ++it)
    if (it->contains(px, py)) return it->mu_at(px, py);
  return mu;
}

}  // namespace skidpad

#include "skidpad/app/scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace skidpad {
namespace {

void require_positive(const char* key, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string(key) + ": must be finite and > 0 (" +
                                std::to_string(value) + ")");
}

void require_finite(const char* key, double value) {
  if (!std::isfinite(value))
    throw std::invalid_argument(std::string(key) + ": must be finite (" + std::to_string(value) +
                                ")");
}

// a divides b to within rounding: b / a is a whole number.
bool divides(double a, double b) {
  const double q = b / a;
  return std::abs(q - std::round(q)) < 1e-9 * std::max(1.0, q);
}

}  // namespace

void Scenario::validate() const {
  robot.validate();
  skidpad::validate(reference.v_yr, "reference.v_yr");
  skidpad::validate(reference.v_thetar, "reference.v_thetar");
  require_finite("reference.x0", reference.p_WMr0.x());
  require_finite("reference.y0", reference.p_WMr0.y());
  require_finite("reference.theta0", reference.theta_r0);
  require_finite("reference.v_xr0", reference.v_xr0);
  const std::pair<const char*, double> init[] = {
      {"initial.x", initial.p_WM.x()}, {"initial.y", initial.p_WM.y()},
      {"initial.theta", initial.theta}, {"initial.v_x", initial.v_x},
      {"initial.v_y", initial.v_y},     {"initial.v_theta", initial.v_theta},
      {"initial.a_y", initial.a_y},     {"initial.a_theta", initial.a_theta}};
  for (const auto& [key, value] : init) require_finite(key, value);
  controller.validate();
  require_positive("simulation.duration", simulation.duration);
  require_positive("simulation.step", simulation.step);
  if (simulation.plant == PlantKind::paper && !divides(simulation.step, controller.te))
    throw std::invalid_argument("simulation.step: must divide controller.te (step = " +
                                std::to_string(simulation.step) +
                                ", te = " + std::to_string(controller.te) + ")");
  if (simulation.plant == PlantKind::mujoco) mujoco.validate();
  if (simulation.plant == PlantKind::paper && sensors.profile != SensorProfile::oracle)
    throw std::invalid_argument(std::string("sensors.profile: \"") + profile_name(sensors.profile) +
                                "\" needs the MuJoCo plant (the paper's plant has no sensors)");
  sensors.validate();
  estimator.validate(sensors);
  nominal.validate();
  if (simulation.plant == PlantKind::mujoco && !divides(mujoco.timestep, controller.te))
    throw std::invalid_argument("mujoco.timestep: must divide controller.te (timestep = " +
                                std::to_string(mujoco.timestep) +
                                ", te = " + std::to_string(controller.te) + ")");
  if (!(metrics.settle_time >= 0.0) || !std::isfinite(metrics.settle_time))
    throw std::invalid_argument("metrics.settle_time: must be finite and >= 0 (" +
                                std::to_string(metrics.settle_time) + ")");
  require_positive("metrics.tol_pos", metrics.tol_pos);
  render.validate();
  require_positive("metrics.tol_theta", metrics.tol_theta);
  require_positive("metrics.tol_lost", metrics.tol_lost);
  require_positive("metrics.runaway_pos", metrics.runaway_pos);
  require_positive("metrics.runaway_speed", metrics.runaway_speed);
}

}  // namespace skidpad

#include "skidpad/app/scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skidpad/core/checks.hpp"

namespace skidpad {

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
  require_in("simulation.duration", simulation.duration, 0.0, max_duration, "s");
  if (simulation.duration / controller.te > max_periods)
    throw std::invalid_argument(
        "simulation.duration: " + number_text(simulation.duration) + " s is " +
        number_text(simulation.duration / controller.te) + " periods of controller.te = " +
        number_text(controller.te) + " s; at most " + number_text(max_periods) +
        " (the log holds a row each)");
  require_positive("simulation.step", simulation.step);
  require_in("simulation.step", simulation.step, min_step, max_te, "s");
  if (simulation.plant == PlantKind::paper)
    require_divides("simulation.step", simulation.step, "controller.te", controller.te);
  if (simulation.plant == PlantKind::mujoco) {
    mujoco.validate();
    require_in("mujoco.timestep", mujoco.timestep, min_step, max_te, "s");
    require_divides("mujoco.timestep", mujoco.timestep, "controller.te", controller.te);
  }
  if (simulation.plant == PlantKind::paper && sensors.profile != SensorProfile::oracle)
    throw std::invalid_argument(std::string("sensors.profile: \"") + profile_name(sensors.profile) +
                                "\" needs the MuJoCo plant (the paper's plant has no sensors)");
  sensors.validate();
  estimator.validate(sensors);
  nominal.validate();
  require_non_negative("metrics.settle_time", metrics.settle_time);
  require_positive("metrics.tol_pos", metrics.tol_pos);
  render.validate();
  require_positive("metrics.tol_theta", metrics.tol_theta);
  require_positive("metrics.tol_lost", metrics.tol_lost);
  require_positive("metrics.runaway_pos", metrics.runaway_pos);
  require_positive("metrics.runaway_speed", metrics.runaway_speed);
}

}  // namespace skidpad

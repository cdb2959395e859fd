#pragma once
// A scenario: everything one run needs, as plain structs with in-class defaults.
// Parsed from TOML by scenario_io; validated here.

#include <optional>
#include <string>

#include "skidpad/control/controller_config.hpp"
#include "skidpad/control/nominal_model.hpp"
#include "skidpad/core/body_state.hpp"
#include "skidpad/core/reference.hpp"
#include "skidpad/core/robot.hpp"
#include "skidpad/estimation/estimator_config.hpp"
#include "skidpad/estimation/sensors_config.hpp"
#include "skidpad/mujoco/mujoco_config.hpp"
#include "skidpad/render/render_config.hpp"

namespace skidpad {

enum class PlantKind { paper, mujoco };

// Limits of a run (README "Limits"): the log holds one row per controller period, so a run
// has at most max_periods of them; steps below min_step overflow the step counters.
inline constexpr double max_duration = 86400.0;  // one simulated day [s]
inline constexpr double max_periods = 4e6;       // duration / controller.te [-]
inline constexpr double min_step = 1e-7;         // simulation.step and mujoco.timestep [s]

struct SimulationConfig {
  double duration = 20.0;     // simulated time [s], at most max_duration
  double step = 1e-4;         // paper plant's internal step [s], >= min_step; divides te
  PlantKind plant = PlantKind::paper;
};

struct MetricsConfig {
  double settle_time = 10.0;  // errors "after settling" are taken from this time on [s]
  double tol_pos = 0.01;      // tolerance ball on the position error of M [m]
  double tol_theta = 0.01;    // and on the heading error [rad]
  // The run's status (app/run_status.hpp): tracking is lost when the position error never
  // enters and stays within tol_lost (with tol_theta), or its RMS after settling is >= tol_lost.
  double tol_lost = 0.05;         // [m]
  // A run whose position error of M or speed of N passes these has run away: diverged.
  double runaway_pos = 1000.0;    // [m]
  double runaway_speed = 20.0;    // [m/s]
};

struct Scenario {
  std::string name;           // default: the file's stem
  RobotParams robot;
  ReferenceSpec reference;
  BodyState initial;          // initial robot state ([initial] x, y = p_WM)
  ControllerConfig controller;
  SimulationConfig simulation;
  MetricsConfig metrics;
  MujocoConfig mujoco;
  RenderConfig render;        // used by --render and render-frames
  SensorsConfig sensors;      // what the MuJoCo robot measures
  EstimatorConfig estimator;  // what turns it into the controller's state
  NominalScale nominal;       // the controller's and torque map's model of the robot

  // Throws std::invalid_argument("section.key: problem") for the first bad value.
  void validate() const;
};

}  // namespace skidpad

#pragma once
// One closed-loop run: a plant, a controller sampled every te with zero-order hold, the
// reference, and the log, handed row by row to a LogSink as the run goes.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "skidpad/app/run_log.hpp"
#include "skidpad/app/scenario.hpp"
#include "skidpad/plant/plant.hpp"

namespace skidpad {

// How the simulation ended: at its duration, or stopped because the state became non-finite
// or ran away (app/run_status.hpp classifies the run from there).
enum class RunStatus { ok, diverged };

// How a run ended, without its log.
struct RunOutcome {
  RunStatus status = RunStatus::ok;
  std::string failure;        // for diverged: what became non-finite or ran away, and when
  std::string controller;     // the controller's name
  double mu_req = 0.0;        // max |a| of M_r / g: the least friction the path needs [-]
  // The least friction for the reference's wheel forces (core/friction_limit.hpp), on plants
  // with wheel-ground friction [-].
  std::optional<double> mu_phys;
};

// A run with its whole log in memory.
struct RunResult : RunOutcome {
  RunLog log;
};

struct RunHooks {
  // Called once the plant and reference exist, before the first sample (attach a renderer),
  // with a stream of the run's reference from its first sample.
  std::function<void(Plant&, ReferenceStream)> on_start;
};

std::unique_ptr<Plant> make_plant(const Scenario& scenario);

// Runs the scenario to its duration, or until the state becomes non-finite or runs away
// (metrics.runaway_pos, runaway_speed): diverged; each logged sample goes to `sink` as it is
// made (nothing of the log is kept here).
RunOutcome simulate(const Scenario& scenario, LogSink& sink, const RunHooks& hooks = {});

// The same run with its log kept in memory.
RunResult simulate(const Scenario& scenario, const RunHooks& hooks = {});

// Both with a controller of the caller's own (a law written in C++ outside skidpad, or in
// Python) in place of scenario.controller's type; controller.te still sets the sampling.
RunOutcome simulate(const Scenario& scenario, Controller& controller, LogSink& sink,
                    const RunHooks& hooks = {});
RunResult simulate(const Scenario& scenario, Controller& controller, const RunHooks& hooks = {});

}  // namespace skidpad

#pragma once
// The one run-time choice of plant: the paper's model (5), (6) or MuJoCo contact physics.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "skidpad/control/controller.hpp"
#include "skidpad/core/body_state.hpp"
#include "skidpad/core/friction_limit.hpp"

namespace skidpad {

// Thrown by advance() when the physics gives up (a non-finite or exploding state); the run
// ends with status diverged.
struct PlantDiverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Plant {
 public:
  virtual ~Plant() = default;

  virtual double time() const = 0;        // simulated time [s]
  virtual BodyState measure() const = 0;  // what the controller sees (sensors, estimator)
  virtual BodyState truth() const = 0;    // the true state, for logs and metrics
  // Holds the command for `duration` [s] (a whole number of the plant's own steps).
  virtual void advance(const Command& command, double duration) = 0;
  // When the last advance() could not realise its jerk-level command (torque or traction
  // limit): the mean jerk it realised instead [m/s^3]; none when it met the command.
  virtual std::optional<Eigen::Vector2d> realised_jerk() const { return std::nullopt; }

  // Plant-specific log columns ("name_unit"), and their values now, in that order.
  virtual std::vector<std::string> extra_columns() const { return {}; }
  virtual void extra_values(std::vector<double>& out) const { (void)out; }
  // The support geometry that mu_phys needs, for plants with wheel-ground friction.
  virtual std::optional<SupportModel> support() const { return std::nullopt; }
};

}  // namespace skidpad

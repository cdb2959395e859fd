#pragma once
// A sweep's grid from the command line: value lists (ranges and comma lists), the friction
// axis and the other axes, their Cartesian product, groups and shard slices.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/app/number_text.hpp"

namespace skidpad {

// Limits of a sweep: values in one list, and points of the whole grid (one run each).
inline constexpr std::size_t max_list_values = 10'000;
inline constexpr double max_grid_points = 1e6;

// A list of values, each a TOML literal as `--set` takes it: "start:stop:count" (2 <= count <=
// max_list_values numbers from start to stop, both included, start < stop: start + i (stop -
// start) / (count - 1), each written as the shortest decimal within 1e-12 max(|start|, |stop|)
// of it, so 0:0.6:3 gives 0.3, not 0.30000000000000004) or a comma list "a,b,c" of
// distinct items, where commas inside [], {} or quotes belong to the item (so arrays and
// tables such as mujoco.patches can be listed). Numbers come back in shortest round-trip
// form ("30.0" -> "30"). `what`
// names the option in messages ("--mu", "--vary robot.m").
// Throws InputError("<what> <spec>: <problem>").
std::vector<std::string> parse_value_list(const std::string& spec, const std::string& what);

// --mu: a value list of frictions, each a finite number >= 0 [-]. Throws InputError.
std::vector<double> parse_friction_list(const std::string& spec);

// One swept scenario key and its values (TOML literals).
struct SweepAxis {
  std::string key;  // "robot.m"
  std::vector<std::string> values;
};

// --vary "section.key=LIST": the key must be a scenario key (a suggestion otherwise) and not
// one the sweep sets itself (mujoco.mu, controller.type, simulation.plant, metrics.tol_lost).
// Throws InputError.
SweepAxis parse_vary(const std::string& item);

// The k-th of n deterministic slices of a grid: the points whose index i has i % n == k - 1.
struct Shard {
  int k = 1, n = 1;  // 1 <= k <= n
  std::string text() const { return std::to_string(k) + "/" + std::to_string(n); }
};

// "K/N" with 1 <= K <= N. Throws InputError.
Shard parse_shard(const std::string& spec);

// The shard of a Slurm array task: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1
// (MIN taken as 1 when unset), N = SLURM_ARRAY_TASK_COUNT; nullopt unless ID and COUNT are
// given. Arguments are the variables' values or nullptr. Throws InputError when malformed.
std::optional<Shard> shard_from_slurm(const char* id, const char* min, const char* count);

// Points are numbered with the friction fastest: point = group * mu.size() + m, and groups
// (the points that differ only in mu) with the first other axis fastest. Without frictions
// (the paper plant) a group is one point.
class SweepGrid {
 public:
  // mu: frictions in the order given, or none [-]; axes: the other axes (the controller first).
  SweepGrid(std::vector<double> mu, std::vector<SweepAxis> axes);

  const std::vector<double>& mu() const { return mu_; }
  std::size_t size() const { return per_group() * groups(); }
  std::size_t groups() const { return groups_; }

  std::size_t group_of(std::size_t point) const { return point / per_group(); }
  std::optional<double> mu_of(std::size_t point) const {
    if (mu_.empty()) return std::nullopt;
    return mu_[point % mu_.size()];
  }
  // The group's index into each other axis' values, and those values, in axis order.
  std::vector<std::size_t> indices(std::size_t group) const;
  std::vector<std::string> values(std::size_t group) const;
  const std::vector<SweepAxis>& axes() const { return axes_; }
  // The points of a shard, ascending.
  std::vector<std::size_t> points(const Shard& shard) const;

 private:
  std::size_t per_group() const { return mu_.empty() ? 1 : mu_.size(); }

  std::vector<double> mu_;
  std::vector<SweepAxis> axes_;
  std::size_t groups_ = 1;
};

}  // namespace skidpad

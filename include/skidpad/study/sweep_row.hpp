#pragma once
// One row of a sweep: which run it was, what became of it, and the files rows make
// (rows.jsonl, one JSON object a line; results.csv; the rows of results.json).

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/app/run.hpp"
#include "skidpad/app/run_status.hpp"
#include "skidpad/app/scenario.hpp"

namespace skidpad {

struct SweepRow {
  // Which run.
  bool refine = false;    // a bisection run for mu* (else a grid point)
  std::size_t group = 0;  // the grid's group (controller and other values)
  std::size_t point = 0;  // grid: the point's index; refine: the bisection step, from 1
  std::optional<double> mu;  // wheel-ground sliding friction [-]; none on the paper plant
  std::string controller;
  std::vector<std::string> values;  // of the other varied keys, in axis order (TOML literals)
  // What became of it (app/run_status.hpp); metrics are absent for error and diverged rows.
  Status status = Status::error;
  std::string failure;                         // why, for every status but ok
  std::optional<double> rms_pos, max_pos;      // |(x~, y~)| after settling [m]
  std::optional<double> rms_theta, max_theta;  // |theta~| after settling [rad]
  std::optional<double> convergence_time;      // into the tolerance ball for good [s]
  std::optional<double> torque_tv_rate;        // total variation of both torques / T [N m/s]
  std::optional<double> energy;                // integral of |tau omega| over both wheels [J]
  std::optional<double> peak_slip_lat;         // max |lateral slip velocity of N| [m/s]
  std::optional<double> peak_slip_ratio;       // max |longitudinal slip ratio|, both wheels [-]
  std::optional<double> max_tilt;              // max tilt of the chassis from vertical [rad]
  std::optional<double> mu_req;                // max |a of M_r| / g [-]
  std::optional<double> mu_phys;               // RunResult::mu_phys [-]

  // Sorting key: grid rows by point, then refine rows by group and step.
  bool operator<(const SweepRow& o) const;
  // Ran to the end and tracked within the tolerance: counts for mu*.
  bool passes() const { return status == Status::ok; }
};

// Runs `scenario` and fills the row's outcome: its status by the scenario's metrics.tol_lost,
// and the convergence time into that ball; the metrics are computed as the run goes (no log
// kept). Exceptions from the run become an error row.
void run_row(SweepRow& row, const Scenario& scenario);

// keys: the other varied keys, naming `values`. Objects are flat, in column order, with
// numbers where a value parses as one and null for absent metrics.
nlohmann::ordered_json row_json(const SweepRow& row, const std::vector<std::string>& keys);
// Inverse of row_json; throws std::invalid_argument on a malformed object.
SweepRow row_from_json(const nlohmann::json& j, const std::vector<std::string>& keys);

// results.csv: a header, then one line a row in the given order; numbers in shortest
// round-trip form, absent metrics empty, text quoted where it holds a comma or a quote.
std::string rows_csv(const std::vector<SweepRow>& rows, const std::vector<std::string>& keys);

}  // namespace skidpad

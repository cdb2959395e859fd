#pragma once
// One row of a sweep: which run it was, what became of it, and the files rows make
// (rows.jsonl, one JSON object a line; results.csv; the rows of results.json).

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario.hpp"

namespace skidpad {

// A run's outcome, first match wins:
//  error          the run could not be carried out (an exception, or the worker process died)
//  diverged       the state became non-finite, or MuJoCo reported a bad state
//  tipped_over    the chassis' z axis left vertical by more than tipping_tilt at some sample
//                 (the MuJoCo plant's tilt_rad column)
//  lost_tracking  the position error of M never entered and stayed in the ball of radius
//                 tol (and heading error metrics.tol_theta), or its RMS after
//                 metrics.settle_time is >= tol
//  ok             otherwise
enum class SweepStatus { ok, lost_tracking, tipped_over, diverged, error };

constexpr double tipping_tilt = 0.7853981633974483;  // pi/4 [rad]

std::string status_name(SweepStatus s);
SweepStatus status_from_name(const std::string& name);  // throws std::invalid_argument

struct SweepRow {
  // Which run.
  bool refine = false;    // a bisection run for mu* (else a grid point)
  std::size_t group = 0;  // the grid's group (controller and other values)
  std::size_t point = 0;  // grid: the point's index; refine: the bisection step, from 1
  double mu = 0.0;        // wheel-ground sliding friction [-]
  std::string controller;
  std::vector<std::string> values;  // of the other varied keys, in axis order (TOML literals)
  // What became of it; metrics are absent for error and diverged rows.
  SweepStatus status = SweepStatus::error;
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
  bool passes() const { return status == SweepStatus::ok; }
};

// Runs `scenario` and fills the row's outcome; tol: tracking tolerance [m]. Exceptions from
// the run become an error or diverged row.
void run_row(SweepRow& row, const Scenario& scenario, double tol);
// The outcome of a finished run.
void classify(SweepRow& row, const RunResult& run, const Scenario& scenario, double tol);

// keys: the other varied keys, naming `values`. Objects are flat, in column order, with
// numbers where a value parses as one and null for absent metrics.
nlohmann::ordered_json row_json(const SweepRow& row, const std::vector<std::string>& keys);
// Inverse of row_json; throws std::invalid_argument on a malformed object.
SweepRow row_from_json(const nlohmann::json& j, const std::vector<std::string>& keys);

// results.csv: a header, then one line a row in the given order; numbers in shortest
// round-trip form, absent metrics empty, text quoted where it holds a comma or a quote.
std::string rows_csv(const std::vector<SweepRow>& rows, const std::vector<std::string>& keys);

}  // namespace skidpad

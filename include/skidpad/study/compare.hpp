#pragma once
// `skidpad compare`: one scenario run with each of several controllers, side by side.
//
// Files in the output directory (written whole or not at all, app/output_dir.hpp):
// compare.md, a markdown table of each controller's tracking and chattering figures;
// compare.csv, the same numbers at full precision and the whole-run variants; compare.gp and
// compare.png, the controllers' position and heading errors and wheel torque (MuJoCo) or w~1
// (paper plant) overlaid against time; and <controller>/, each run's own files
// (app/run_output.hpp).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run_log.hpp"
#include "skidpad/app/scenario.hpp"
#include "skidpad/plot/chart.hpp"

namespace skidpad {

struct CompareOptions {
  std::filesystem::path scenario;        // scenario file (TOML)
  std::vector<std::string> controllers;  // controller types; empty: all of controller_types
  std::vector<std::string> sets;         // "section.key=value", applied to every run
  std::filesystem::path out;             // empty: compare/<scenario name>
};

struct CompareRow {
  std::string controller;  // its type, also the name of its run directory
  bool has_w_tilde = true;  // false for velocity-level laws (kanayama), which have no w~
  Metrics metrics;          // with the run's status and why (metrics.verdict)
};

struct CompareReport {
  std::filesystem::path dir;  // the directory written
  std::vector<CompareRow> rows;
  std::string table;  // compare.md's text
};

// An output that could not be written (the CLI exits with 4).
struct CompareWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Loads the scenario once per controller (so each controller's gain conditions are checked
// before anything runs), runs them one after the other and writes the directory. Throws
// InputError for an unknown or repeated controller, a bad scenario or one that ends before
// metrics.settle_time, and CompareWriteError.
// A run that is not ok (app/run_status.hpp: lost_tracking, tipped_over, diverged) is a row
// saying so, not an error.
CompareReport run_compare(const CompareOptions& options);

// compare.md: a title line naming the scenario, plant, te and settling time, then one row a
// controller: status (in bold when not ok, with a line below the table saying why), RMS and
// max position error and max |theta~| after settling, convergence time, after settling the total variation per second and the power above
// hf_cutoff of w~ (both channels summed) and of the wheel torques (both wheels summed), and
// the energy.
// A column no row has (the torques on the paper plant) is left out; other absent figures
// (no w~ for kanayama) read "-".
std::string compare_markdown(const std::vector<CompareRow>& rows, const Scenario& scenario);

// compare.csv: a header of "quantity_unit" names, then one line a controller; absent
// figures are empty fields.
std::string compare_csv(const std::vector<CompareRow>& rows);

// What compare.png draws of a run, one value a logged sample.
struct CompareCurves {
  std::vector<double> t;         // [s]
  std::vector<double> position;  // |M - M_r| [m]
  std::vector<double> heading;   // |theta~| [rad]
  std::vector<double> input;     // the left wheel torque [N m], or else w~1 [m/s^3]; empty: none
};
CompareCurves compare_curves(const RunLog& log);

// compare.png as a chart, curves[i] of rows[i]: the panels of compare_figure_script.
Chart compare_figure_chart(const std::vector<CompareRow>& rows,
                           const std::vector<CompareCurves>& curves, const Scenario& scenario,
                           bool has_torque);

// compare.gp, reading <controller>/log.csv for each row and drawing `png` (1000 x 700):
// (a) |M - M_r| and (b) |theta~| on log scales, (c) the left wheel torque (or w~1 where the
// log has no torque), (d) the same over the first second after settling, where chattering
// shows.
std::string compare_figure_script(const std::vector<CompareRow>& rows, const Scenario& scenario,
                                  bool has_torque, const std::string& png);

}  // namespace skidpad

#pragma once
// A sweep's figures as gnuplot scripts that carry their data (run them with app/figure's
// run_gnuplot): sweep.png, tracking error against friction per group with mu_req and each
// mu* marked; slip.png, peak slip against friction.

#include <optional>
#include <string>
#include <vector>

namespace skidpad {

// One group's runs (grid and bisection), ascending in mu; absent values are not drawn.
struct SweepSeries {
  std::string title;                                   // "twisting, robot.m=30"
  std::vector<double> mu;                              // [-]
  std::vector<bool> passes;                            // drawn filled, failing runs open
  std::vector<std::optional<double>> rms_pos;          // RMS position error after settling [m]
  std::vector<std::optional<double>> peak_slip_lat;    // [m/s]
  std::vector<std::optional<double>> peak_slip_ratio;  // [-]
  std::optional<double> mu_star;                       // [-]
  std::optional<double> mu_req;                        // [-]
};

// Log-scale error against mu, the tolerance tol [m] as a dashed line, mu_req and mu* as
// vertical lines. png: the output file named in the script.
std::string sweep_figure_script(const std::vector<SweepSeries>& series, double tol,
                                const std::string& png);
// Two panels: peak lateral slip of N and peak wheel slip ratio against mu, mu_req marked.
std::string slip_figure_script(const std::vector<SweepSeries>& series, const std::string& png);

}  // namespace skidpad

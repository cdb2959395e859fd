#pragma once
// A sweep's figures, as charts skidpad draws (plot/) and as gnuplot scripts that carry their
// data (for restyling; run them with app/figure's run_gnuplot): sweep.png, tracking error
// against friction per group with mu_req and each mu* marked; slip.png, peak slip against
// friction; basin.png, the basin-of-attraction map.

#include <optional>
#include <string>
#include <vector>

#include "skidpad/plot/chart.hpp"
#include "skidpad/study/sweep_basin.hpp"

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

// One panel a controller (columns) and friction or further key (rows): a cell per start,
// coloured by status, the converging (ok) ones shaded by convergence time (darker: slower,
// the colour box), the axes ticked with the values as given.
std::string basin_figure_script(const Basin& basin, const std::string& png);

// The same figures as charts.
Chart sweep_figure_chart(const std::vector<SweepSeries>& series, double tol);
Chart slip_figure_chart(const std::vector<SweepSeries>& series);
Chart basin_figure_chart(const Basin& basin);

}  // namespace skidpad

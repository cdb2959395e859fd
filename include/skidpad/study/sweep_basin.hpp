#pragma once
// Basin-of-attraction maps of a sweep that varies two keys or more (two keys of [initial],
// typically): the first two varied keys are the map's axes, a cell per start; each controller,
// and each friction and value of any further key, is a panel. A start converges when its run
// is ok (app/run_status.hpp).

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/app/run_status.hpp"
#include "skidpad/study/sweep_grid.hpp"
#include "skidpad/study/sweep_row.hpp"

namespace skidpad {

struct BasinCell {
  std::size_t x = 0, y = 0;  // indices into the axes' values
  Status status = Status::error;
  std::optional<double> convergence_time;  // into the metrics.tol_lost ball [s]
};

struct BasinPanel {
  std::string controller;
  std::optional<double> mu;         // [-]; none on the paper plant
  std::vector<std::string> others;  // "key=value" of the varied keys past the second
  std::vector<BasinCell> cells;     // the starts run so far
  std::size_t converging() const;   // cells whose run is ok
  std::string title() const;        // "twisting, mu=0.8: 18/45 converge"
};

struct Basin {
  SweepAxis x, y;                  // the first two varied keys
  std::size_t columns = 1;         // panels a row: one per controller
  std::vector<BasinPanel> panels;  // row by row (friction, further keys), controller fastest
};

// Whether the grid draws a basin map: two varied keys or more besides the controller.
bool has_basin(const SweepGrid& grid);

// The basin of the grid's rows (bisection rows are left out). has_basin(grid) must hold.
Basin make_basin(const SweepGrid& grid, const std::vector<SweepRow>& rows);

// results.json's "basin": the axes, each controller's share of converging starts over all its
// panels, and each panel's.
nlohmann::ordered_json basin_json(const Basin& basin);

// The share table the sweep prints: one line a controller.
std::string basin_summary(const Basin& basin);

}  // namespace skidpad

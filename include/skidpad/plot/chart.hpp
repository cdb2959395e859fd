#pragma once
// Figures drawn by skidpad itself: a title over a grid of panels, each with its axes (round
// ticks on a linear or decimal-log scale, or ticks as given; a dotted grid), curves and
// markers, rules across the panel, filled cells (a map), a colour bar and a key. In-process
// and deterministic: the same chart gives the same pixels.

#include <optional>
#include <string>
#include <vector>

#include "skidpad/plot/canvas.hpp"
#include "skidpad/plot/text.hpp"

namespace skidpad {

struct Series {
  std::string title;         // in the key; none when empty
  std::vector<double> x, y;  // a non-finite point breaks the line and has no marker
  bool line = true;          // the points joined
  std::vector<bool> hollow;  // when not empty, a marker at each point: open where true
  std::optional<Rgb> colour;  // else gnuplot's line colour for the series' place
};

// A line across the panel at one value of an axis, and its label beside it.
struct Rule {
  bool vertical = true;  // at x = at, else at y = at
  double at = 0.0;
  std::string label;
  Rgb colour{0, 0, 0};
  double width = 1.0;  // [px]
  bool dashed = false;
  double label_at = 0.04;  // where along the rule: 0 its bottom (left) end, 1 its top (right)
};

// A box filled with one colour, corners in data units (a map's cell).
struct Cell {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  Rgb colour;
};

struct Tick {
  double at = 0.0;
  std::string label;
};

// A colour scale beside the panel: `low` at `lo` to `high` at `hi`, linear.
struct ColourBar {
  double lo = 0.0, hi = 1.0;
  Rgb low, high;
  std::string label;
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool equal_axes = false;  // one unit the same length on both axes (a path in the plane)
  bool log_y = false;       // decades; values <= 0 are not drawn
  bool key_inside = false;  // the key in the box's top-right corner, else beside the box
  std::vector<Rule> rules;
  std::vector<Cell> cells;
  // Fixed axes, with the ticks given (a map's cells by index) or else round ones inside,
  // instead of the data's range widened to round ticks; y is then fitted to the points
  // within the x range. y_floor: the lowest y shown (a log scale's floor).
  std::optional<std::pair<double, double>> x_range, y_range;
  std::vector<Tick> x_ticks, y_ticks;
  std::optional<double> y_floor;
  std::vector<std::pair<std::string, Rgb>> swatches;  // key entries as filled squares
  std::optional<ColourBar> colour_bar;
};

struct Chart {
  std::string title;
  std::vector<Panel> panels;  // row by row
  int columns = 2;
  int panel_width = 700, panel_height = 420;  // [px]
};

// An axis: [lo, hi] with ticks at the multiples of `step` inside it.
struct Axis {
  double lo = 0.0, hi = 1.0, step = 0.1;
};

// [lo, hi] widened outward to multiples of a step of 1, 2 or 5 times a power of ten, the
// smallest step giving at most `max_ticks` intervals. An empty or non-finite range becomes
// one around its value (or [0, 1]).
Axis nice_axis(double lo, double hi, int max_ticks);

// `v` as a tick label of an axis with this step: as many decimals as the step needs, and
// "0" for a value within rounding of zero.
std::string tick_label(double v, double step);

// gnuplot's default line colour for the i-th curve (its "lc i+1"), as Series uses.
Rgb line_colour(std::size_t i);

// Draws `chart`; text in `font`.
Canvas draw_chart(const Chart& chart, const Font& font);

}  // namespace skidpad

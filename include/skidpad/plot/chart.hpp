#pragma once
// Figures of line plots drawn by skidpad itself: a title over a grid of panels, each with
// its axes (ticks at 1, 2 or 5 times a power of ten, a dotted grid), its curves and a key
// on its right. In-process and deterministic: the same chart gives the same pixels.

#include <string>
#include <vector>

#include "skidpad/plot/canvas.hpp"
#include "skidpad/plot/text.hpp"

namespace skidpad {

struct Series {
  std::string title;         // in the key; none when empty
  std::vector<double> x, y;  // a non-finite point breaks the line
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool equal_axes = false;  // one unit the same length on both axes (a path in the plane)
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

// Draws `chart`; text in `font`.
Canvas draw_chart(const Chart& chart, const Font& font);

}  // namespace skidpad

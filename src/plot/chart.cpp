#include "skidpad/plot/chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <thread>
#include <tuple>

#include "skidpad/plot/canvas.hpp"

namespace skidpad {
namespace {

constexpr int text_size = 13, title_size = 14;  // [px]
constexpr Rgb black{0, 0, 0}, white{255, 255, 255}, grid{176, 176, 176};
// gnuplot's default line colours, so that figure.gp's figure reads the same.
constexpr std::array<Rgb, 8> palette{{{148, 0, 211}, {0, 158, 115}, {86, 180, 233},
                                      {230, 159, 0}, {240, 228, 66}, {0, 114, 178},
                                      {229, 30, 16}, {0, 0, 0}}};
constexpr double line_width = 1.5;  // [px]
constexpr int tick_length = 5, key_sample = 24, key_row = 18;  // [px]

struct Range {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  void add(const std::vector<double>& v) {
    for (const double x : v)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  }
};

// The multiples of the axis's step inside it, rounded so that 0.1 + 0.2 prints as 0.3.
std::vector<double> ticks(const Axis& a) {
  std::vector<double> t;
  for (double k = std::ceil(a.lo / a.step - 1e-9); k * a.step <= a.hi + 1e-9 * a.step; ++k)
    t.push_back(k * a.step);
  return t;
}

// Widens the axis about its centre to `extent`, keeping its step.
void widen(Axis& a, double extent) {
  const double mid = 0.5 * (a.lo + a.hi);
  a.lo = mid - 0.5 * extent, a.hi = mid + 0.5 * extent;
}

// The panel's plot box inside its cell, for a left margin and a key width [px].
PixelBox plot_box(PixelBox cell, int left, int key_width) {
  return {cell.x0 + left, cell.y0 + 30, cell.x1 - key_width - 8, cell.y1 - 46};
}

// The axes of a panel drawn in `box`: its data's range widened to ticks, and for equal axes
// the shorter one widened again to the other's scale.
std::pair<Axis, Axis> axes(const Panel& p, PixelBox box) {
  const int w = box.x1 - box.x0, h = box.y1 - box.y0;
  Range rx, ry;
  for (const Series& s : p.series) rx.add(s.x), ry.add(s.y);
  Axis x = nice_axis(rx.lo, rx.hi, std::max(2, w / 60));
  Axis y = nice_axis(ry.lo, ry.hi, std::max(2, h / 45));
  if (p.equal_axes) {
    const double scale = std::max((x.hi - x.lo) / w, (y.hi - y.lo) / h);  // [unit/px]
    widen(x, scale * w), widen(y, scale * h);
  }
  return {x, y};
}

// Where a panel goes: its cell, its plot box and its axes.
struct Layout {
  PixelBox cell, box;
  Axis x, y;
  double px(double v) const { return box.x0 + (v - x.lo) / (x.hi - x.lo) * (box.x1 - box.x0); }
  double py(double v) const { return box.y1 - (v - y.lo) / (y.hi - y.lo) * (box.y1 - box.y0); }
  int column(double t) const { return std::clamp(floor_px(px(t)), box.x0, box.x1 - 1); }
  int row(double t) const { return std::clamp(floor_px(py(t)), box.y0, box.y1 - 1); }
  static int floor_px(double v) { return static_cast<int>(std::floor(v)); }
};

// Inside the plot box (no text): the grid, the curves, the frame and its ticks.
void plot(Canvas& canvas, const Panel& p, const Layout& l) {
  const PixelBox& b = l.box;
  for (const double t : ticks(l.x)) canvas.dotted_column(l.column(t), b.y0, b.y1, grid, 1, 2);
  for (const double t : ticks(l.y)) canvas.dotted_row(l.row(t), b.x0, b.x1, grid, 1, 2);
  std::vector<PixelPoint> points;
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    points.resize(std::min(s.x.size(), s.y.size()));
    for (std::size_t k = 0; k < points.size(); ++k) points[k] = {l.px(s.x[k]), l.py(s.y[k])};
    canvas.polyline(points, line_width, palette[i % palette.size()], b);
  }
  canvas.fill({b.x0, b.y0, b.x1, b.y0 + 1}, black);
  canvas.fill({b.x0, b.y1 - 1, b.x1, b.y1}, black);
  canvas.fill({b.x0, b.y0, b.x0 + 1, b.y1}, black);
  canvas.fill({b.x1 - 1, b.y0, b.x1, b.y1}, black);
  for (const double t : ticks(l.x)) {
    const int c = l.column(t);
    canvas.fill({c, b.y1 - tick_length, c + 1, b.y1}, black);
    canvas.fill({c, b.y0, c + 1, b.y0 + tick_length}, black);
  }
  for (const double t : ticks(l.y)) {
    const int r = l.row(t);
    canvas.fill({b.x0, r, b.x0 + tick_length, r + 1}, black);
    canvas.fill({b.x1 - tick_length, r, b.x1, r + 1}, black);
  }
}

// Around the plot box: tick labels, the title, the axis labels and the key.
void annotate(Canvas& canvas, const Font& font, const Panel& p, const Layout& l) {
  const PixelBox& b = l.box;
  for (const double t : ticks(l.x)) {
    const TextMask m = font.render(tick_label(t, l.x.step), text_size);
    canvas.text(m, l.column(t) - m.width / 2, b.y1 + 4, black);
  }
  for (const double t : ticks(l.y)) {
    const TextMask m = font.render(tick_label(t, l.y.step), text_size);
    canvas.text(m, b.x0 - 6 - m.width, l.row(t) - m.height / 2, black);
  }
  const TextMask title = font.render(p.title, text_size);
  canvas.text(title, (b.x0 + b.x1 - title.width) / 2, l.cell.y0 + 8, black);
  const TextMask xlabel = font.render(p.xlabel, text_size);
  canvas.text(xlabel, (b.x0 + b.x1 - xlabel.width) / 2, b.y1 + 6 + xlabel.height, black);
  const TextMask ylabel = font.render(p.ylabel, text_size);
  canvas.text(ylabel, l.cell.x0 + 8, (b.y0 + b.y1 - ylabel.width) / 2, black, true);
  int row = b.y0 + 2;
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    if (p.series[i].title.empty()) continue;
    const TextMask m = font.render(p.series[i].title, text_size);
    const double mid = row + 0.5 * m.height;
    const PixelPoint sample[2] = {{b.x1 + 12.0, mid}, {b.x1 + 12.0 + key_sample, mid}};
    canvas.polyline(sample, line_width, palette[i % palette.size()], l.cell);
    canvas.text(m, b.x1 + 18 + key_sample, row, black);
    row += key_row;
  }
}

}  // namespace

Axis nice_axis(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) lo = 0.0, hi = 1.0;
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double half = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= half, hi += half;
  }
  max_ticks = std::max(1, max_ticks);
  const double base = std::pow(10.0, std::floor(std::log10((hi - lo) / max_ticks)));
  const auto intervals = [&](double s) {
    return std::ceil(hi / s - 1e-9) - std::floor(lo / s + 1e-9);
  };
  // Steps of 1, 2, 5, 10, 20, 50, ... times the power of ten below the span a tick.
  constexpr double mantissa[3] = {1.0, 2.0, 5.0};
  double step = base;
  for (int k = 1; intervals(step) > max_ticks; ++k) step = base * mantissa[k % 3] * std::pow(10.0, k / 3);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) return "0";
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[64];
  if (decimals > 6 || std::abs(v) >= 1e7)
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

Canvas draw_chart(const Chart& chart, const Font& font) {
  const int columns = std::max(1, chart.columns);
  const int rows = static_cast<int>((chart.panels.size() + columns - 1) / columns);
  constexpr int title_band = 26;  // [px]
  Canvas canvas(columns * chart.panel_width, title_band + std::max(1, rows) * chart.panel_height,
                white);
  const auto cell = [&](std::size_t i) {
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    return PixelBox{c * chart.panel_width, title_band + r * chart.panel_height,
                    (c + 1) * chart.panel_width, title_band + (r + 1) * chart.panel_height};
  };
  // One key width and one left margin for all panels, so that their boxes line up; the
  // margin fits the widest y tick label of boxes laid out with a first guess of it.
  int key_text = 0, label = 0;
  for (const Panel& p : chart.panels)
    for (const Series& s : p.series) key_text = std::max(key_text, font.width(s.title, text_size));
  const int key_width = key_text > 0 ? 18 + key_sample + key_text + 4 : 0;
  const int guess = 8 + text_size + 10 + font.width("-0.000", text_size) + 8;
  for (std::size_t i = 0; i < chart.panels.size(); ++i) {
    const Axis y = axes(chart.panels[i], plot_box(cell(i), guess, key_width)).second;
    for (const double t : ticks(y)) label = std::max(label, font.width(tick_label(t, y.step), text_size));
  }
  const int left = 8 + text_size + 10 + label + 8;
  std::vector<Layout> layouts;
  for (std::size_t i = 0; i < chart.panels.size(); ++i) {
    Layout& l = layouts.emplace_back();
    l.cell = cell(i), l.box = plot_box(l.cell, left, key_width);
    std::tie(l.x, l.y) = axes(chart.panels[i], l.box);
  }
  // The plot boxes (the curves: nearly all the work) a column of panels a thread, into
  // disjoint pixels, so that the image does not depend on the threads' timing; then the text.
  const auto plot_column = [&](int c) {
    for (std::size_t i = static_cast<std::size_t>(c); i < layouts.size(); i += columns)
      plot(canvas, chart.panels[i], layouts[i]);
  };
  {
    std::vector<std::jthread> others;
    for (int c = 1; c < columns; ++c) others.emplace_back(plot_column, c);
    plot_column(0);
  }
  const TextMask title = font.render(chart.title, title_size);
  canvas.text(title, (canvas.width() - title.width) / 2, 6, black);
  for (std::size_t i = 0; i < layouts.size(); ++i) annotate(canvas, font, chart.panels[i], layouts[i]);
  return canvas;
}

}  // namespace skidpad

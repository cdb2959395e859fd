#include "skidpad/plot/chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <thread>

namespace skidpad {
namespace {

constexpr int text_size = 13, title_size = 14;  // [px]
constexpr Rgb black{0, 0, 0}, white{255, 255, 255}, grid{176, 176, 176}, key_frame{160, 160, 160};
// gnuplot's default line colours, so that the .gp scripts' figures read the same.
constexpr std::array<Rgb, 8> palette{{{148, 0, 211}, {0, 158, 115}, {86, 180, 233},
                                      {230, 159, 0}, {240, 228, 66}, {0, 114, 178},
                                      {229, 30, 16}, {0, 0, 0}}};
constexpr double line_width = 1.5, marker_radius = 3.5;  // [px]
constexpr int tick_length = 5, key_sample = 24, key_row = 18, bar_width = 14;  // [px]

struct Range {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

// The multiples of the axis's step inside it, rounded so that 0.1 + 0.2 prints as 0.3.
std::vector<double> multiples(const Axis& a) {
  std::vector<double> t;
  for (double k = std::ceil(a.lo / a.step - 1e-9); k * a.step <= a.hi + 1e-9 * a.step; ++k)
    t.push_back(k * a.step);
  return t;
}

std::vector<Tick> round_ticks(const Axis& a, bool decades) {
  std::vector<Tick> t;
  for (const double v : multiples(a)) {
    char buf[32];
    if (decades) std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, v));
    t.push_back({v, decades ? std::string(buf) : tick_label(v, a.step)});
  }
  return t;
}

Rgb colour_of(const Series& s, std::size_t i) { return s.colour ? *s.colour : line_colour(i); }

// Widens the axis about its centre to `extent`, keeping its step.
void widen(Axis& a, double extent) {
  const double mid = 0.5 * (a.lo + a.hi);
  a.lo = mid - 0.5 * extent, a.hi = mid + 0.5 * extent;
}

// The panel's plot box inside its cell, for a left margin and a key width [px].
PixelBox plot_box(PixelBox cell, int left, int key_width) {
  return {cell.x0 + left, cell.y0 + 30, cell.x1 - key_width - 8, cell.y1 - 46};
}

// A y value in the axis's units: its decimal log on a log axis (none for v <= 0).
double axis_value(bool log, double v) { return log ? (v > 0.0 ? std::log10(v) : NAN) : v; }

// Where a panel goes: its cell, its plot box, its axes (y in decades on a log scale) and
// their ticks.
struct Layout {
  PixelBox cell, box;
  Axis x, y;
  bool log_y = false;
  std::vector<Tick> x_ticks, y_ticks;

  double px(double v) const { return box.x0 + (v - x.lo) / (x.hi - x.lo) * (box.x1 - box.x0); }
  double py(double v) const { return y_px(axis_value(log_y, v)); }
  double y_px(double a) const { return box.y1 - (a - y.lo) / (y.hi - y.lo) * (box.y1 - box.y0); }
  // Tick positions are in axis units (decades on a log axis).
  int column(double t) const { return std::clamp(static_cast<int>(std::floor(px(t))), box.x0, box.x1 - 1); }
  int row(double t) const { return std::clamp(static_cast<int>(std::floor(y_px(t))), box.y0, box.y1 - 1); }
};

// The panel's axes in `box`: fixed ones as given, else the data's range widened to round
// ticks (whole decades on a log axis), and for equal axes the shorter one widened again to
// the other's scale.
Layout layout(const Panel& p, PixelBox cell, PixelBox box) {
  Layout l;
  l.cell = cell, l.box = box, l.log_y = p.log_y;
  const int w = box.x1 - box.x0, h = box.y1 - box.y0;
  Range rx, ry;
  for (const Series& s : p.series)
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      rx.add(s.x[k]);
      if (!p.x_range || (s.x[k] >= p.x_range->first && s.x[k] <= p.x_range->second))
        ry.add(axis_value(p.log_y, s.y[k]));
    }
  for (const Cell& c : p.cells) rx.add(c.x0), rx.add(c.x1), ry.add(c.y0), ry.add(c.y1);
  if (p.y_floor) ry.lo = std::max(ry.lo, axis_value(p.log_y, *p.y_floor)), ry.hi = std::max(ry.hi, ry.lo);
  if (p.x_range) {
    l.x = {p.x_range->first, p.x_range->second,
           nice_axis(p.x_range->first, p.x_range->second, std::max(2, w / 60)).step};
    l.x_ticks = p.x_ticks;
  } else {
    l.x = nice_axis(rx.lo, rx.hi, std::max(2, w / 60));
  }
  if (p.y_range) {
    l.y = {p.y_range->first, p.y_range->second, 1.0}, l.y_ticks = p.y_ticks;
  } else {
    l.y = nice_axis(ry.lo, ry.hi, std::max(2, h / 45));
    if (p.log_y && l.y.step < 1.0) l.y = {std::floor(l.y.lo), std::ceil(l.y.hi), 1.0};
  }
  if (p.equal_axes) {
    const double scale = std::max((l.x.hi - l.x.lo) / w, (l.y.hi - l.y.lo) / h);  // [unit/px]
    widen(l.x, scale * w), widen(l.y, scale * h);
  }
  if (!p.x_range || p.x_ticks.empty()) l.x_ticks = round_ticks(l.x, false);
  if (!p.y_range) l.y_ticks = round_ticks(l.y, p.log_y);
  return l;
}

// Whether the rule's value is on its axis (a rule beyond it is not drawn, nor its label).
bool inside(const Layout& l, const Rule& r) {
  const double v = r.vertical ? r.at : axis_value(l.log_y, r.at);
  const Axis& a = r.vertical ? l.x : l.y;
  return v >= a.lo && v <= a.hi;
}

void marker(Canvas& canvas, PixelPoint at, bool hollow, Rgb colour, PixelBox clip) {
  if (!hollow) {
    canvas.polyline({&at, 1}, 2.0 * marker_radius, colour, clip);  // a point alone: a disc
    return;
  }
  std::array<PixelPoint, 25> ring;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const double a = 2.0 * M_PI * static_cast<double>(k) / (ring.size() - 1);
    ring[k] = {at.x + marker_radius * std::cos(a), at.y + marker_radius * std::sin(a)};
  }
  canvas.polyline(ring, 1.2, colour, clip);
}

// A line from a to b, dashed in 6 px strokes and 4 px gaps when asked.
void rule_line(Canvas& canvas, PixelPoint a, PixelPoint b, const Rule& r, PixelBox clip) {
  if (!r.dashed) {
    const PixelPoint line[2] = {a, b};
    canvas.polyline(line, r.width, r.colour, clip);
    return;
  }
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  for (double d = 0.0; d < length; d += 10.0) {
    const double e = std::min(length, d + 6.0);
    const PixelPoint dash[2] = {{a.x + (b.x - a.x) * d / length, a.y + (b.y - a.y) * d / length},
                                {a.x + (b.x - a.x) * e / length, a.y + (b.y - a.y) * e / length}};
    canvas.polyline(dash, r.width, r.colour, clip);
  }
}

// Inside the plot box (no text): cells, the grid, curves, markers, rules, the frame and its
// ticks.
void plot(Canvas& canvas, const Panel& p, const Layout& l) {
  const PixelBox& b = l.box;
  for (const Tick& t : l.x_ticks) canvas.dotted_column(l.column(t.at), b.y0, b.y1, grid, 1, 2);
  for (const Tick& t : l.y_ticks) canvas.dotted_row(l.row(t.at), b.x0, b.x1, grid, 1, 2);
  for (const Cell& c : p.cells) {
    const auto edge = [](double v) { return static_cast<int>(std::lround(v)); };
    canvas.fill({std::max(b.x0, edge(l.px(c.x0))), std::max(b.y0, edge(l.py(c.y1))),
                 std::min(b.x1, edge(l.px(c.x1))), std::min(b.y1, edge(l.py(c.y0)))},
                c.colour);
  }
  std::vector<PixelPoint> points;
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    points.resize(std::min(s.x.size(), s.y.size()));
    for (std::size_t k = 0; k < points.size(); ++k) points[k] = {l.px(s.x[k]), l.py(s.y[k])};
    if (s.line) canvas.polyline(points, line_width, colour_of(s, i), b);
    for (std::size_t k = 0; k < s.hollow.size() && k < points.size(); ++k)
      if (std::isfinite(points[k].x) && std::isfinite(points[k].y))
        marker(canvas, points[k], s.hollow[k], colour_of(s, i), b);
  }
  for (const Rule& r : p.rules) {
    if (!inside(l, r)) continue;
    if (r.vertical)
      rule_line(canvas, {l.px(r.at), double(b.y0)}, {l.px(r.at), double(b.y1)}, r, b);
    else
      rule_line(canvas, {double(b.x0), l.py(r.at)}, {double(b.x1), l.py(r.at)}, r, b);
  }
  canvas.fill({b.x0, b.y0, b.x1, b.y0 + 1}, black);
  canvas.fill({b.x0, b.y1 - 1, b.x1, b.y1}, black);
  canvas.fill({b.x0, b.y0, b.x0 + 1, b.y1}, black);
  canvas.fill({b.x1 - 1, b.y0, b.x1, b.y1}, black);
  for (const Tick& t : l.x_ticks) {
    const int c = l.column(t.at);
    canvas.fill({c, b.y1 - tick_length, c + 1, b.y1}, black);
    canvas.fill({c, b.y0, c + 1, b.y0 + tick_length}, black);
  }
  for (const Tick& t : l.y_ticks) {
    const int r = l.row(t.at);
    canvas.fill({b.x0, r, b.x0 + tick_length, r + 1}, black);
    canvas.fill({b.x1 - tick_length, r, b.x1, r + 1}, black);
  }
}

// The key's entries: titled series (a line, a marker or both) and swatches.
struct KeyEntry {
  std::string title;
  Rgb colour;
  bool line = false, marker = false, swatch = false;
};

std::vector<KeyEntry> key_entries(const Panel& p) {
  std::vector<KeyEntry> e;
  for (std::size_t i = 0; i < p.series.size(); ++i)
    if (!p.series[i].title.empty())
      e.push_back({p.series[i].title, colour_of(p.series[i], i), p.series[i].line,
                   !p.series[i].hollow.empty(), false});
  for (const auto& [title, colour] : p.swatches) e.push_back({title, colour, false, false, true});
  return e;
}

int key_width(const Font& font, const std::vector<KeyEntry>& entries) {
  int w = 0;
  for (const KeyEntry& e : entries) w = std::max(w, key_sample + 6 + font.width(e.title, text_size));
  return w;
}

// The entries from (x, y), one a row: the sample, then the title.
void draw_key(Canvas& canvas, const Font& font, const std::vector<KeyEntry>& entries, int x,
              int y, PixelBox clip) {
  for (const KeyEntry& e : entries) {
    const TextMask m = font.render(e.title, text_size);
    const double mid = y + 0.5 * m.height;
    if (e.swatch) canvas.fill({x + 6, y + 2, x + 18, y + 14}, e.colour);
    if (e.line) {
      const PixelPoint sample[2] = {{x + 0.0, mid}, {x + double(key_sample), mid}};
      canvas.polyline(sample, line_width, e.colour, clip);
    }
    if (e.marker) marker(canvas, {x + 0.5 * key_sample, mid}, false, e.colour, clip);
    canvas.text(m, x + key_sample + 6, y, black);
    y += key_row;
  }
}

// The colour bar in [x, x + bar_width) over the box's height, its tick labels and label
// right of it.
void draw_colour_bar(Canvas& canvas, const Font& font, const ColourBar& bar, int x, int y0, int y1) {
  for (int y = y0; y < y1; ++y) {
    const double f = static_cast<double>(y1 - 1 - y) / std::max(1, y1 - y0 - 1);
    canvas.fill({x, y, x + bar_width, y + 1}, mix(bar.low, bar.high, f));
  }
  const Axis a = nice_axis(bar.lo, bar.hi, std::max(2, (y1 - y0) / 45));
  int widest = 0;
  for (const double t : multiples(a)) {
    if (t < bar.lo - 1e-9 * a.step || t > bar.hi + 1e-9 * a.step) continue;
    const int r = y1 - 1 - static_cast<int>(std::lround((t - bar.lo) / (bar.hi - bar.lo) * (y1 - y0 - 1)));
    canvas.fill({x + bar_width, r, x + bar_width + 4, r + 1}, black);
    const TextMask m = font.render(tick_label(t, a.step), text_size);
    canvas.text(m, x + bar_width + 6, r - m.height / 2, black);
    widest = std::max(widest, m.width);
  }
  const TextMask label = font.render(bar.label, text_size);
  canvas.text(label, x + bar_width + 10 + widest, (y0 + y1 - label.width) / 2, black, true);
}

constexpr int colour_bar_room = bar_width + 70;  // with its labels [px]

// Around the plot box: tick labels, the title, the axis labels, rule labels, the key and
// the colour bar.
void annotate(Canvas& canvas, const Font& font, const Panel& p, const Layout& l) {
  const PixelBox& b = l.box;
  for (const Tick& t : l.x_ticks) {
    const TextMask m = font.render(t.label, text_size);
    canvas.text(m, l.column(t.at) - m.width / 2, b.y1 + 4, black);
  }
  for (const Tick& t : l.y_ticks) {
    const TextMask m = font.render(t.label, text_size);
    canvas.text(m, b.x0 - 6 - m.width, l.row(t.at) - m.height / 2, black);
  }
  const TextMask title = font.render(p.title, text_size);
  canvas.text(title, (b.x0 + b.x1 - title.width) / 2, l.cell.y0 + 8, black);
  const TextMask xlabel = font.render(p.xlabel, text_size);
  canvas.text(xlabel, (b.x0 + b.x1 - xlabel.width) / 2, b.y1 + 6 + xlabel.height, black);
  const TextMask ylabel = font.render(p.ylabel, text_size);
  canvas.text(ylabel, l.cell.x0 + 8, (b.y0 + b.y1 - ylabel.width) / 2, black, true);
  for (const Rule& r : p.rules) {
    if (r.label.empty() || !inside(l, r)) continue;
    const TextMask m = font.render(r.label, text_size);
    if (r.vertical)
      canvas.text(m, static_cast<int>(l.px(r.at)) + 4,
                  b.y1 - static_cast<int>(r.label_at * (b.y1 - b.y0)) - m.height, r.colour);
    else
      canvas.text(m, b.x0 + static_cast<int>(r.label_at * (b.x1 - b.x0)),
                  static_cast<int>(l.py(r.at)) - m.height - 1, r.colour);
  }
  const std::vector<KeyEntry> entries = key_entries(p);
  if (!entries.empty() && p.key_inside) {
    const int w = key_width(font, entries) + 12, h = static_cast<int>(entries.size()) * key_row + 8;
    const PixelBox k{b.x1 - 8 - w, b.y0 + 8, b.x1 - 8, b.y0 + 8 + h};
    canvas.fill(k, key_frame);
    canvas.fill({k.x0 + 1, k.y0 + 1, k.x1 - 1, k.y1 - 1}, white);
    draw_key(canvas, font, entries, k.x0 + 6, k.y0 + 4, k);
  } else if (!entries.empty()) {
    draw_key(canvas, font, entries, b.x1 + 12, b.y0 + 2, l.cell);
  }
  if (p.colour_bar) {
    const int top = p.key_inside || entries.empty() ? b.y0 : b.y0 + 2 + int(entries.size()) * key_row + 20;
    draw_colour_bar(canvas, font, *p.colour_bar, b.x1 + 12, top, b.y1);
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

Rgb line_colour(std::size_t i) { return palette[i % palette.size()]; }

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
  int right = 24, label = 0;  // room for half the last x tick label at least
  for (const Panel& p : chart.panels) {
    if (!p.key_inside) right = std::max(right, key_width(font, key_entries(p)) + 16);
    if (p.colour_bar) right = std::max(right, colour_bar_room + 16);
  }
  const int guess = 8 + text_size + 10 + font.width("-0.000", text_size) + 8;
  for (std::size_t i = 0; i < chart.panels.size(); ++i)
    for (const Tick& t : layout(chart.panels[i], cell(i), plot_box(cell(i), guess, right)).y_ticks)
      label = std::max(label, font.width(t.label, text_size));
  const int left = 8 + text_size + 10 + label + 8;
  std::vector<Layout> layouts;
  for (std::size_t i = 0; i < chart.panels.size(); ++i)
    layouts.push_back(layout(chart.panels[i], cell(i), plot_box(cell(i), left, right)));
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

// Figures drawn by skidpad: axes widened to round ticks, labels, curves where their axes put
// them, equal axes that keep a circle round, and the same pixels from every draw.
#include "skidpad/plot/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace skidpad {
namespace {

const Font& font() {
  static const Font f(*Font::find_default());
  return f;
}

// A property test over random ranges: the axis holds the data, its ends and step are round,
// and it has at most the ticks asked for.
TEST(NiceAxis, WidensToRoundTicks) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> centre(-1e3, 1e3), log_span(-6.0, 6.0);
  std::uniform_int_distribution<int> ticks(2, 12);
  for (int k = 0; k < 2000; ++k) {
    const double c = centre(rng), span = std::pow(10.0, log_span(rng));
    const double lo = c - 0.3 * span, hi = c + 0.7 * span;
    const int max_ticks = ticks(rng);
    const Axis a = nice_axis(lo, hi, max_ticks);
    ASSERT_LE(a.lo, lo);
    ASSERT_GE(a.hi, hi);
    const double mantissa = a.step / std::pow(10.0, std::floor(std::log10(a.step) + 1e-12));
    ASSERT_TRUE(std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 ||
                std::abs(mantissa - 5.0) < 1e-9 || std::abs(mantissa - 10.0) < 1e-9)
        << a.step;
    ASSERT_NEAR(a.lo / a.step, std::round(a.lo / a.step), 1e-6);
    ASSERT_NEAR(a.hi / a.step, std::round(a.hi / a.step), 1e-6);
    ASSERT_LE(std::round((a.hi - a.lo) / a.step), max_ticks) << lo << " " << hi;
  }
}

TEST(NiceAxis, ExamplesAndDegenerateRanges) {
  const Axis t = nice_axis(0.0, 60.0, 7);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 60.0);
  EXPECT_DOUBLE_EQ(t.step, 10.0);
  const Axis e = nice_axis(-1.02, 0.58, 8);
  EXPECT_DOUBLE_EQ(e.step, 0.5);
  EXPECT_DOUBLE_EQ(e.lo, -1.5);
  EXPECT_DOUBLE_EQ(e.hi, 1.0);
  const Axis flat = nice_axis(3.0, 3.0, 5);  // a constant curve
  EXPECT_LT(flat.lo, 3.0);
  EXPECT_GT(flat.hi, 3.0);
  const Axis none = nice_axis(HUGE_VAL, -HUGE_VAL, 5);  // no finite point
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_DOUBLE_EQ(none.hi, 1.0);
}

TEST(TickLabel, AsManyDecimalsAsTheStep) {
  EXPECT_EQ(tick_label(3 * 0.1, 0.1), "0.3");
  EXPECT_EQ(tick_label(-1.5, 0.5), "-1.5");
  EXPECT_EQ(tick_label(20.0, 10.0), "20");
  EXPECT_EQ(tick_label(0.005, 0.005), "0.005");
  EXPECT_EQ(tick_label(1e-17, 0.005), "0");  // rounding of zero, not "1e-17" or "-0.000"
  EXPECT_EQ(tick_label(-1e-17, 0.005), "0");
  EXPECT_EQ(tick_label(2e-9, 1e-9), "2e-09");
}

// The bounding box of some pixels.
struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  void add(int x, int y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); }
};

// The pixels of the chart's first panel coloured as its first curve (gnuplot's purple).
Ink purple(const Image& im) {
  Ink ink;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width / 2; ++x) {
      const unsigned char* p = im.row(y) + 3 * x;
      if (p[0] > 100 && p[1] < 60 && p[2] > 150) ink.add(x, y);
    }
  return ink;
}

Chart one_panel(Series s, bool equal) {
  Chart c;
  c.title = "test";
  Panel p;
  p.title = "(a) a panel", p.xlabel = "x [m]", p.ylabel = "y [m]", p.equal_axes = equal;
  p.series.push_back(std::move(s));
  c.panels.push_back(std::move(p));
  return c;
}

TEST(DrawChart, EqualAxesKeepACircleRound) {
  Series circle;  // untitled: no key
  for (int k = 0; k <= 400; ++k) {
    const double a = 2.0 * M_PI * k / 400;
    circle.x.push_back(5.0 + 2.0 * std::cos(a));
    circle.y.push_back(-1.0 + 2.0 * std::sin(a));
  }
  const Image round = draw_chart(one_panel(circle, true), font()).image();
  const Ink r = purple(round);
  const double w = r.x1 - r.x0, h = r.y1 - r.y0;
  EXPECT_GT(w, 100.0);
  EXPECT_NEAR(w / h, 1.0, 0.03);
  const Ink s = purple(draw_chart(one_panel(circle, false), font()).image());
  EXPECT_GT(std::abs((s.x1 - s.x0) / double(s.y1 - s.y0) - 1.0), 0.1);  // stretched to the box
}

TEST(DrawChart, ACurveSpansItsPanelAndTheSameChartDrawsTheSamePixels) {
  // A ramp over the whole x range from the lowest to the highest y: the ink spans the plot
  // box, from its bottom-left to its top-right corner.
  Series ramp;
  ramp.x = {0.0, 10.0}, ramp.y = {-2.0, 2.0};
  Chart c = one_panel(ramp, false);
  c.panels.push_back(c.panels[0]);  // a second panel: drawn on another thread
  const Canvas a = draw_chart(c, font()), b = draw_chart(c, font());
  EXPECT_EQ(a.image().rgb, b.image().rgb);
  EXPECT_EQ(a.width(), 1400);
  EXPECT_EQ(a.height(), 26 + 420);
  const Ink ink = purple(a.image());
  EXPECT_GT(ink.x1 - ink.x0, 300);
  EXPECT_GT(ink.y1 - ink.y0, 300);
  // Panels left and right of the middle are the same picture shifted by a panel's width.
  const Image im = a.image();
  for (int y = 40; y < im.height; y += 7)
    for (int x = 0; x < 700; x += 5)
      ASSERT_EQ(im.row(y)[3 * x], im.row(y)[3 * (x + 700)]) << x << "," << y;
}

}  // namespace
}  // namespace skidpad

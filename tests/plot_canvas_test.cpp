// The figure raster: antialiased polylines by their ink, clipping, text turned upward, and
// PNG bytes that decode (libpng) to the canvas's pixels.
#include "skidpad/plot/canvas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render_support.hpp"
#include "skidpad/render/png_io.hpp"

namespace skidpad {
namespace {

constexpr Rgb white{255, 255, 255}, black{0, 0, 0};

// Ink of a black drawing on white: 1 for a black pixel, 0 for white.
double ink(const Image& im, int x, int y) { return (255 - im.row(y)[3 * x]) / 255.0; }

double column_ink(const Image& im, int x) {
  double sum = 0.0;
  for (int y = 0; y < im.height; ++y) sum += ink(im, x, y);
  return sum;
}

TEST(Canvas, ALineInksItsWidth) {
  Canvas c(60, 40, white);
  const PixelPoint line[] = {{5.0, 20.3}, {55.0, 20.3}};
  c.polyline(line, 1.5, black, {0, 0, 60, 40});
  const Image im = c.image();
  for (int x = 10; x < 50; ++x) EXPECT_NEAR(column_ink(im, x), 1.5, 0.02) << "column " << x;
  EXPECT_EQ(column_ink(im, 2), 0.0);  // beyond the round cap
  // Steep and shallow lines at any angle ink width times length (away from the caps).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  for (int k = 0; k < 20; ++k) {
    const double a = angle(rng), r = 60.0;
    Canvas d(200, 200, white);
    const PixelPoint seg[] = {{100.0 - r * std::cos(a), 100.0 - r * std::sin(a)},
                              {100.0 + r * std::cos(a), 100.0 + r * std::sin(a)}};
    d.polyline(seg, 2.0, black, {0, 0, 200, 200});
    const Image m = d.image();
    double total = 0.0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x) total += ink(m, x, y);
    // 2 px x 120 px plus the two half-disc caps (pi px^2), within 1.5 %.
    EXPECT_NEAR(total, 2.0 * 2.0 * r + M_PI, 0.015 * (4.0 * r)) << "angle " << a;
  }
}

TEST(Canvas, APolylineInksWhatItCoversOnce) {
  const PixelPoint there[] = {{5.0, 5.0}, {35.0, 25.0}};
  const PixelPoint back[] = {{5.0, 5.0}, {35.0, 25.0}, {5.0, 5.0}, {35.0, 25.0}};
  Canvas once(40, 30, white), thrice(40, 30, white);
  once.polyline(there, 1.5, black, {0, 0, 40, 30});
  thrice.polyline(back, 1.5, black, {0, 0, 40, 30});
  EXPECT_EQ(once.image().rgb, thrice.image().rgb);
}

TEST(Canvas, ClipsToItsBoxAndBreaksAtNaN) {
  Canvas c(50, 50, white);
  const PixelPoint zigzag[] = {{-10.0, 25.0}, {60.0, 5.0}, {-10.0, 45.0}};
  c.polyline(zigzag, 3.0, black, {10, 10, 40, 40});
  const Image im = c.image();
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x)
      if (x < 10 || x >= 40 || y < 10 || y >= 40) {
        ASSERT_EQ(ink(im, x, y), 0.0) << x << "," << y;
      }
  Canvas d(50, 50, white);
  const PixelPoint broken[] = {{5.0, 10.0}, {45.0, 10.0}, {NAN, NAN}, {5.0, 40.0}, {45.0, 40.0}};
  d.polyline(broken, 1.5, black, {0, 0, 50, 50});
  const Image m = d.image();
  EXPECT_GT(column_ink(m, 25), 2.9);  // both lines
  double between = 0.0;
  for (int y = 15; y < 35; ++y)
    for (int x = 0; x < 50; ++x) between += ink(m, x, y);
  EXPECT_EQ(between, 0.0);  // nothing joins them across the NaN
  Canvas e(20, 20, white);
  const PixelPoint dot[] = {{10.0, 10.0}};
  e.polyline(dot, 2.0, black, {0, 0, 20, 20});
  EXPECT_GT(ink(e.image(), 9, 9), 0.5);  // a point alone is a dot
}

TEST(Canvas, TextTurnedUpwardReadsBottomToTop) {
  TextMask m;
  m.width = 3, m.height = 2, m.ascent = 2;
  m.alpha = {255, 0, 0,  // the first glyph column is the text's start
             255, 0, 0};
  Canvas c(10, 10, white);
  c.text(m, 2, 4, black, true);  // a 2 x 3 box at (2, 4): the start at its bottom
  const Image im = c.image();
  EXPECT_EQ(ink(im, 2, 6), 1.0);
  EXPECT_EQ(ink(im, 3, 6), 1.0);
  EXPECT_EQ(ink(im, 2, 4), 0.0);
  Canvas flat(10, 10, white);
  flat.text(m, 2, 4, black);
  EXPECT_EQ(ink(flat.image(), 2, 4), 1.0);
  EXPECT_EQ(ink(flat.image(), 2, 5), 1.0);
  EXPECT_EQ(ink(flat.image(), 3, 4), 0.0);
}

TEST(Canvas, PngBytesDecodeToItsPixels) {
  const test::ScratchDir dir;
  Canvas c(123, 77, {250, 240, 230});
  c.fill({10, 10, 60, 30}, {0, 158, 115});
  const PixelPoint line[] = {{0.0, 70.0}, {122.0, 3.0}};
  c.polyline(line, 1.5, {148, 0, 211}, {0, 0, 123, 77});
  for (const int level : {0, 2, 6}) {
    std::vector<unsigned char> png;
    c.encode_png(png, level);
    write_file_atomic(dir.path() / "c.png", png);
    const Image decoded = read_png(dir.path() / "c.png");
    EXPECT_EQ(decoded.width, 123);
    EXPECT_EQ(decoded.height, 77);
    EXPECT_EQ(decoded.rgb, c.image().rgb) << "level " << level;
  }
}

}  // namespace
}  // namespace skidpad

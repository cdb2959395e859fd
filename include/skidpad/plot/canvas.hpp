#pragma once
// A raster to draw figures on: filled rectangles, dotted rules, antialiased polylines and
// text masks, composited over 8-bit RGB pixels kept as PNG scanlines (encoded without a
// copy). Coordinates are pixels, x right and y down from the top-left corner; pixel (i, j)
// covers [i, i+1) x [j, j+1). Drawing into disjoint boxes from several threads is safe.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "skidpad/plot/text.hpp"
#include "skidpad/render/image.hpp"

namespace skidpad {

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
};

// "#rrggbb" as a colour.
Rgb rgb_from_hex(const char* hex);
// The colour a fraction f (0 to 1) of the way from a to b, each channel rounded.
Rgb mix(Rgb a, Rgb b, double f);

struct PixelPoint {
  double x = 0.0, y = 0.0;  // [px]
};

// The pixels [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

namespace detail {
struct Unmap {  // returns pages from mmap
  std::size_t bytes = 0;
  void operator()(unsigned char* p) const;
};
}  // namespace detail

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);

  void fill(PixelBox box, Rgb colour);
  // A one-pixel rule along row y (or column x) over [from, to), `on` pixels drawn then `off`
  // left out.
  void dotted_row(int y, int from, int to, Rgb colour, int on, int off);
  void dotted_column(int x, int from, int to, Rgb colour, int on, int off);
  // A line `width` px wide through `points`, with round joins and caps, drawn inside `clip`
  // only; a non-finite point breaks it. Overlapping parts of one polyline are inked once.
  void polyline(std::span<const PixelPoint> points, double width, Rgb colour, PixelBox clip);
  // `text` with its top-left corner at (x, y); `upward` turns it a quarter turn
  // anticlockwise (reading bottom to top), its top-left corner then the text's end.
  void text(const TextMask& text, int x, int y, Rgb colour, bool upward = false);

  int width() const { return width_; }
  int height() const { return height_; }
  Image image() const;  // a copy of the pixels
  // The pixels as a PNG file's bytes, deflated at libdeflate's `level` (0-12).
  void encode_png(std::vector<unsigned char>& out, int level) const;

 private:
  unsigned char* row(int y) { return pixels_.get() + static_cast<std::size_t>(y) * stride_ + 1; }
  void blend(int x, int y, Rgb colour, int alpha);  // alpha 0..255

  int width_ = 0, height_ = 0;
  std::size_t stride_ = 0;  // a scanline: its filter-type byte (0, none), then the row [bytes]
  std::unique_ptr<unsigned char, detail::Unmap> pixels_;
};

}  // namespace skidpad

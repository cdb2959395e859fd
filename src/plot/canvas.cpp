#include "skidpad/plot/canvas.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include "skidpad/render/png_io.hpp"

namespace skidpad {
namespace {

// floor and ceil to int without libm (pixel coordinates are far inside int's range).
int floor_int(double v) {
  const int i = static_cast<int>(v);
  return i - (v < i);
}
int ceil_int(double v) {
  const int i = static_cast<int>(v);
  return i + (v > i);
}

}  // namespace

Rgb rgb_from_hex(const char* hex) {
  const unsigned long v = std::strtoul(hex + 1, nullptr, 16);
  return {static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 8),
          static_cast<unsigned char>(v)};
}

Rgb mix(Rgb a, Rgb b, double f) {
  const auto channel = [f](unsigned char from, unsigned char to) {
    return static_cast<unsigned char>(std::lround(from + (to - from) * f));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

void detail::Unmap::operator()(unsigned char* p) const { ::munmap(p, bytes); }

Canvas::Canvas(int width, int height, Rgb background)
    : width_(std::max(0, width)),
      height_(std::max(0, height)),
      stride_(3 * static_cast<std::size_t>(width_) + 1) {
  // Zeroed pages from the kernel, in 2 MiB pages where it grants them: the first touch of a
  // 4 KiB page costs ~4 us on this kind of VM, 20 ms for a 1400 x 1286 figure.
  constexpr std::size_t huge = std::size_t{2} << 20;
  const std::size_t bytes = std::max<std::size_t>(1, (stride_ * height_ + huge - 1) / huge * huge);
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  ::madvise(p, bytes, MADV_HUGEPAGE);  // advice: without it, 4 KiB pages
  pixels_ = std::unique_ptr<unsigned char, detail::Unmap>(static_cast<unsigned char*>(p), {bytes});
  fill({0, 0, width_, height_}, background);  // the filter bytes stay 0
}

Image Canvas::image() const {
  Image image;
  image.resize(width_, height_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(image.row(y), pixels_.get() + static_cast<std::size_t>(y) * stride_ + 1, image.stride());
  return image;
}

void Canvas::encode_png(std::vector<unsigned char>& out, int level) const {
  encode_png_scanlines(pixels_.get(), width_, height_, level, out);
}

void Canvas::fill(PixelBox b, Rgb c) {
  b.x0 = std::max(b.x0, 0), b.y0 = std::max(b.y0, 0);
  b.x1 = std::min(b.x1, width_), b.y1 = std::min(b.y1, height_);
  for (int y = b.y0; y < b.y1; ++y) {
    unsigned char* p = row(y) + 3 * b.x0;
    if (c.r == c.g && c.g == c.b) {
      std::memset(p, c.r, 3 * static_cast<std::size_t>(std::max(0, b.x1 - b.x0)));
      continue;
    }
    for (int x = b.x0; x < b.x1; ++x, p += 3) p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
}

void Canvas::dotted_row(int y, int from, int to, Rgb c, int on, int off) {
  for (int x = from; x < to; x += on + off) fill({x, y, std::min(x + on, to), y + 1}, c);
}

void Canvas::dotted_column(int x, int from, int to, Rgb c, int on, int off) {
  for (int y = from; y < to; y += on + off) fill({x, y, x + 1, std::min(y + on, to)}, c);
}

void Canvas::blend(int x, int y, Rgb c, int a) {
  unsigned char* p = row(y) + 3 * x;
  const auto mix = [a](unsigned char& v, unsigned char target) {
    v = static_cast<unsigned char>(v + ((target - v) * a + (target > v ? 127 : -127)) / 255);
  };
  mix(p[0], c.r), mix(p[1], c.g), mix(p[2], c.b);
}

void Canvas::polyline(std::span<const PixelPoint> points, double width, Rgb c, PixelBox clip) {
  clip.x0 = std::max(clip.x0, 0), clip.y0 = std::max(clip.y0, 0);
  clip.x1 = std::min(clip.x1, width_), clip.y1 = std::min(clip.y1, height_);
  if (clip.x0 >= clip.x1 || clip.y0 >= clip.y1) return;
  // The polyline's ink over the clip box, one byte a pixel, kept zero between calls.
  thread_local std::vector<unsigned char> coverage;
  const int span = clip.x1 - clip.x0;
  coverage.resize(std::max(coverage.size(), static_cast<std::size_t>(span) * (clip.y1 - clip.y0)));
  const double reach = 0.5 * width + 0.5;  // coverage falls from 1 to 0 over the last pixel
  PixelBox inked{clip.x1, clip.y1, clip.x0, clip.y0};
  const auto segment = [&](PixelPoint a, PixelPoint b) {
    const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
    const double xmin = std::min(a.x, b.x) - reach, xmax = std::max(a.x, b.x) + reach;
    const double ymin = std::min(a.y, b.y), ymax = std::max(a.y, b.y);
    const int row0 = std::max(clip.y0, floor_int(ymin - reach));
    const int row1 = std::min(clip.y1, ceil_int(ymax + reach));
    const int left = std::max(clip.x0, floor_int(xmin)), right = std::min(clip.x1, ceil_int(xmax));
    if (row0 >= row1 || left >= right) return;
    inked.x0 = std::min(inked.x0, left), inked.x1 = std::max(inked.x1, right);
    inked.y0 = std::min(inked.y0, row0), inked.y1 = std::max(inked.y1, row1);
    // A steep segment is walked row by row around its centre line x(y); a shallow one
    // (a row holds more of it) over the columns its ends allow.
    const bool steep = dy != 0.0 && std::abs(dx) <= std::abs(dy);
    const double slope = steep ? dx / dy : 0.0;           // [px/px]
    const double half = reach * (1.0 + std::abs(slope));  // of the row's span [px]
    const double across_scale = steep ? std::abs(dy) / std::sqrt(length2) : 0.0;
    // Rows whose every candidate pixel projects inside the segment: there the distance is
    // the horizontal offset from the centre line times the cosine of its angle to the row.
    const double inner0 = ymin + half + reach, inner1 = ymax - half - reach;
    for (int y = row0; y < row1; ++y) {
      const double yc = y + 0.5, py = yc - a.y, xc = a.x + py * slope;
      int col0 = left, col1 = right;
      if (steep) col0 = std::max(col0, floor_int(xc - half)), col1 = std::min(col1, ceil_int(xc + half));
      unsigned char* ink = coverage.data() + static_cast<std::size_t>(y - clip.y0) * span;
      const auto put = [&](int x, double distance) {
        const double cover = reach - distance;
        if (cover <= 0.0) return;
        const auto level = static_cast<unsigned char>(cover >= 1.0 ? 255 : 255.0 * cover + 0.5);
        ink[x - clip.x0] = std::max(ink[x - clip.x0], level);
      };
      if (steep && yc > inner0 && yc < inner1) {
        for (int x = col0; x < col1; ++x) put(x, std::abs(x + 0.5 - xc) * across_scale);
        continue;
      }
      for (int x = col0; x < col1; ++x) {
        const double px = x + 0.5 - a.x, along = px * dx + py * dy;
        double d2;
        if (along <= 0.0) {
          d2 = px * px + py * py;
        } else if (along >= length2) {
          d2 = (px - dx) * (px - dx) + (py - dy) * (py - dy);
        } else {
          const double across = px * dy - py * dx;
          d2 = across * across / length2;
        }
        if (d2 < reach * reach) put(x, std::sqrt(d2));
      }
    }
  };
  const auto finite = [&](std::size_t i) {
    return i < points.size() && std::isfinite(points[i].x) && std::isfinite(points[i].y);
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(i)) continue;
    if (finite(i + 1))
      segment(points[i], points[i + 1]);
    else if (i == 0 || !finite(i - 1))
      segment(points[i], points[i]);  // a point alone: a dot
  }
  for (int y = inked.y0; y < inked.y1; ++y) {
    unsigned char* ink = coverage.data() + static_cast<std::size_t>(y - clip.y0) * span;
    for (int x = inked.x0; x < inked.x1; ++x) {
      unsigned char& a = ink[x - clip.x0];
      if (a) blend(x, y, c, a);
      a = 0;
    }
  }
}

void Canvas::text(const TextMask& t, int x, int y, Rgb c, bool upward) {
  for (int r = 0; r < t.height; ++r)
    for (int k = 0; k < t.width; ++k) {
      const int a = t.alpha[static_cast<std::size_t>(r) * t.width + k];
      if (!a) continue;
      // Upward, the mask's row r becomes column x + r and its column k the row counted up
      // from the bottom of the turned box.
      const int px = upward ? x + r : x + k, py = upward ? y + t.width - 1 - k : y + r;
      if (px >= 0 && px < width_ && py >= 0 && py < height_) blend(px, py, c, a);
    }
}

}  // namespace skidpad

#pragma once
// An OSMesa off-screen OpenGL context with MuJoCo's rendering context on it: no X server,
// no window. As MuJoCo 2.2.2's sample/record.cc, rendering into the off-screen buffer.
// libOSMesa is loaded (dlopen) when the first context is made, not linked: it brings LLVM,
// about 70 ms of start-up that a process which does not render should not pay.

#include <mujoco/mujoco.h>

#include <memory>
#include <span>
#include <vector>

#include "skidpad/render/image.hpp"

struct osmesa_context;  // <GL/osmesa.h>'s OSMesaContext points to it

namespace skidpad {

// Line segments of one colour: each segment's two ends, world frame [m].
struct LineBatch {
  float rgba[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<float> xyz;  // x0 y0 z0 x1 y1 z1 per segment
};

class GlContext {
 public:
  // Creates a context whose off-screen buffer holds width x height pixels with `samples`
  // multisamples. visual.global.offwidth/offheight and visual.quality.offsamples are set on
  // a copy of `m` before mjr_makeContext, so `m` itself is not changed.
  // Throws std::invalid_argument("render.width: ...") for a size validate_image_size
  // rejects, std::runtime_error if libOSMesa cannot be loaded or OpenGL cannot provide the
  // buffer.
  GlContext(const mjModel* m, int width, int height, int samples, int fontscale);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds this context to the calling thread if it is not already.
  void make_current();

  // Draws `batches` as GL_LINES over the frame mjr_render has just drawn (its camera, depth
  // buffer and off-screen buffer), lit as mjr_render lights mjGEOM_LINE geoms: unlit colour,
  // 3 * lineWidth px wide; with `shadows` (mjRND_SHADOW), once more modulated by the shadow
  // map and added, as its shadow pass does (exact for one shadow-casting light: the map and
  // its eye planes are those of the last). A few draws however many segments: llvmpipe
  // keeps about 10 KB a draw for the frame.
  void draw_lines(std::span<const LineBatch> batches, bool shadows) const;

  // Display lists of skidpad's own (freed with the context): `count` new names from the
  // returned one on. Throws std::runtime_error if OpenGL has none left.
  unsigned gen_lists(int count) const;
  // Compiles `list` anew as calls of the lists first .. first + count - 1.
  void compile_calls(unsigned list, unsigned first, int count) const;
  // Compiles `list` anew with the quads of one column of a plane's grid as mjr_makeContext
  // draws a plane: GL_QUADS of normal +z, corners (x0 y_j) (x1 y_j) (x1 y_j+1) (x0 y_j+1) at
  // z = 0 for consecutive edges y_j of `y` (plane frame [m]); empty for fewer than two.
  void compile_plane_column(unsigned list, double x0, double x1, std::span<const double> y) const;

  const mjrContext* con() const { return con_.get(); }
  mjrRect viewport() const { return {0, 0, width_, height_}; }
  int width() const { return width_; }    // [px]
  int height() const { return height_; }  // [px]

  // Reads the buffer into `image` (resized), top row first. OpenGL reads the bottom row
  // first; with Mesa's GL_MESA_pack_invert it hands the rows over inverted for free, else
  // they are flipped here.
  void read_pixels(Image& image) const;

 private:
  bool bind() noexcept;

  struct OsMesaDeleter {
    void operator()(osmesa_context* ctx) const;
  };
  struct MjrDeleter {
    void operator()(mjrContext* con) const;
  };

  int width_;
  int height_;
  bool pack_invert_ = false;  // glReadPixels returns the top row first
  std::vector<unsigned char> buffer_;  // OSMesa's own RGBA framebuffer (unused by MuJoCo)
  std::unique_ptr<osmesa_context, OsMesaDeleter> osmesa_;
  std::unique_ptr<mjrContext, MjrDeleter> con_;
};

}  // namespace skidpad

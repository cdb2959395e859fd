#include "skidpad/render/gl_context.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/render/render_config.hpp"

namespace skidpad {
namespace {

// The OSMesa and OpenGL entry points skidpad calls itself, from libOSMesa loaded with
// RTLD_GLOBAL (MuJoCo's GL loader then finds OSMesaGetProcAddress in the process).
struct OsMesa {
  decltype(&::OSMesaCreateContextExt) CreateContextExt;
  decltype(&::OSMesaDestroyContext) DestroyContext;
  decltype(&::OSMesaGetCurrentContext) GetCurrentContext;
  decltype(&::OSMesaMakeCurrent) MakeCurrent;
  decltype(&::glGetString) GetString;
  decltype(&::glPixelStorei) PixelStorei;
  decltype(&::glPushAttrib) PushAttrib;
  decltype(&::glPopAttrib) PopAttrib;
  decltype(&::glEnable) Enable;
  decltype(&::glDisable) Disable;
  decltype(&::glActiveTexture) ActiveTexture;
  decltype(&::glBindTexture) BindTexture;
  decltype(&::glBlendFunc) BlendFunc;
  decltype(&::glLineWidth) LineWidth;
  decltype(&::glColor4fv) Color4fv;
  decltype(&::glBegin) Begin;
  decltype(&::glVertex3fv) Vertex3fv;
  decltype(&::glEnd) End;
  decltype(&::glGenLists) GenLists;
  decltype(&::glCallList) CallList;
  decltype(&::glNewList) NewList;
  decltype(&::glEndList) EndList;
  decltype(&::glNormal3d) Normal3d;
  decltype(&::glVertex3d) Vertex3d;
};

// Throws std::runtime_error when the library or one of the functions is missing.
const OsMesa& osmesa() {
  static const OsMesa api = [] {
    constexpr const char* library = "libOSMesa.so.8";  // Debian 12's libosmesa6
    void* lib = ::dlopen(library, RTLD_NOW | RTLD_GLOBAL);
    if (!lib) throw std::runtime_error(std::string("render: cannot load ") + ::dlerror());
    const auto get = [lib](auto& f, const char* name) {
      void* p = ::dlsym(lib, name);
      if (!p) throw std::runtime_error(std::string("render: ") + library + " has no " + name);
      f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(p);
    };
    OsMesa a{};
    get(a.CreateContextExt, "OSMesaCreateContextExt");
    get(a.DestroyContext, "OSMesaDestroyContext");
    get(a.GetCurrentContext, "OSMesaGetCurrentContext");
    get(a.MakeCurrent, "OSMesaMakeCurrent");
    get(a.GetString, "glGetString");
    get(a.PixelStorei, "glPixelStorei");
    get(a.PushAttrib, "glPushAttrib");
    get(a.PopAttrib, "glPopAttrib");
    get(a.Enable, "glEnable");
    get(a.Disable, "glDisable");
    get(a.ActiveTexture, "glActiveTexture");
    get(a.BindTexture, "glBindTexture");
    get(a.BlendFunc, "glBlendFunc");
    get(a.LineWidth, "glLineWidth");
    get(a.Color4fv, "glColor4fv");
    get(a.Begin, "glBegin");
    get(a.Vertex3fv, "glVertex3fv");
    get(a.End, "glEnd");
    get(a.GenLists, "glGenLists");
    get(a.CallList, "glCallList");
    get(a.NewList, "glNewList");
    get(a.EndList, "glEndList");
    get(a.Normal3d, "glNormal3d");
    get(a.Vertex3d, "glVertex3d");
    return a;
  }();
  return api;
}

}  // namespace

void GlContext::OsMesaDeleter::operator()(osmesa_context* ctx) const {
  osmesa().DestroyContext(ctx);
}

void GlContext::MjrDeleter::operator()(mjrContext* con) const {
  mjr_freeContext(con);
  delete con;
}

GlContext::GlContext(const mjModel* m, int width, int height, int samples, int fontscale)
    : width_(width), height_(height) {
  validate_image_size(width, height);
  if (samples < 0) {
    throw std::invalid_argument("render.samples: must be >= 0 (" + std::to_string(samples) +
                                ")");
  }

  osmesa_.reset(osmesa().CreateContextExt(GL_RGBA, 24, 8, 8, nullptr));
  if (!osmesa_) throw std::runtime_error("render: OSMesaCreateContextExt failed");
  buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  make_current();

  const ModelPtr sized(mj_copyModel(nullptr, m));
  if (!sized) throw std::runtime_error("render: mj_copyModel failed");
  sized->vis.global.offwidth = width;
  sized->vis.global.offheight = height;
  sized->vis.quality.offsamples = samples;

  con_.reset(new mjrContext);
  mjr_defaultContext(con_.get());
  mjr_makeContext(sized.get(), con_.get(), fontscale);
  mjr_setBuffer(mjFB_OFFSCREEN, con_.get());
  if (con_->currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("render: the off-screen framebuffer is not supported");
  }
  const auto* extensions = reinterpret_cast<const char*>(osmesa().GetString(GL_EXTENSIONS));
  if (extensions && std::strstr(extensions, "GL_MESA_pack_invert")) {
    osmesa().PixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    pack_invert_ = true;
  }
  const mjrRect max = mjr_maxViewport(con_.get());
  if (max.width < width || max.height < height) {
    throw std::runtime_error("render: off-screen buffer is " + std::to_string(max.width) +
                             "x" + std::to_string(max.height) + " px, not " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
}

GlContext::~GlContext() {
  // mjr_freeContext needs this context current; then the OSMesa context goes.
  if (osmesa_) bind();
  con_.reset();
}

bool GlContext::bind() noexcept {
  const OsMesa& api = osmesa();
  return api.GetCurrentContext() == osmesa_.get() ||
         api.MakeCurrent(osmesa_.get(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

void GlContext::make_current() {
  if (!bind()) throw std::runtime_error("render: OSMesaMakeCurrent failed");
}

void GlContext::draw_lines(std::span<const LineBatch> batches, bool shadows) const {
  const OsMesa& gl = osmesa();
  const auto draw = [&] {
    gl.Begin(GL_LINES);
    for (const LineBatch& b : batches) {
      gl.Color4fv(b.rgba);
      for (std::size_t i = 0; i + 2 < b.xyz.size(); i += 3) gl.Vertex3fv(&b.xyz[i]);
    }
    gl.End();
  };
  // mjr_render leaves the camera's projection and modelview loaded, the depth test on
  // (GL_LEQUAL) and its off-screen buffer bound.
  gl.PushAttrib(GL_ENABLE_BIT | GL_LINE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT |
                GL_TEXTURE_BIT);
  gl.Disable(GL_LIGHTING);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Disable(GL_TEXTURE_2D);
  gl.LineWidth(3.0f * con_->lineWidth);  // as mjr_render draws mjGEOM_LINE
  draw();
  if (shadows && con_->shadowFBO) {
    gl.ActiveTexture(GL_TEXTURE1);
    gl.Enable(GL_TEXTURE_2D);
    for (GLenum coord : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
      gl.Enable(coord);
    gl.BindTexture(GL_TEXTURE_2D, con_->shadowTex);
    gl.Enable(GL_ALPHA_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE);
    draw();
  }
  gl.PopAttrib();
  gl.ActiveTexture(GL_TEXTURE0);
}

unsigned GlContext::gen_lists(int count) const {
  const unsigned first = osmesa().GenLists(count);
  if (first == 0) throw std::runtime_error("render: glGenLists failed");
  return first;
}

void GlContext::compile_calls(unsigned list, unsigned first, int count) const {
  const OsMesa& gl = osmesa();
  gl.NewList(list, GL_COMPILE);
  for (int i = 0; i < count; ++i) gl.CallList(first + static_cast<unsigned>(i));
  gl.EndList();
}

void GlContext::compile_plane_column(unsigned list, double x0, double x1,
                                     std::span<const double> y) const {
  const OsMesa& gl = osmesa();
  gl.NewList(list, GL_COMPILE);
  if (y.size() >= 2) {
    gl.Begin(GL_QUADS);
    gl.Normal3d(0.0, 0.0, 1.0);
    for (std::size_t j = 0; j + 1 < y.size(); ++j) {
      gl.Vertex3d(x0, y[j], 0.0);
      gl.Vertex3d(x1, y[j], 0.0);
      gl.Vertex3d(x1, y[j + 1], 0.0);
      gl.Vertex3d(x0, y[j + 1], 0.0);
    }
    gl.End();
  }
  gl.EndList();
}

void GlContext::read_pixels(Image& image) const {
  image.resize(width_, height_);
  mjr_readPixels(image.rgb.data(), nullptr, viewport(), con_.get());
  if (!pack_invert_) flip_rows(image);
}

}  // namespace skidpad

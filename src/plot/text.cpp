#include "skidpad/plot/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace skidpad {
namespace {

struct Glyph {
  int left = 0, top = 0;  // bitmap origin from the pen: right, up [px]
  int width = 0, rows = 0;
  long advance = 0;  // [1/64 px]
  std::vector<unsigned char> alpha;
};

// Decodes one UTF-8 code point at s[i], advancing i; '?' for a malformed sequence.
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  const int extra = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : -1;
  if (extra < 0 || i + extra > s.size()) return U'?';
  char32_t cp = c & (0x3f >> extra);
  for (int k = 0; k < extra; ++k) {
    const auto b = static_cast<unsigned char>(s[i]);
    if ((b & 0xc0) != 0x80) return U'?';
    cp = (cp << 6) | (b & 0x3f);
    ++i;
  }
  return cp;
}

}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = 0;  // the face's current size [px]
  std::map<std::pair<int, char32_t>, Glyph> glyphs;

  void set_size(int px) {
    if (px == size) return;
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px)) != 0)
      throw std::runtime_error("font: cannot set a size of " + std::to_string(px) + " px");
    size = px;
  }

  const Glyph& glyph(char32_t cp, int px) {
    const auto key = std::make_pair(px, cp);
    if (const auto it = glyphs.find(key); it != glyphs.end()) return it->second;
    set_size(px);
    Glyph g;
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      const FT_Bitmap& bm = slot->bitmap;
      g.left = slot->bitmap_left, g.top = slot->bitmap_top;
      g.width = static_cast<int>(bm.width), g.rows = static_cast<int>(bm.rows);
      g.advance = slot->advance.x;
      g.alpha.resize(static_cast<std::size_t>(g.width) * g.rows);
      for (int r = 0; r < g.rows; ++r)
        std::copy_n(bm.buffer + r * bm.pitch, g.width, g.alpha.begin() + r * g.width);
    }
    return glyphs.emplace(key, std::move(g)).first->second;
  }

  // Calls f(glyph, pen x [px]) for each code point of text, kerned.
  template <class F>
  long layout(std::string_view text, int px, F&& f) {
    long pen = 0;  // [1/64 px]
    FT_UInt previous = 0;
    for (std::size_t i = 0; i < text.size();) {
      const char32_t cp = next_code_point(text, i);
      const Glyph& g = glyph(cp, px);
      const FT_UInt index = FT_Get_Char_Index(face, cp);
      if (previous && index && FT_HAS_KERNING(face)) {
        FT_Vector k;
        if (FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &k) == 0) pen += k.x;
      }
      f(g, static_cast<int>((pen + 32) >> 6));
      pen += g.advance;
      previous = index;
    }
    return pen;
  }
};

Font::Font(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("font: cannot start FreeType");
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error(file.string() + ": not a font FreeType can open");
  }
}

Font::~Font() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

std::optional<std::filesystem::path> Font::find_default() {
  if (const char* env = std::getenv("SKIDPAD_FONT"); env && *env) {
    if (std::filesystem::is_regular_file(env)) return std::filesystem::path(env);
    return std::nullopt;
  }
  const std::filesystem::path debian = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::filesystem::is_regular_file(debian)) return debian;
  return std::nullopt;
}

int Font::width(std::string_view text, int size) const {
  return static_cast<int>((impl_->layout(text, size, [](const Glyph&, int) {}) + 63) >> 6);
}

TextMask Font::render(std::string_view text, int size) const {
  impl_->set_size(size);
  const FT_Size_Metrics& m = impl_->face->size->metrics;
  TextMask mask;
  mask.ascent = static_cast<int>((m.ascender + 63) >> 6);
  mask.height = mask.ascent + static_cast<int>((-m.descender + 63) >> 6);
  mask.width = width(text, size) + 1;  // + an italic or kerned overhang of a pixel
  mask.alpha.assign(static_cast<std::size_t>(mask.width) * mask.height, 0);
  impl_->layout(text, size, [&](const Glyph& g, int pen) {
    for (int r = 0; r < g.rows; ++r) {
      const int y = mask.ascent - g.top + r;
      if (y < 0 || y >= mask.height) continue;
      for (int c = 0; c < g.width; ++c) {
        const int x = pen + g.left + c;
        if (x < 0 || x >= mask.width) continue;
        unsigned char& a = mask.alpha[static_cast<std::size_t>(y) * mask.width + x];
        a = std::max(a, g.alpha[static_cast<std::size_t>(r) * g.width + c]);
      }
    }
  });
  return mask;
}

}  // namespace skidpad

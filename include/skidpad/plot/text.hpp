#pragma once
// Text for figures: one TrueType face (FreeType), antialiased, at whole pixel sizes.

#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace skidpad {

// A line of text rendered as coverage: alpha 0 (none) to 255 (full), row-major, top row
// first. The pen starts at column 0 on the row `ascent` (the baseline, counted from the top).
struct TextMask {
  int width = 0, height = 0;  // [px]
  int ascent = 0;             // rows above the baseline [px]
  std::vector<unsigned char> alpha;
};

// One face; glyphs are rendered once per size and kept. Not thread-safe.
class Font {
 public:
  // Throws std::runtime_error naming the file when FreeType cannot open it.
  explicit Font(const std::filesystem::path& file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // $SKIDPAD_FONT when set, else DejaVu Sans where Debian's fonts-dejavu-core installs it;
  // nullopt when the file is not there.
  static std::optional<std::filesystem::path> find_default();

  // `text` is UTF-8 (an invalid byte is drawn as '?'); `size` is the em height [px].
  TextMask render(std::string_view text, int size) const;
  int width(std::string_view text, int size) const;  // the pen's advance [px]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skidpad

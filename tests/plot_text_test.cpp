// Text for figures: DejaVu Sans through FreeType, as figure.png uses it.
#include "skidpad/plot/text.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <numeric>

namespace skidpad {
namespace {

const Font& font() {
  static const Font f(*Font::find_default());
  return f;
}

int ink(const TextMask& m) { return std::accumulate(m.alpha.begin(), m.alpha.end(), 0); }

TEST(Font, TheDefaultFaceIsInstalled) { ASSERT_TRUE(Font::find_default().has_value()); }

TEST(Font, RendersALineOfTextOnItsBaseline) {
  const TextMask m = font().render("t [s]", 13);
  EXPECT_EQ(m.width, font().width("t [s]", 13) + 1);
  EXPECT_GT(m.ascent, 8);
  EXPECT_LT(m.ascent, m.height);
  EXPECT_EQ(m.alpha.size(), static_cast<std::size_t>(m.width) * m.height);
  // Ink on the baseline's row above, none on the descender rows of a text without descenders
  // ("[" and "]" descend in DejaVu: use plain letters).
  const TextMask plain = font().render("tsm", 13);
  int below = 0;
  for (int r = plain.ascent + 1; r < plain.height; ++r)
    for (int c = 0; c < plain.width; ++c) below += plain.alpha[r * plain.width + c];
  EXPECT_EQ(below, 0);
  EXPECT_GT(ink(plain), 0);
}

TEST(Font, WidthGrowsWithTextAndSize) {
  EXPECT_EQ(font().width("", 13), 0);
  EXPECT_LT(font().width("0.5", 13), font().width("-0.005", 13));
  EXPECT_LT(font().width("x~ [m]", 13), font().width("x~ [m]", 26));
  EXPECT_GT(ink(font().render("W", 26)), 3 * ink(font().render("W", 13)));
}

TEST(Font, ABrokenUtf8ByteIsAQuestionMark) {
  EXPECT_EQ(font().width("a\xff" "b", 13), font().width("a?b", 13));
  EXPECT_EQ(font().width("\xc3", 13), font().width("?", 13));  // a sequence cut short
  EXPECT_GT(font().width("\xc3\xa9", 13), 0);                   // U+00E9 decodes to one glyph
  EXPECT_EQ(font().width("\xc3\xa9", 13), font().width("\xc3\xa9", 13));
}

TEST(Font, AFileThatIsNotAFontIsNamed) {
  try {
    Font f(SKIDPAD_SOURCE_DIR "/README.md");
    FAIL() << "opened README.md as a font";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("README.md"), std::string::npos) << e.what();
  }
}

TEST(Font, SkidpadFontChoosesTheFace) {
  ::setenv("SKIDPAD_FONT", "/no/such/font.ttf", 1);
  EXPECT_FALSE(Font::find_default().has_value());
  const auto mono = std::string("/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf");
  ::setenv("SKIDPAD_FONT", mono.c_str(), 1);
  EXPECT_EQ(Font::find_default(), std::filesystem::path(mono));
  ::unsetenv("SKIDPAD_FONT");
  // A monospaced face: every glyph the same advance.
  const Font f(mono);
  EXPECT_EQ(f.width("iiii", 13), f.width("WWWW", 13));
}

}  // namespace
}  // namespace skidpad

#pragma once
// Text for the HUD: DejaVu Sans (found through fontconfig, or the file named by XQUAD_FONT) rasterised once by
// FreeType into one coverage atlas, then blended into finished frames glyph by glyph.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/image.h"

namespace xquad {

/// The font file the HUD uses: $XQUAD_FONT when set, else fontconfig's file for the family "DejaVu Sans".
/// Throws EnvironmentError when there is none (Debian: apt-get install fonts-dejavu-core).
std::string FindHudFont();

/// An 8-bit colour of text [0..255 per channel].
struct TextColor {
  uint8_t r = 0, g = 0, b = 0;
};

/// Printable ASCII and the degree sign of one font at one pixel size, as a single coverage bitmap.
class FontAtlas {
 public:
  /// Rasterises the glyphs of `font_path` at `pixel_size` [px]; throws EnvironmentError when FreeType cannot
  /// read the file.
  FontAtlas(const std::string& font_path, int pixel_size);

  /// Blends `utf8` into `img` with its baseline at row `baseline_y`, starting at column `x` [px]; characters the
  /// atlas lacks, and U+FFFD for each ill-formed part of `utf8` (NextCodePoint), are drawn as '?'. Returns the x
  /// after the last character.
  int Draw(Image* img, int x, int baseline_y, std::string_view utf8, TextColor color) const;
  /// How wide `utf8` would be drawn [px].
  int Width(std::string_view utf8) const;

  int ascent() const { return ascent_; }            ///< pixels above the baseline
  int line_height() const { return line_height_; }  ///< baseline to baseline [px]

 private:
  struct Glyph {
    int x = 0, y = 0, w = 0, h = 0;  // rectangle in the atlas [px]
    int left = 0, top = 0;           // bitmap offset from the pen: right, and up from the baseline [px]
    int advance = 0;                 // pen step [px]
  };
  const Glyph& GlyphOf(char32_t c) const;

  static constexpr char32_t kFirst = 32, kLast = 126;  // printable ASCII
  std::array<Glyph, kLast - kFirst + 2> glyphs_{};     // ASCII, then the degree sign
  int atlas_w_ = 0, atlas_h_ = 0;
  std::vector<uint8_t> coverage_;  // atlas_w_ * atlas_h_, row 0 at the top
  int ascent_ = 0, line_height_ = 0;
};

}  // namespace xquad

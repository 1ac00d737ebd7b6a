#include "render/font_atlas.h"

#include <fmt/format.h>
#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "config/input_error.h"
#include "render/utf8.h"

namespace xquad {

namespace {

constexpr const char* kFamily = "DejaVu Sans";
constexpr const char* kInstallHint = "Debian: apt-get install fonts-dejavu-core";
constexpr char32_t kDegree = 0xB0;

}  // namespace

std::string FindHudFont() {
  if (const char* env = std::getenv("XQUAD_FONT"); env != nullptr && *env != '\0') return env;
  // fontconfig always answers with some font: take it only when it is the family asked for.
  std::string file, family;
  FcConfig* config = FcInitLoadConfigAndFonts();
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(kFamily));
  if (config != nullptr && pattern != nullptr) {
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern* match = FcFontMatch(config, pattern, &result);
    FcChar8* value = nullptr;
    if (match != nullptr && FcPatternGetString(match, FC_FILE, 0, &value) == FcResultMatch) {
      file = reinterpret_cast<const char*>(value);
    }
    if (match != nullptr && FcPatternGetString(match, FC_FAMILY, 0, &value) == FcResultMatch) {
      family = reinterpret_cast<const char*>(value);
    }
    if (match != nullptr) FcPatternDestroy(match);
  }
  if (pattern != nullptr) FcPatternDestroy(pattern);
  if (config != nullptr) FcConfigDestroy(config);
  if (file.empty() || family != kFamily) {
    throw EnvironmentError(
        fmt::format("font: fontconfig has no '{}' for the render HUD (closest: '{}'); {}, or set "
                    "XQUAD_FONT to a TrueType file",
                    kFamily, family, kInstallHint));
  }
  return file;
}

FontAtlas::FontAtlas(const std::string& font_path, int pixel_size) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib) != 0) throw EnvironmentError("font: FreeType cannot start");
  const std::unique_ptr<FT_LibraryRec_, FT_Error (*)(FT_Library)> lib_guard(lib, FT_Done_FreeType);
  FT_Face face = nullptr;
  if (FT_New_Face(lib, font_path.c_str(), 0, &face) != 0) {
    throw EnvironmentError(fmt::format("font: {}: FreeType cannot read it as a font ({})", font_path, kInstallHint));
  }
  const std::unique_ptr<FT_FaceRec_, FT_Error (*)(FT_Face)> face_guard(face, FT_Done_Face);
  if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    throw EnvironmentError(fmt::format("font: {}: no {} px size", font_path, pixel_size));
  }
  ascent_ = static_cast<int>(face->size->metrics.ascender >> 6);
  line_height_ = static_cast<int>(face->size->metrics.height >> 6);

  // Two passes: sizes first (one row of glyphs side by side), then the bitmaps into their places.
  std::vector<char32_t> codes;
  for (char32_t c = kFirst; c <= kLast; ++c) codes.push_back(c);
  codes.push_back(kDegree);
  std::vector<std::vector<uint8_t>> bitmaps(codes.size());
  int x = 0;
  for (size_t i = 0; i < codes.size(); ++i) {
    if (FT_Load_Char(face, codes[i], FT_LOAD_RENDER) != 0) {
      throw EnvironmentError(fmt::format("font: {}: cannot render U+{:04X}", font_path, static_cast<int>(codes[i])));
    }
    const FT_GlyphSlot g = face->glyph;
    Glyph& out = glyphs_[i];
    out = {x,
           0,
           static_cast<int>(g->bitmap.width),
           static_cast<int>(g->bitmap.rows),
           g->bitmap_left,
           g->bitmap_top,
           static_cast<int>(g->advance.x >> 6)};
    bitmaps[i].resize(static_cast<size_t>(out.w) * out.h);
    for (int r = 0; r < out.h; ++r) {
      std::copy_n(g->bitmap.buffer + static_cast<std::ptrdiff_t>(r) * g->bitmap.pitch, out.w,
                  bitmaps[i].begin() + static_cast<std::ptrdiff_t>(r) * out.w);
    }
    x += out.w + 1;
    atlas_h_ = std::max(atlas_h_, out.h);
  }
  atlas_w_ = x;
  coverage_.assign(static_cast<size_t>(atlas_w_) * atlas_h_, 0);
  for (size_t i = 0; i < codes.size(); ++i) {
    const Glyph& g = glyphs_[i];
    for (int r = 0; r < g.h; ++r) {
      std::copy_n(bitmaps[i].begin() + static_cast<std::ptrdiff_t>(r) * g.w, g.w,
                  coverage_.begin() + static_cast<std::ptrdiff_t>(r) * atlas_w_ + g.x);
    }
  }
}

const FontAtlas::Glyph& FontAtlas::GlyphOf(char32_t c) const {
  if (c >= kFirst && c <= kLast) return glyphs_[c - kFirst];
  if (c == kDegree) return glyphs_[kLast - kFirst + 1];
  return glyphs_['?' - kFirst];
}

int FontAtlas::Width(std::string_view utf8) const {
  int w = 0;
  for (size_t i = 0; i < utf8.size();) w += GlyphOf(NextCodePoint(utf8, &i)).advance;
  return w;
}

int FontAtlas::Draw(Image* img, int x, int baseline_y, std::string_view utf8, TextColor color) const {
  const uint8_t rgb[3] = {color.r, color.g, color.b};
  for (size_t i = 0; i < utf8.size();) {
    const Glyph& g = GlyphOf(NextCodePoint(utf8, &i));
    const int x0 = x + g.left, y0 = baseline_y - g.top;
    for (int r = std::max(0, -y0); r < g.h && y0 + r < img->height; ++r) {
      const uint8_t* src = &coverage_[static_cast<size_t>(r) * atlas_w_ + g.x];
      for (int c = std::max(0, -x0); c < g.w && x0 + c < img->width; ++c) {
        const int a = src[c];
        if (a == 0) continue;
        uint8_t* dst = &img->rgb[(static_cast<size_t>(y0 + r) * img->width + (x0 + c)) * 3];
        for (int k = 0; k < 3; ++k) dst[k] = static_cast<uint8_t>((rgb[k] * a + dst[k] * (255 - a) + 127) / 255);
      }
    }
    x += g.advance;
  }
  return x;
}

}  // namespace xquad

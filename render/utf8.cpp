#include "render/utf8.h"

namespace xquad {

char32_t NextCodePoint(std::string_view s, size_t* i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte((*i)++);
  if (lead < 0x80) return lead;
  // The lead byte sets how many bytes follow and the range of the first of them; the others are 80..BF.
  int follow = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  char32_t c = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    follow = 1, c = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    follow = 2, c = lead & 0x0F;
    if (lead == 0xE0) lo = 0xA0;  // below: an overlong form of U+0000..U+07FF
    if (lead == 0xED) hi = 0x9F;  // above: the surrogates U+D800..U+DFFF
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    follow = 3, c = lead & 0x07;
    if (lead == 0xF0) lo = 0x90;  // below: an overlong form of U+0000..U+FFFF
    if (lead == 0xF4) hi = 0x8F;  // above: beyond U+10FFFF
  } else {
    return kReplacementCharacter;  // 80..BF (a stray continuation byte), C0, C1 (overlong), F5..FF
  }
  for (int k = 0; k < follow; ++k, lo = 0x80, hi = 0xBF) {
    if (*i >= s.size() || byte(*i) < lo || byte(*i) > hi) return kReplacementCharacter;  // the byte is not taken
    c = (c << 6) | (byte((*i)++) & 0x3F);
  }
  return c;
}

}  // namespace xquad

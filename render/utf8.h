#pragma once
// UTF-8 decoding for the HUD's text.

#include <string_view>

namespace xquad {

/// What an ill-formed UTF-8 sequence decodes to: U+FFFD REPLACEMENT CHARACTER.
inline constexpr char32_t kReplacementCharacter = 0xFFFD;

/// The code point of the UTF-8 sequence at `*i` of `s` (*i < s.size()); advances *i past it. Well-formed UTF-8
/// is Unicode's (chapter 3, Table 3-7): 1 to 4 bytes, no overlong form, no surrogate, nothing above U+10FFFF.
/// Anything else gives U+FFFD once per maximal subpart (a lead byte and the continuation bytes that fit it, or
/// one stray byte), Unicode's recommended practice, and decoding goes on at the next byte.
char32_t NextCodePoint(std::string_view s, size_t* i);

}  // namespace xquad

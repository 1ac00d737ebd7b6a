// The HUD's UTF-8 decoder against the Unicode standard: well-formed sequences of 1 to 4 bytes give their code
// points, ill-formed ones give U+FFFD once per maximal subpart (chapter 3's recommended practice and its examples).

#include "render/utf8.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace xquad {
namespace {

// Every code point of `s`, in order.
std::vector<char32_t> Decode(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) out.push_back(NextCodePoint(s, &i));
  return out;
}

constexpr char32_t kFffd = kReplacementCharacter;

TEST(Utf8, DecodesOneToFourByteSequences) {
  EXPECT_EQ(Decode("A~"), (std::vector<char32_t>{0x41, 0x7E}));
  EXPECT_EQ(Decode("\x7F"), (std::vector<char32_t>{0x7F}));                 // the last 1-byte code point
  EXPECT_EQ(Decode("\xC2\x80"), (std::vector<char32_t>{0x80}));             // the first 2-byte one
  EXPECT_EQ(Decode("\xC2\xB0"), (std::vector<char32_t>{0xB0}));             // the degree sign
  EXPECT_EQ(Decode("\xDF\xBF"), (std::vector<char32_t>{0x7FF}));            // the last 2-byte one
  EXPECT_EQ(Decode("\xE0\xA0\x80"), (std::vector<char32_t>{0x800}));        // the first 3-byte one
  EXPECT_EQ(Decode("\xE2\x82\xAC"), (std::vector<char32_t>{0x20AC}));       // the euro sign
  EXPECT_EQ(Decode("\xED\x9F\xBF"), (std::vector<char32_t>{0xD7FF}));       // just below the surrogates
  EXPECT_EQ(Decode("\xEF\xBF\xBD"), (std::vector<char32_t>{0xFFFD}));       // U+FFFD itself, well formed
  EXPECT_EQ(Decode("\xF0\x90\x80\x80"), (std::vector<char32_t>{0x10000}));  // the first 4-byte one
  EXPECT_EQ(Decode("\xF0\x9F\x98\x80"), (std::vector<char32_t>{0x1F600}));
  EXPECT_EQ(Decode("\xF4\x8F\xBF\xBF"), (std::vector<char32_t>{0x10FFFF}));  // the last code point
  EXPECT_EQ(Decode("t = 1 \xC2\xB0\xE2\x82\xAC"), (std::vector<char32_t>{'t', ' ', '=', ' ', '1', ' ', 0xB0, 0x20AC}));
}

TEST(Utf8, IllFormedBytesBecomeOneReplacementPerMaximalSubpart) {
  // The Unicode standard's example (chapter 3, "U+FFFD Substitution of Maximal Subparts"): a truncated 4-byte and
  // 3-byte sequence, a lone lead byte, stray continuation bytes.
  EXPECT_EQ(Decode("\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64"),
            (std::vector<char32_t>{0x61, kFffd, kFffd, kFffd, 0x62, kFffd, 0x63, kFffd, kFffd, 0x64}));
  // Bytes that start no well-formed sequence each give one: overlong leads C0 and C1, F5..FF.
  EXPECT_EQ(Decode("\xC0\xAF"), (std::vector<char32_t>{kFffd, kFffd}));
  EXPECT_EQ(Decode("\xC1\xBF"), (std::vector<char32_t>{kFffd, kFffd}));
  EXPECT_EQ(Decode("\xF5\x80\x80\x80"), (std::vector<char32_t>{kFffd, kFffd, kFffd, kFffd}));
  EXPECT_EQ(Decode("\xFF"
                   "A"),
            (std::vector<char32_t>{kFffd, 'A'}));
  // A second byte outside its lead's range ends the sequence at the lead: overlong 3- and 4-byte forms, a
  // surrogate, a code point beyond U+10FFFF.
  EXPECT_EQ(Decode("\xE0\x80\xAF"), (std::vector<char32_t>{kFffd, kFffd, kFffd}));
  EXPECT_EQ(Decode("\xF0\x80\x80\xAF"), (std::vector<char32_t>{kFffd, kFffd, kFffd, kFffd}));
  EXPECT_EQ(Decode("\xED\xA0\x80"), (std::vector<char32_t>{kFffd, kFffd, kFffd}));
  EXPECT_EQ(Decode("\xF4\x90\x80\x80"), (std::vector<char32_t>{kFffd, kFffd, kFffd, kFffd}));
  // A truncated sequence at the end, and one cut short by ASCII, which is kept.
  EXPECT_EQ(Decode("\xE2\x82"), (std::vector<char32_t>{kFffd}));
  EXPECT_EQ(Decode("\xF0\x9F\x98"
                   "A"),
            (std::vector<char32_t>{kFffd, 'A'}));
  EXPECT_EQ(Decode("\xC2"), (std::vector<char32_t>{kFffd}));
}

TEST(Utf8, AdvancesPastWhatItDecoded) {
  const std::string s = "\xF0\x9F\x98\x80\xE2\x82";
  size_t i = 0;
  EXPECT_EQ(NextCodePoint(s, &i), 0x1F600u);
  EXPECT_EQ(i, 4u);
  EXPECT_EQ(NextCodePoint(s, &i), kFffd);
  EXPECT_EQ(i, s.size());  // the truncated tail is one maximal subpart, taken whole
}

}  // namespace
}  // namespace xquad

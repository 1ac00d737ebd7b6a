#include "config/decode.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace xquad {
namespace {

// yaml-cpp's own reading of a scalar as a double (its stream conversion), or nullopt when it refuses the text.
std::optional<double> YamlCppDouble(const std::string& text) {
  try {
    return YAML::Node(text).as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

// Every number text the fast path takes reads as yaml-cpp reads it, to the bit: doubles from random bit patterns
// (seeded), written shortest, with 17 and with 3 significant digits, in fixed and exponent forms, negated.
TEST(Decoder, PlainNumbersReadAsYamlCppReadsThem) {
  std::mt19937_64 rng(7);
  std::vector<std::string> texts = {"0", "-0", "1", "0.097", "1.368e-4", "6.84e-5", "1e5", "1E+5", "-.5", ".5", "5.",
                                    "007", "0.1000000000000000055511151231257827", "2.2250738585072014e-308",
                                    "4.9406564584124654e-324", "1.7976931348623157e308"};
  for (int i = 0; i < 20000; ++i) {
    double v;
    const std::uint64_t bits = rng();
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    char buf[64];
    texts.emplace_back(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    std::snprintf(buf, sizeof buf, "%.17g", v);
    texts.emplace_back(buf);
    std::snprintf(buf, sizeof buf, "%.3e", v);
    texts.emplace_back(buf);
    std::snprintf(buf, sizeof buf, "%.6f", std::fmod(v, 1e6));
    texts.emplace_back(buf);
  }
  int taken = 0;
  for (const std::string& t : texts) {
    double fast = 0.0;
    if (!ParsePlainNumber(t, &fast)) continue;
    ++taken;
    const std::optional<double> slow = YamlCppDouble(t);
    ASSERT_TRUE(slow.has_value()) << t;
    ASSERT_EQ(std::memcmp(&fast, &*slow, sizeof fast), 0) << t << ": " << fast << " vs " << *slow;
  }
  EXPECT_GT(taken, 60000);  // nearly all of them: the fast path is the common one
}

// What the fast path leaves to yaml-cpp: other notations, and numbers beyond a double's range.
TEST(Decoder, PlainNumberRefusesOtherText) {
  for (const char* t : {"", "-", ".", "+1", "0x10", ".inf", "-.inf", ".nan", "1e400", "-1e400", "1 ", " 1", "1e",
                        "1.2.3", "1,5", "one"}) {
    double v = 0.0;
    EXPECT_FALSE(ParsePlainNumber(t, &v)) << t;
  }
}

// Integers: decimal without a leading zero, as yaml-cpp reads them; octal and hex text is left to it.
TEST(Decoder, PlainIntegersReadAsYamlCppReadsThem) {
  for (const char* t : {"0", "-0", "7", "42", "-42", "9223372036854775807", "-9223372036854775808"}) {
    long long v = 1;
    ASSERT_TRUE(ParsePlainInteger(t, &v)) << t;
    EXPECT_EQ(v, YAML::Node(std::string(t)).as<long long>()) << t;
  }
  for (const char* t : {"010", "0x10", "+1", "1.0", "1e3", "9223372036854775808", "", "-"}) {
    long long v = 0;
    EXPECT_FALSE(ParsePlainInteger(t, &v)) << t;
  }
}

}  // namespace
}  // namespace xquad

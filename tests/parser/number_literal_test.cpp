// Numbers read to exactly the double OpenSCAD 2021.01 gets: its lexer converts a number token with
// boost::lexical_cast<double>, which is the oracle here. Where lexical_cast fails (overflow:
// OpenSCAD then drops the token) we read inf.
#include <gtest/gtest.h>

#include <bit>
#include <boost/lexical_cast.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "parser/number_literal.hpp"

namespace csgeval::parser {
namespace {

double read(const std::string& token, std::size_t* consumed = nullptr) {
  const char* p = token.data();
  double value = -12345;
  EXPECT_TRUE(scan_number(p, token.data() + token.size(), value)) << token;
  if (consumed) *consumed = std::size_t(p - token.data());
  return value;
}

double openscad_value(const std::string& token) {
  try {
    return boost::lexical_cast<double>(token);
  } catch (const boost::bad_lexical_cast&) {
    return std::numeric_limits<double>::infinity();
  }
}

void expect_as_openscad(const std::string& token) {
  double ours = read(token);
  double theirs = openscad_value(token);
  EXPECT_EQ(std::bit_cast<uint64_t>(ours), std::bit_cast<uint64_t>(theirs))
      << token << ": " << ours << " vs " << theirs;
}

TEST(NumberLiteral, TokenShapesOfTheLexer) {
  struct Case {
    std::string text;
    double value;
    std::size_t length;  // of the token at the start of `text`
  };
  for (const Case& c : std::vector<Case>{{"12", 12, 2}, {"1.", 1, 2}, {".25", 0.25, 3}, {"1.5e3x", 1500, 5},
                                         {"2E-2", 0.02, 4}, {"1e+06", 1e6, 5},
                                         {"1e", 1, 1},  // "1" then the word "e"
                                         {"3e+", 3, 1}, {"1.2.3", 1.2, 3}}) {
    std::size_t length;
    EXPECT_EQ(read(c.text, &length), c.value) << c.text;
    EXPECT_EQ(length, c.length) << c.text;
  }
}

TEST(NumberLiteral, NotNumbers) {
  for (std::string token : {"", ".", ".e5", "e5", "-1", "+1", "inf", "x1"}) {
    const char* p = token.data();
    double value = 7;
    EXPECT_FALSE(scan_number(p, p + token.size(), value)) << token;
    EXPECT_EQ(p, token.data());
    EXPECT_EQ(value, 7);
  }
}

TEST(NumberLiteral, WholeTokens) {
  EXPECT_TRUE(is_number_token("123"));
  EXPECT_TRUE(is_number_token("1e5"));
  EXPECT_TRUE(is_number_token("1.5"));
  EXPECT_FALSE(is_number_token("1e5x"));
  EXPECT_FALSE(is_number_token("12abc"));
  EXPECT_FALSE(is_number_token("abc"));
  EXPECT_FALSE(is_number_token(""));
}

TEST(NumberLiteral, OverflowIsInfinityAndUnderflowIsZero) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(read("1e999"), inf);
  EXPECT_EQ(read("1.7976931348623159e308"), inf);
  EXPECT_EQ(read("1" + std::string(400, '0')), inf);
  EXPECT_EQ(read("0.0001e999999999999999999999999"), inf);
  EXPECT_EQ(read("9e" + std::string(100, '9')), inf);  // exponents beyond any integer type
  EXPECT_EQ(read("9e-" + std::string(100, '9')), 0);
  EXPECT_EQ(read(std::string(500, '9') + "e" + std::string(100, '9')), inf);
  EXPECT_EQ(read("1e-400"), 0);
  EXPECT_EQ(read("2.4e-324"), 0);
  EXPECT_EQ(read("0." + std::string(400, '0') + "1"), 0);
  EXPECT_EQ(read("1" + std::string(400, '0') + "e-999"), 0);
  EXPECT_EQ(read("1" + std::string(400, '0') + "e-100"), 1e300);
  EXPECT_EQ(read("1.7976931348623157e308"), std::numeric_limits<double>::max());
  EXPECT_EQ(read("4.9406564584124654e-324"), std::numeric_limits<double>::denorm_min());
}

TEST(NumberLiteral, ExactlyAsOpenScadOnCornerCases) {
  for (std::string token : {"0.1", "0.866025", "1e23", "8.589973e9", "2.2250738585072011e-308",
                            "2.2250738585072012e-308", "4.9e-324", "2.5e-324", "1e-320",
                            "9007199254740993", "0.30000000000000004", "123456789012345678901234567890",
                            "1.00000000000000011102230246251565404236316680908203125",
                            "1.00000000000000011102230246251565404236316680908203124"}) {
    expect_as_openscad(token);
  }
}

TEST(NumberLiteral, ExactlyAsOpenScadOnRandomTokens) {
  std::mt19937_64 random(2021);
  auto digits = [&](std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += char('0' + random() % 10);
    return s;
  };
  for (int i = 0; i < 200'000; ++i) {
    std::string token = digits(1 + random() % 20);
    if (random() % 2) token.append(".").append(digits(random() % 20));
    if (random() % 2) token.append(random() % 2 ? "e-" : "e").append(std::to_string(random() % 340));
    expect_as_openscad(token);
  }
  for (int i = 0; i < 2'000; ++i) {  // long mantissas, where shortcuts in conversion go wrong
    expect_as_openscad(digits(1 + random() % 800).append("e-").append(std::to_string(random() % 700)));
  }
}

TEST(NumberLiteral, WrittenShortestAndReadBackExactly) {
  auto written = [](double d) {
    std::string s;
    append_number(s, d);
    return s;
  };
  EXPECT_EQ(written(12), "12");
  EXPECT_EQ(written(0.5), "0.5");
  EXPECT_EQ(written(0.866025), "0.866025");
  EXPECT_EQ(written(1e6), "1e+06");
  EXPECT_EQ(written(-0.0), "-0");
  EXPECT_EQ(written(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(written(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(written(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(written(-std::numeric_limits<double>::quiet_NaN()), "-nan");

  std::mt19937_64 random(7);
  for (int i = 0; i < 100'000; ++i) {
    double d = std::bit_cast<double>(random());
    if (!std::isfinite(d)) continue;
    std::string s = written(std::fabs(d));
    EXPECT_EQ(std::bit_cast<uint64_t>(read(s)), std::bit_cast<uint64_t>(std::fabs(d))) << s;
  }
}

}  // namespace
}  // namespace csgeval::parser

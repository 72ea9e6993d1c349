// String literals read as OpenSCAD 2021.01's lexer reads them (checked against openscad 2021.01:
// `echo(str("a\qb"))` prints "aqb", `"\x80"` is "x80", a raw line break inside a string vanishes).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "parser/string_literal.hpp"

namespace csgeval::parser {
namespace {

// The contents of the literal `text`, which must be complete and all of `text`.
std::string read(const std::string& text) {
  const char* p = text.data();
  std::string out = "garbage";
  EXPECT_EQ(scan_string(p, text.data() + text.size(), out), StringScan::kOk) << text;
  EXPECT_EQ(p, text.data() + text.size()) << text;
  return out;
}

TEST(StringLiteral, PlainText) {
  EXPECT_EQ(read(R"("")"), "");
  EXPECT_EQ(read(R"("bunnies/bunny_75k.stl")"), "bunnies/bunny_75k.stl");
  EXPECT_EQ(read("\"DejaVu Sans Mono:style=Bold \xC3\xA9\""), "DejaVu Sans Mono:style=Bold \xC3\xA9");
  EXPECT_EQ(read("\"\xFF\xFE invalid UTF-8 is kept\""), "\xFF\xFE invalid UTF-8 is kept");
  EXPECT_EQ(read("\"tab\tinside\""), "tab\tinside");
}

TEST(StringLiteral, Escapes) {
  EXPECT_EQ(read(R"("\n\t\r\\\"")"), "\n\t\r\\\"");
  EXPECT_EQ(read(R"("\x41\x7f\x7F\x09")"), "A\x7F\x7F\t");
  EXPECT_EQ(read(R"("\u00e9\u20AC\U01F600")"), "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
  EXPECT_EQ(read(R"("\u004100")"), "A00");  // four hex digits exactly
}

TEST(StringLiteral, OpenScadQuirks) {
  EXPECT_EQ(read(R"("a\qb")"), "aqb");        // unknown escape: the backslash is dropped
  EXPECT_EQ(read(R"("\x80")"), "x80");        // \x takes 00..7F only
  EXPECT_EQ(read(R"("\x4")"), "x4");          // and exactly two digits
  EXPECT_EQ(read(R"("\U1F600")"), "U1F600");  // \U takes exactly six digits
  EXPECT_EQ(read(R"("\x00|\u0000|\U000000")"), " | | ");  // NUL becomes a space
  EXPECT_EQ(read(R"("\uD800|\U110000")"), " | ");        // so does what is not a scalar value
  EXPECT_EQ(read("\"line1\nline2\r\n\""), "line1line2");  // raw line breaks vanish
  EXPECT_EQ(read("\"a\\\nb\""), "ab");
}

TEST(StringLiteral, Unterminated) {
  for (std::string text : {"\"", "\"abc", "\"abc\\\"", "\"abc\\"}) {
    const char* p = text.data();
    std::string out;
    EXPECT_EQ(scan_string(p, text.data() + text.size(), out), StringScan::kUnterminated) << text;
    EXPECT_EQ(p, text.data() + text.size());
  }
}

TEST(StringLiteral, NotAString) {
  std::string text = "abc\"";
  const char* p = text.data();
  std::string out;
  EXPECT_EQ(scan_string(p, p + text.size(), out), StringScan::kNotAString);
  EXPECT_EQ(p, text.data());
}

TEST(StringLiteral, NulByte) {
  std::string text("\"ab\0c\"", 6);
  const char* p = text.data();
  std::string out;
  EXPECT_EQ(scan_string(p, p + text.size(), out), StringScan::kNulByte);
  EXPECT_EQ(p, text.data() + 3);
}

TEST(StringLiteral, QuotedLikeOpenScadForTheCommonEscapes) {
  std::string out;
  append_quoted(out, "a\"b\\c\nd\re\tf");
  EXPECT_EQ(out, R"("a\"b\\c\nd\re\tf")");  // value.cc QuotedString
  out.clear();
  append_quoted(out, "\x01\x1F\x7F\xC3\xA9");
  EXPECT_EQ(out, "\"\\x01\\x1F\\x7F\xC3\xA9\"");
}

TEST(StringLiteral, EveryByteStringReadsBack) {
  std::mt19937 random(99);
  for (int i = 0; i < 20'000; ++i) {
    std::string s;
    for (int n = random() % 24; n > 0; --n) s += char(1 + random() % 255);  // any byte but NUL
    std::string quoted;
    append_quoted(quoted, s);
    EXPECT_EQ(read(quoted), s);
  }
}

}  // namespace
}  // namespace csgeval::parser

#include <gtest/gtest.h>

#include <string>

#include "parser/blanks.hpp"

namespace csgeval::parser {
namespace {

// How many bytes skip_blanks() passes over at the start of `text`.
std::size_t skipped(const std::string& text, BlankScan expected = BlankScan::kOk) {
  const char* p = text.data();
  EXPECT_EQ(skip_blanks(p, text.data() + text.size()), expected) << text;
  return std::size_t(p - text.data());
}

TEST(Blanks, WhitespaceOpenScadSkips) {
  EXPECT_EQ(skipped(" \t\r\n x"), 5u);
  EXPECT_EQ(skipped("\xC2\xA0x"), 2u);
  EXPECT_EQ(skipped("\xA0\xC2\xC2x"), 3u);  // lexer.l: [\xc2\xa0]+, byte by byte
  EXPECT_EQ(skipped("\fx"), 0u);            // not a blank for OpenSCAD
  EXPECT_EQ(skipped("\vx"), 0u);
  EXPECT_EQ(skipped("x "), 0u);
  EXPECT_EQ(skipped(""), 0u);
}

TEST(Blanks, Comments) {
  EXPECT_EQ(skipped("// a\n x"), 6u);
  EXPECT_EQ(skipped("// to the end"), 13u);
  EXPECT_EQ(skipped("/* a */x"), 7u);
  EXPECT_EQ(skipped("/**/x"), 4u);
  EXPECT_EQ(skipped("/***/x"), 5u);
  EXPECT_EQ(skipped("/* // */x"), 8u);
  EXPECT_EQ(skipped("/* a */ // b\n /* c\n */ x"), 23u);
  EXPECT_EQ(skipped("/x"), 0u);
  EXPECT_EQ(skipped("/"), 0u);
}

TEST(Blanks, UnterminatedCommentStopsAtItsStart) {
  EXPECT_EQ(skipped("  /* a", BlankScan::kUnterminatedComment), 2u);
  EXPECT_EQ(skipped("/*/", BlankScan::kUnterminatedComment), 0u);
  EXPECT_EQ(skipped("/* */ /* *", BlankScan::kUnterminatedComment), 6u);
}

}  // namespace
}  // namespace csgeval::parser

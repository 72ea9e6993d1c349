#include "tests/parser/test_support.hpp"

namespace csgeval::parser::testing {
namespace {

bool same(std::string_view a, std::string_view b) { return equal_ignoring_locations(parse_text(a), parse_text(b)); }

TEST(AstCompare, LayoutAndLocationsDoNotMatter) {
  EXPECT_TRUE(same("a(1, b = [2, nan]) { c(); }", "\n\n  a( 1,b=[ 2,nan ] ){c();}"));
  EXPECT_TRUE(same("a() { { b(); } }", "a() b();"));
  EXPECT_TRUE(same("", ";"));
}

TEST(AstCompare, EveryOtherDifferenceDoes) {
  EXPECT_FALSE(same("a();", "b();"));
  EXPECT_FALSE(same("a();", "#a();"));
  EXPECT_FALSE(same("a(1);", "a(x = 1);"));
  EXPECT_FALSE(same("a(1);", "a(2);"));
  EXPECT_FALSE(same("a(1);", "a(1, 1);"));
  EXPECT_FALSE(same("a(0);", "a(-0);"));
  EXPECT_FALSE(same("a(nan);", "a(-nan);"));
  EXPECT_FALSE(same("a(\"1\");", "a(1);"));
  EXPECT_FALSE(same("a() { b(); }", "a() { b(); b(); }"));
  EXPECT_FALSE(same("a() { b() { c(); } }", "a() { b() { d(); } }"));
  EXPECT_FALSE(same("a(); b();", "a();"));
}

}  // namespace
}  // namespace csgeval::parser::testing

// Deep nesting is either read or refused with a message; it never exhausts the stack, in parsing,
// in to_csg or in destroying the Ast.
#include "base/large_stack.hpp"
#include "tests/parser/test_support.hpp"

namespace csgeval::parser::testing {
namespace {

std::string repeat(std::string_view piece, std::size_t n) {
  std::string s;
  s.reserve(piece.size() * n);
  for (std::size_t i = 0; i < n; ++i) s += piece;
  return s;
}

std::size_t depth(const Ast& ast) {
  std::size_t d = 0;
  for (const Node* n = ast.roots.empty() ? nullptr : &ast.roots[0]; n; n = n->children.empty() ? nullptr : &n->children[0]) ++d;
  return d;
}

TEST(Nesting, StatementsAtTheLimitAreRead) {
  std::size_t n = kMaxStatementDepth;
  std::string text = repeat("group() {\n", n) + "cube();\n" + repeat("}\n", n);
  Ast ast = parse_text(text);
  EXPECT_EQ(depth(ast), n + 1);
  std::string written = to_csg(ast);
  EXPECT_EQ(written.size(), text.size() + n * n);  // plus a tab per level on every line
  EXPECT_TRUE(equal_ignoring_locations(parse_text(written), ast));
}

TEST(Nesting, HundredThousandBlocksAreRefused) {
  EXPECT_EQ(parse_error(repeat("group() {\n", 100'000)),
            "t.csg:10001:1: statements nested deeper than 10000 levels are not supported");
}

TEST(Nesting, HundredThousandBareBlocksAreRefused) {
  EXPECT_EQ(parse_error(repeat("{", 100'000) + repeat("}", 100'000)),
            "t.csg:1:10001: statements nested deeper than 10000 levels are not supported");
}

TEST(Nesting, HundredThousandSingleChildrenAreRefused) {
  EXPECT_EQ(parse_error(repeat("a() ", 100'000) + ";"),
            "t.csg:1:40001: statements nested deeper than 10000 levels are not supported");
}

TEST(Nesting, ManyClosingBracesAreAnError) {
  EXPECT_EQ(parse_error("a() {}" + repeat("}", 100'000)), "t.csg:1:7: expected a statement, found '}'");
}

// The deepest vectors are read on a large stack, as the CLI and the library read every model
// (base/large_stack.hpp): the parser's frames are several times larger in a sanitizer build.
TEST(Nesting, VectorsAtTheLimitAreRead) {
  run_with_large_stack([] {
    std::size_t n = kMaxVectorDepth;
    Ast ast = parse_text("f(" + repeat("[", n) + "1" + repeat("]", n) + ");");
    const Value* v = &ast.roots.at(0).arguments.at(0).value;
    std::size_t levels = 0;
    while (v->is_vector()) {
      ++levels;
      v = &v->vector().at(0);
    }
    EXPECT_EQ(levels, n);
    EXPECT_EQ(*v, number(1));
    EXPECT_EQ(parse_text(to_csg(ast)), ast);
  });
}

TEST(Nesting, HundredThousandVectorsAreRefused) {
  run_with_large_stack([] {
    EXPECT_EQ(parse_error("cube(" + repeat("[", 100'000) + repeat("]", 100'000) + ");"),
              "t.csg:1:1006: vectors nested deeper than 1000 levels are not supported");
  });
}

TEST(Nesting, LongRunsOfSignsAreALoop) {
  Ast ast = parse_text("f(" + repeat("-", 100'000) + "1, " + repeat("- ", 100'001) + "2);");
  EXPECT_EQ(ast.roots.at(0).arguments.at(0).value, number(1));
  EXPECT_EQ(ast.roots.at(0).arguments.at(1).value, number(-2));
}

TEST(Nesting, ToCsgRefusesWhatCannotBeReadBack) {
  Ast deep{"t.csg", {}};
  Node* n = &deep.roots.emplace_back();
  for (std::size_t i = 0; i <= kMaxStatementDepth; ++i) {
    n->name = "group";
    n = &n->children.emplace_back();
  }
  n->name = "cube";
  EXPECT_THROW(to_csg(deep), Error);
}

}  // namespace
}  // namespace csgeval::parser::testing

// Every grammar feature, with the Ast it must produce and its locations.
#include <cmath>
#include <limits>

#include "tests/parser/test_support.hpp"

namespace csgeval::parser::testing {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

TEST(Grammar, CallWithNamedArguments) {
  Ast ast = parse_text("cube(size = [1, 2, 3], center = true);");
  EXPECT_EQ(ast.file, "t.csg");
  ASSERT_EQ(ast.roots.size(), 1u);
  const Node& cube = ast.roots[0];
  EXPECT_EQ(cube.name, "cube");
  EXPECT_EQ(cube.location, at(1, 1));
  EXPECT_EQ(cube.modifiers, kNoModifier);
  EXPECT_TRUE(cube.children.empty());
  ASSERT_EQ(cube.arguments.size(), 2u);
  EXPECT_EQ(cube.arguments[0].name, "size");
  EXPECT_EQ(cube.arguments[0].value, vec({number(1), number(2), number(3)}));
  EXPECT_EQ(cube.arguments[0].location, at(1, 6));
  EXPECT_EQ(cube.arguments[1].name, "center");
  EXPECT_EQ(cube.arguments[1].value, Value(true));
  EXPECT_EQ(cube.arguments[1].location, at(1, 24));
  ASSERT_NE(cube.find("center"), nullptr);
  EXPECT_EQ(cube.find("center")->location, at(1, 24));
}

TEST(Grammar, PositionalAndNamedArguments) {
  Ast ast = parse_text("f(1, a = 2, \"s\", $fn = 3);");
  const auto& args = ast.roots.at(0).arguments;
  ASSERT_EQ(args.size(), 4u);
  EXPECT_EQ(args[0].name, "");
  EXPECT_EQ(args[0].value, number(1));
  EXPECT_EQ(args[0].location, at(1, 3));
  EXPECT_EQ(args[1].name, "a");
  EXPECT_EQ(args[1].location, at(1, 6));
  EXPECT_EQ(args[2].name, "");
  EXPECT_EQ(args[2].value, Value(std::string("s")));
  EXPECT_EQ(args[2].location, at(1, 13));
  EXPECT_EQ(args[3].name, "$fn");
  EXPECT_EQ(args[3].value, number(3));
  EXPECT_EQ(args[3].location, at(1, 18));
}

TEST(Grammar, DollarVariablesAsOpenScadWritesThem) {
  Ast ast = parse_text("sphere($fn = 48, $fa = 12, $fs = 2, r = 13);");
  const Node& s = ast.roots.at(0);
  ASSERT_EQ(s.arguments.size(), 4u);
  EXPECT_EQ(s.arguments[0].name, "$fn");
  EXPECT_EQ(s.arguments[1].name, "$fa");
  EXPECT_EQ(s.arguments[2].name, "$fs");
  EXPECT_EQ(s.find("$fa")->value, number(12));
  EXPECT_EQ(s.find("r")->value, number(13));
}

TEST(Grammar, SeveralCommasBetweenArgumentsAsInOpenScad) {
  Ast ast = parse_text("f(1,,, 2);");
  ASSERT_EQ(ast.roots.at(0).arguments.size(), 2u);
  EXPECT_EQ(ast.roots[0].arguments[1].value, number(2));
}

TEST(Grammar, WordsThatAreValuesWhenNotFollowedByEquals) {
  Ast ast = parse_text("f(inf, nan = 1, true, undef);");
  const auto& args = ast.roots.at(0).arguments;
  ASSERT_EQ(args.size(), 4u);
  EXPECT_EQ(args[0].name, "");
  EXPECT_EQ(args[0].value, number(kInf));
  EXPECT_EQ(args[1].name, "nan");
  EXPECT_EQ(args[1].value, number(1));
  EXPECT_EQ(args[2].value, Value(true));
  EXPECT_TRUE(args[3].value.is_undef());
}

TEST(Grammar, BlocksAndTheirLocations) {
  Ast ast = parse_text("group() {\n\tcube(1);\n\tsphere(r = 2);\n}\n");
  ASSERT_EQ(ast.roots.size(), 1u);
  const Node& g = ast.roots[0];
  EXPECT_EQ(g.name, "group");
  EXPECT_TRUE(g.arguments.empty());
  ASSERT_EQ(g.children.size(), 2u);
  EXPECT_EQ(g.children[0].name, "cube");
  EXPECT_EQ(g.children[0].location, at(2, 2));
  EXPECT_EQ(g.children[0].arguments.at(0).location, at(2, 7));
  EXPECT_EQ(g.children[1].name, "sphere");
  EXPECT_EQ(g.children[1].location, at(3, 2));
  EXPECT_EQ(g.children[1].arguments.at(0).location, at(3, 9));
}

TEST(Grammar, EmptyBodiesAndEmptyStatements) {
  Ast ast = parse_text(";; group() {} ; union() { ; } cube();");
  ASSERT_EQ(ast.roots.size(), 3u);
  EXPECT_EQ(ast.roots[0].name, "group");
  EXPECT_TRUE(ast.roots[0].children.empty());
  EXPECT_EQ(ast.roots[1].name, "union");
  EXPECT_TRUE(ast.roots[1].children.empty());
  EXPECT_EQ(ast.roots[2].name, "cube");
}

TEST(Grammar, BareBlocksBelongToTheEnclosingScope) {
  // parser.y: statement '{' inner_input '}' adds its statements to the current scope.
  Ast ast = parse_text("{ a(); { b(); } } g() { { c(); } d(); {} }");
  ASSERT_EQ(ast.roots.size(), 3u);
  EXPECT_EQ(ast.roots[0].name, "a");
  EXPECT_EQ(ast.roots[1].name, "b");
  const Node& g = ast.roots[2];
  ASSERT_EQ(g.children.size(), 2u);
  EXPECT_EQ(g.children[0].name, "c");
  EXPECT_EQ(g.children[1].name, "d");
}

TEST(Grammar, SingleChildWithoutBraces) {
  Ast ast = parse_text("translate([1, 0, 0]) rotate(90) cube(1); sphere();");
  ASSERT_EQ(ast.roots.size(), 2u);
  const Node& t = ast.roots[0];
  EXPECT_EQ(t.name, "translate");
  ASSERT_EQ(t.children.size(), 1u);
  EXPECT_EQ(t.children[0].name, "rotate");
  EXPECT_EQ(t.children[0].location, at(1, 22));
  ASSERT_EQ(t.children[0].children.size(), 1u);
  EXPECT_EQ(t.children[0].children[0].name, "cube");
  EXPECT_EQ(t.children[0].children[0].location, at(1, 33));
  EXPECT_EQ(ast.roots[1].name, "sphere");
}

TEST(Grammar, SingleChildWithABlock) {
  Ast ast = parse_text("a() b() { c(); d(); }");
  ASSERT_EQ(ast.roots.size(), 1u);
  ASSERT_EQ(ast.roots[0].children.size(), 1u);
  EXPECT_EQ(ast.roots[0].children[0].children.size(), 2u);
}

TEST(Grammar, KeywordLikeModuleNames) {
  // parser.y: module_id accepts for, let, assert, echo and each.
  Ast ast = parse_text("for(); let(); assert(); echo(); each(); infinity(); $x();");
  ASSERT_EQ(ast.roots.size(), 7u);
  EXPECT_EQ(ast.roots[0].name, "for");
  EXPECT_EQ(ast.roots[5].name, "infinity");
  EXPECT_EQ(ast.roots[6].name, "$x");
}

TEST(Grammar, Modifiers) {
  Ast ast = parse_text("!a(); #b(); %c(); *d(); %#e(); !#%*f(); # # g();");
  ASSERT_EQ(ast.roots.size(), 7u);
  EXPECT_EQ(ast.roots[0].modifiers, kRoot);
  EXPECT_EQ(ast.roots[1].modifiers, kHighlight);
  EXPECT_EQ(ast.roots[2].modifiers, kBackground);
  EXPECT_EQ(ast.roots[3].modifiers, kDisable);
  EXPECT_EQ(ast.roots[4].modifiers, kBackground | kHighlight);
  EXPECT_EQ(ast.roots[5].modifiers, kRoot | kHighlight | kBackground | kDisable);
  EXPECT_EQ(ast.roots[6].modifiers, kHighlight);
  EXPECT_EQ(ast.roots[6].location, at(1, 45));  // the name, not the modifiers
}

TEST(Grammar, ModifierThenIndentationAsOpenScadWritesIt) {
  Ast ast = parse_text("group() {\n%\t\t\tcylinder(h = 1);\n#\t/* c */ multmatrix() { cube(); }\n}");
  const Node& g = ast.roots.at(0);
  ASSERT_EQ(g.children.size(), 2u);
  EXPECT_EQ(g.children[0].name, "cylinder");
  EXPECT_EQ(g.children[0].modifiers, kBackground);
  EXPECT_EQ(g.children[0].location, at(2, 5));
  EXPECT_EQ(g.children[1].modifiers, kHighlight);
  EXPECT_EQ(g.children[1].location, at(3, 11));
  EXPECT_EQ(g.children[1].children.at(0).modifiers, kNoModifier);
}

TEST(Grammar, Numbers) {
  Ast ast = parse_text("f(1, 1.5, .5, 5., 1e3, 1E+2, 2.5e-3, 007, -3, +3, - 3, --3, -+-3, 0.1);");
  const auto& a = ast.roots.at(0).arguments;
  std::vector<double> expected = {1, 1.5, .5, 5., 1e3, 1e2, 2.5e-3, 7, -3, 3, -3, 3, 3, 0.1};
  ASSERT_EQ(a.size(), expected.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a[i].value.is_number()) << i;
    EXPECT_EQ(a[i].value.number(), expected[i]) << i;
  }
}

TEST(Grammar, InfinitiesNansAndExtremes) {
  Ast ast = parse_text("f(1e999, -1e999, inf, -inf, nan, -nan, 1e-400, -0, 1e-320);");
  const auto& a = ast.roots.at(0).arguments;
  ASSERT_EQ(a.size(), 9u);
  EXPECT_EQ(a[0].value.number(), kInf);
  EXPECT_EQ(a[1].value.number(), -kInf);
  EXPECT_EQ(a[2].value.number(), kInf);
  EXPECT_EQ(a[3].value.number(), -kInf);
  EXPECT_TRUE(std::isnan(a[4].value.number()));
  EXPECT_FALSE(std::signbit(a[4].value.number()));
  EXPECT_TRUE(std::isnan(a[5].value.number()));
  EXPECT_TRUE(std::signbit(a[5].value.number()));
  EXPECT_EQ(a[6].value.number(), 0.0);
  EXPECT_FALSE(std::signbit(a[6].value.number()));
  EXPECT_TRUE(std::signbit(a[7].value.number()));  // -0 is the negation of 0
  EXPECT_EQ(a[8].value.number(), 1e-320);  // a subnormal, rounded as strtod does
}

TEST(Grammar, NanEqualsItselfInTheAst) {
  EXPECT_EQ(parse_text("f(nan, [nan], -nan);"), parse_text("f(nan, [nan], -nan);"));
  EXPECT_NE(parse_text("f(nan);").roots[0].arguments[0].value, parse_text("f(-nan);").roots[0].arguments[0].value);
  EXPECT_NE(parse_text("f(0);").roots[0].arguments[0].value, parse_text("f(-0);").roots[0].arguments[0].value);
}

TEST(Grammar, BooleansUndefAndStrings) {
  Ast ast = parse_text("f(true, false, undef, \"a\\\"b\\\\c\\n\\t\\r\", \"\\x41\\u00e9\\U01F600\", \"\");");
  const auto& a = ast.roots.at(0).arguments;
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a[0].value, Value(true));
  EXPECT_EQ(a[1].value, Value(false));
  EXPECT_TRUE(a[2].value.is_undef());
  EXPECT_EQ(a[3].value.string(), "a\"b\\c\n\t\r");
  EXPECT_EQ(a[4].value.string(), "A\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_EQ(a[5].value.string(), "");
}

TEST(Grammar, Vectors) {
  Ast ast = parse_text("f([], [,,], [1], [1, 2,], [1,, 2], [[1, [2, [3]]], []], [\"a\", true, undef]);");
  const auto& a = ast.roots.at(0).arguments;
  ASSERT_EQ(a.size(), 7u);
  EXPECT_EQ(a[0].value, vec({}));
  EXPECT_EQ(a[1].value, vec({}));
  EXPECT_EQ(a[2].value, vec({number(1)}));
  EXPECT_EQ(a[3].value, vec({number(1), number(2)}));
  EXPECT_EQ(a[4].value, vec({number(1), number(2)}));
  EXPECT_EQ(a[5].value, vec({vec({number(1), vec({number(2), vec({number(3)})})}), vec({})}));
  EXPECT_EQ(a[6].value, vec({Value(std::string("a")), Value(true), Value()}));
}

TEST(Grammar, MultmatrixAsOpenScadWritesIt) {
  Ast ast = parse_text("multmatrix([[1, 0, 0, 10], [0, 0.866025, -0.5, 0], [0, 0.5, 0.866025, 0], [0, 0, 0, 1]]) {\n}");
  const Value& m = ast.roots.at(0).arguments.at(0).value;
  ASSERT_TRUE(m.is_vector());
  ASSERT_EQ(m.vector().size(), 4u);
  EXPECT_EQ(m.vector()[0], vec({number(1), number(0), number(0), number(10)}));
  EXPECT_EQ(m.vector()[1].vector()[1].number(), 0.866025);
  EXPECT_EQ(m.vector()[1].vector()[2].number(), -0.5);
}

TEST(Grammar, Ranges) {
  Ast ast = parse_text("f([0 : 10], [0:2:10], [-1 : 0.5 : inf], [ 1 : -1 ]);");
  const auto& a = ast.roots.at(0).arguments;
  ASSERT_EQ(a.size(), 4u);
  ASSERT_TRUE(a[0].value.is_range());
  EXPECT_EQ(a[0].value.range(), (Range{0, 1, 10}));
  EXPECT_EQ(a[1].value.range(), (Range{0, 2, 10}));
  EXPECT_EQ(a[2].value.range(), (Range{-1, 0.5, kInf}));
  EXPECT_EQ(a[3].value.range(), (Range{1, 1, -1}));
}

TEST(Grammar, CommentsAnywhereBetweenTokens) {
  Ast ast = parse_text(
      "// header\n"
      "/* block\n comment */ group /**/ ( /* x */ ) // trailing\n"
      "{ cube( size /*a*/ = /*b*/ [ 1 /*c*/ , // d\n 2 ] ) ; } // end without newline");
  ASSERT_EQ(ast.roots.size(), 1u);
  const Node& g = ast.roots[0];
  EXPECT_EQ(g.location, at(3, 13));
  const Node& cube = g.children.at(0);
  EXPECT_EQ(cube.location, at(4, 3));
  EXPECT_EQ(cube.arguments.at(0).location, at(4, 9));
  EXPECT_EQ(cube.arguments.at(0).value, vec({number(1), number(2)}));
}

TEST(Grammar, BlanksIncludeCarriageReturnsAndNoBreakSpaceBytes) {
  Ast ast = parse_text("a();\r\n\xC2\xA0 b(\xA0 1);\r\n\tc();");
  ASSERT_EQ(ast.roots.size(), 3u);
  EXPECT_EQ(ast.roots[1].location, at(2, 4));  // columns count bytes
  EXPECT_EQ(ast.roots[1].arguments.at(0).value, number(1));
  EXPECT_EQ(ast.roots[2].location, at(3, 2));
}

TEST(Grammar, EmptyProgramsAreValid) {
  EXPECT_TRUE(parse_text("").roots.empty());
  EXPECT_TRUE(parse_text(" \n\t// only a comment\n/* and another */\n;;").roots.empty());
}

TEST(Grammar, NodeNamesAreNotChecked) {
  Ast ast = parse_text("no_such_module(1) { 2d_thing(); }");
  EXPECT_EQ(ast.roots.at(0).name, "no_such_module");
  EXPECT_EQ(ast.roots[0].children.at(0).name, "2d_thing");
}

}  // namespace
}  // namespace csgeval::parser::testing

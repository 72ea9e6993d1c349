// to_csg writes OpenSCAD's layout and reads back to the same Ast; the locations of the text it
// writes point at the names and values they belong to.
#include <limits>

#include "parser/number_literal.hpp"
#include "tests/parser/test_support.hpp"

namespace csgeval::parser::testing {
namespace {

TEST(ToCsg, LayoutOfOpenScadsExport) {
  Ast ast = parse_text(
      "group(){multmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,750],[0,0,0,1]]){%cylinder($fn=0,h=1500,center=true);"
      "#cube(size=[1e6,0.5,-0]);}{}group();}");
  EXPECT_EQ(to_csg(ast),
            "group() {\n"
            "\tmultmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 750], [0, 0, 0, 1]]) {\n"
            "%\t\tcylinder($fn = 0, h = 1500, center = true);\n"
            "#\t\tcube(size = [1e+06, 0.5, -0]);\n"
            "\t}\n"
            "\tgroup();\n"
            "}\n");
}

TEST(ToCsg, EveryKindOfValue) {
  Ast ast = parse_text(
      "f(true, false, undef, \"q\\\"\\\\\\n\\t\\x01\", [], [[1], [2, [3]]], [0 : 10], [1 : -0.5 : -1], "
      "inf, -inf, nan, -nan, 1e-320, 1e999);");
  EXPECT_EQ(to_csg(ast),
            "f(true, false, undef, \"q\\\"\\\\\\n\\t\\x01\", [], [[1], [2, [3]]], [0 : 1 : 10], "
            "[1 : -0.5 : -1], inf, -inf, nan, -nan, 1e-320, inf);\n");
}

TEST(ToCsg, ModifiersAndTopLevelStatements) {
  EXPECT_EQ(to_csg(parse_text("!a(); *b(); %#c(); !#%*d() e();")),
            "!a();\n*b();\n%#c();\n%#!*d() {\n\te();\n}\n");
  EXPECT_EQ(to_csg(parse_text("")), "");
}

TEST(ToCsg, RoundTripsBuiltTrees) {
  Ast ast{"built.csg", {}};
  Node& root = ast.roots.emplace_back();
  root.name = "$weird_name";
  root.modifiers = kBackground | kDisable;
  root.arguments.push_back({"", Value(std::string("\x7F\xFF\"\\\r")), {}});
  root.arguments.push_back({"$fn", Value(Value::Vector{Value(Range{1, 2, 3}), Value()}), {}});
  root.arguments.push_back({"x", Value(-std::numeric_limits<double>::denorm_min()), {}});
  Node& child = root.children.emplace_back();
  child.name = "for";
  Ast back = parse(to_csg(ast), "built.csg");
  EXPECT_TRUE(equal_ignoring_locations(back, ast));
  EXPECT_NE(back, ast);  // the locations differ
}

TEST(ToCsg, RefusesWhatNoTextExpresses) {
  auto with_root = [](Node node) { return Ast{"t.csg", {std::move(node)}}; };
  EXPECT_THROW(to_csg(with_root(Node{"", {}, {}, 0, {}})), Error);
  EXPECT_THROW(to_csg(with_root(Node{"a b", {}, {}, 0, {}})), Error);
  EXPECT_THROW(to_csg(with_root(Node{"12", {}, {}, 0, {}})), Error);
  EXPECT_THROW(to_csg(with_root(Node{"true", {}, {}, 0, {}})), Error);
  EXPECT_THROW(to_csg(with_root(Node{"f", {{"for", Value(1.0), {}}}, {}, 0, {}})), Error);
  EXPECT_THROW(to_csg(with_root(Node{"f", {{"", Value(std::string("a\0b", 3)), {}}}, {}, 0, {}})), Error);
  try {
    to_csg(with_root(Node{"a-b", {}, {}, 0, {3, 4}}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "to_csg: cannot write 'a-b' (line 3): the name is not an identifier");
  }
}

TEST(ToCsg, LocationsOfWrittenTextAreSelfConsistent) {
  Ast ast = parse_text(
      "group() { multmatrix([[1, 0], [0, 1]]) { %cube(size = [1, 2, 3], center = false); "
      "text(\"hi\", size = 10); } # sphere(r = 1); }");
  std::string text = to_csg(ast);
  Ast again = parse_text(text);
  expect_locations_point_into(text, again);
  EXPECT_EQ(again.roots.at(0).children.at(0).children.at(0).location, at(3, 4));
  EXPECT_EQ(again.roots.at(0).children.at(0).children.at(0).arguments.at(1).location, at(3, 27));
  EXPECT_EQ(again.roots.at(0).children.at(1).location, at(6, 3));
  EXPECT_EQ(to_csg(again), text);
}

}  // namespace
}  // namespace csgeval::parser::testing

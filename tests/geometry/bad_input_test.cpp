// Bad input: what OpenSCAD 2021.01 does (checked with the real openscad), and the errors and
// warnings csgeval gives.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

// OpenSCAD's result is empty (no .nef3 written: "Current top level object is empty").
void expect_both_empty(Harness& h, const Node& node) {
  std::string log;
  EXPECT_TRUE(h.reference(node, &log).empty()) << to_csg(node) << log;
  if (::testing::Test::IsSkipped()) return;
  EXPECT_TRUE(evaluate_polyset(node, h.ctx).empty()) << to_csg(node);
}

TEST(BadInput, NonPositiveAndNanSizesGiveEmptyGeometry) {
  Harness h;
  expect_both_empty(h, call("cube", {arg("size", num(-1))}));
  expect_both_empty(h, call("cube", {arg("size", vec({1, 0, 1}))}));
  expect_both_empty(h, call("cube", {arg("size", num(std::nan("")))}));
  expect_both_empty(h, call("sphere", {arg("r", num(0))}));
  expect_both_empty(h, call("sphere", {arg("r", num(-2))}));
  expect_both_empty(h, call("cylinder", {arg("h", num(-1)), arg("r1", num(1)), arg("r2", num(1))}));
  expect_both_empty(h, call("cylinder", {arg("h", num(1)), arg("r1", num(0)), arg("r2", num(0))}));
  expect_both_empty(h, call("linear_extrude", {arg("height", num(0))}, {call("square", {arg("size", num(1))})}));
  // OpenSCAD is silent about them unless --check-parameter-ranges=true; so is csgeval.
  EXPECT_TRUE(h.warnings.messages().empty()) << h.warnings.messages()[0];
  h.ctx.options.range_check = true;
  EXPECT_TRUE(evaluate_polyset(call("cube", {arg("size", num(-1))}), h.ctx).empty());
  EXPECT_TRUE(evaluate_polyset(call("sphere", {arg("r", num(0))}), h.ctx).empty());
  EXPECT_TRUE(evaluate_polyset(call("cylinder", {arg("h", num(-1)), arg("r1", num(1)), arg("r2", num(1))}), h.ctx).empty());
  EXPECT_TRUE(h.warned("cube(size=-1, ...)"));
  EXPECT_TRUE(h.warned("sphere(r=0)"));
  EXPECT_TRUE(h.warned("cylinder(h=-1, ...)"));
}

TEST(BadInput, UndefFallsBackToTheDefaults) {
  Harness h;
  // OpenSCAD keeps its defaults (r = 1, size = 1, h = 1) when an argument is undef.
  EXPECT_SAME_VERTICES(h, call("sphere", {arg("r", Value()), arg("$fn", num(8))}));
  EXPECT_SAME_VERTICES(h, call("cube", {arg("size", Value())}));
  EXPECT_SAME_VERTICES(h, call("cylinder", {arg("h", Value()), arg("r", num(2)), arg("$fn", num(6))}));
}

Node tetra(std::vector<std::vector<double>> faces) {
  std::vector<Value> f;
  for (auto& face : faces) {
    std::vector<Value> q;
    for (double d : face) q.push_back(num(d));
    f.push_back(list(q));
  }
  return call("polyhedron", {arg("points", list({vec({0, 0, 0}), vec({1, 0, 0}), vec({0, 1, 0}), vec({0, 0, 1})})),
                             arg("faces", list(f)), arg("convexity", num(1))});
}

TEST(BadInput, PolyhedronIndexOutOfRange) {
  Harness h;
  // The index is skipped with a warning; the face becomes a copy of the next one, which CGAL's
  // builder then leaves out (its edges are taken): the tetrahedron survives.
  const Node n = tetra({{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 7, 2}, {1, 3, 2}});
  EXPECT_SAME_VERTICES(h, n);
  // Without the duplicate the face is missing and the mesh is open: both refuse it.
  EXPECT_BOTH_REJECT(h, tetra({{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 7, 3}}));
  EXPECT_TRUE(h.warned("Point index 7 is out of bounds (from faces[3][2])"));
}

TEST(BadInput, PolyhedronFaceWithFewerThanThreePoints) {
  Harness h;
  // OpenSCAD drops the two-point face ("PolySet has degenerate polygons") and keeps the solid.
  const Node n = tetra({{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}, {0, 1}});
  EXPECT_SAME_VERTICES(h, n);
  EXPECT_TRUE(h.warnings.messages().empty());  // silently, as OpenSCAD
}

TEST(BadInput, OpenPolyhedronIsKeptAndFlagged) {
  Harness h;
  const Node n = tetra({{0, 1, 2}, {0, 3, 1}, {0, 2, 3}});
  EXPECT_BOTH_REJECT(h, n);
  const BooleanOperand op = to_boolean_operand(evaluate_polyset(n, h.ctx), true);
  EXPECT_EQ(op.mesh.triangles.size(), 3u);  // kept for the engine (OpenSCAD drops it)
  EXPECT_NE(op.note.find("not closed"), std::string::npos);
}

TEST(BadInput, PolyhedronPointNotANumber) {
  Harness h;
  const Node n = call("polyhedron", {arg("points", list({vec({0, 0, 0}), list({num(1), str("a"), num(0)}), vec({0, 1, 0})})),
                                     arg("faces", list({vec({0, 1, 2})}))});
  // OpenSCAD's ERROR, and the polyhedron ends there (here: before its first face is complete).
  const std::string message = "test.csg:1:1: Unable to convert points[1] = [1, \"a\", 0] to a vec3 of numbers";
  const PolySet ps = evaluate_polyset(n, h.ctx);
  EXPECT_EQ(ps.points.size(), 1u);
  ASSERT_EQ(h.warnings.messages().size(), 1u);
  EXPECT_EQ(h.warnings.messages()[0], "ERROR: " + message);
  h.ctx.options.strict = true;
  try {
    evaluate_polyset(n, h.ctx);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(BadInput, MissingImportFileNamesTheFileAndTheLine) {
  Harness h;
  Node n = call("import", {arg("file", str("no_such_file.stl"))});
  n.location = {7, 3};
  n.arguments[0].location = {7, 10};
  // OpenSCAD only warns and renders nothing; so does csgeval, and strict makes it an error.
  EXPECT_TRUE(evaluate_polyset(n, h.ctx).empty());
  EXPECT_TRUE(h.warned("test.csg:7:10: Can't open import file '" + (std::filesystem::absolute(h.folder) / "no_such_file.stl").lexically_normal().string() +
                       "', import() at line 7"))
      << h.warnings.messages()[0];
  h.ctx.options.strict = true;
  try {
    evaluate_polyset(n, h.ctx);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.csg:7:10: Can't open import file"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_file.stl', import() at line 7"), std::string::npos) << what;
  }
  std::string log;
  EXPECT_TRUE(h.reference(call("import", {arg("file", str((h.folder / "no_such_file.stl").string()))}), &log).empty());
  if (::testing::Test::IsSkipped()) return;
  EXPECT_NE(log.find("Can't open import file"), std::string::npos) << log;
}

TEST(BadInput, CorruptStlIsASoftFailure) {
  Harness h;
  const auto file = h.folder / "corrupt.stl";
  std::ofstream(file) << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n   vertex 1 0 0\n   vertex 0 1 0\n"
                         "  endloop\n endfacet\nendsolid x\n";
  const Node n = call("import", {arg("file", str(file.string()))});
  EXPECT_TRUE(evaluate_polyset(n, h.ctx).empty());
  EXPECT_TRUE(h.warned("STL line 4, can't parse vertex line 'vertex 0 0 zero'"));
  h.ctx.options.strict = true;
  try {
    evaluate_polyset(n, h.ctx);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("STL line 4, can't parse vertex line 'vertex 0 0 zero'"), std::string::npos) << e.what();
  }
  std::string log;
  EXPECT_TRUE(h.reference(n, &log).empty());
  if (!::testing::Test::IsSkipped())
    EXPECT_NE(log.find("STL line 4, can't parse vertex line 'vertex 0 0 zero'"), std::string::npos) << log;
  // Garbage that is neither binary nor ASCII STL.
  std::ofstream(h.folder / "garbage.stl") << "this is not an stl file at all";
  EXPECT_THROW(evaluate_polyset(call("import", {arg("file", str((h.folder / "garbage.stl").string()))}), h.ctx), Error);
}

TEST(BadInput, RotateExtrudeProfileCrossingTheAxis) {
  Harness h;
  const Node n = call("rotate_extrude", {arg("angle", num(360)), arg("$fn", num(8))},
                      {call("square", {arg("size", vec({2, 1})), arg("center", boolean(true))})});
  // OpenSCAD's ERROR and an empty extrusion; an error when strict.
  const std::string expected = "all points for rotate_extrude() must have the same X coordinate sign (range is -1.00 -> 1.00)";
  EXPECT_TRUE(evaluate_polyset(n, h.ctx).empty());
  EXPECT_EQ(h.warnings.messages(), std::vector<std::string>{"ERROR: test.csg:1:1: " + expected});
  h.ctx.options.strict = true;
  std::string message;
  try {
    evaluate_polyset(n, h.ctx);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    message = e.message();
  }
  EXPECT_NE(message.find(expected), std::string::npos) << message;
  std::string log;
  EXPECT_TRUE(h.reference(n, &log).empty());
  if (::testing::Test::IsSkipped()) return;
  EXPECT_NE(log.find(expected), std::string::npos) << log;
}

TEST(BadInput, NonFiniteMatrixRemovesTheObject) {
  Harness h;
  const Node n = call("multmatrix", {arg("m", list({vec({1, 0, 0, std::nan("")}), vec({0, 1, 0, 0}), vec({0, 0, 1, 0}), vec({0, 0, 0, 1})}))},
                      {call("cube", {arg("size", num(1))})});
  EXPECT_TRUE(evaluate_polyset(n, h.ctx).empty());
  EXPECT_TRUE(h.warned("Transformation matrix contains Not-a-Number and/or Infinity - removing object."));
}

}  // namespace
}  // namespace csgeval::geometry::test

// engine/compile: the tree walk follows OpenSCAD 2021.01's GeometryEvaluator (which nodes are
// booleans, where snapping happens, how transforms reach the leaves, what drops out).
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/compile/compile.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "parser/parse.hpp"

namespace csgeval::compile {
namespace {

struct Compiling {
  Warnings warnings;
  geometry::Context ctx{"t.csg", std::filesystem::temp_directory_path(), warnings};
  Compiled compiled;

  explicit Compiling(const std::string& csg) { compiled = compile(parser::parse(csg, "t.csg"), ctx); }
  bool warned(const std::string& needle) const {
    return std::any_of(warnings.messages().begin(), warnings.messages().end(),
                       [&](const std::string& m) { return m.find(needle) != std::string::npos; });
  }
  double min_x(size_t leaf) const {
    double x = 1e300;
    for (const Vec3& v : compiled.meshes.at(leaf).vertices) x = std::min(x, v.x);
    return x;
  }
};

const std::string kShift = "multmatrix([[1, 0, 0, 3e-07], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])";

TEST(Compile, ABareTopLevelMeshIsNotSnapped) {
  // OpenSCAD exports a PolySet that no boolean touched as it is.
  Compiling c(kShift + " { cube(size = [1, 1, 1]); }");
  ASSERT_EQ(c.compiled.meshes.size(), 1u);
  EXPECT_FALSE(c.compiled.through_cgal);
  EXPECT_EQ(c.min_x(0), 3e-07);
  // A union with one child is no boolean either.
  Compiling single("union() { " + kShift + " cube(size = [1, 1, 1]); }");
  EXPECT_FALSE(single.compiled.through_cgal);
  EXPECT_EQ(single.min_x(0), 3e-07);
}

TEST(Compile, OperandsOfABooleanAreSnappedInItsFrame) {
  // 3e-7 < 2^-20: snapped away inside the union; the outer shift comes after (OpenSCAD transforms
  // the Nef result exactly), so it survives.
  Compiling c(kShift + " { union() { " + kShift + " cube(size = [1, 1, 1]); sphere(r = 0.1); } }");
  ASSERT_EQ(c.compiled.meshes.size(), 2u);
  EXPECT_TRUE(c.compiled.through_cgal);
  EXPECT_EQ(c.min_x(0), 3e-07);
  EXPECT_EQ(c.compiled.expression.kind, Expression::Kind::kUnion);
  // Without snapping both shifts stay.
  Warnings w;
  geometry::Context ctx{"t.csg", std::filesystem::temp_directory_path(), w, {.snap_to_grid = false}};
  const Compiled exact =
      compile(parser::parse(kShift + " { union() { " + kShift + " cube(size = [1, 1, 1]); sphere(r = 0.1); } }", "t.csg"), ctx);
  double x = 1e300;
  for (const Vec3& v : exact.meshes[0].vertices) x = std::min(x, v.x);
  EXPECT_DOUBLE_EQ(x, 6e-07);
}

TEST(Compile, DifferenceWithAnEmptyChildIsStillABoolean) {
  // applyOperator3D runs for two children even when one is empty: the cube is snapped.
  Compiling c("difference() { " + kShift + " cube(size = [1, 1, 1]); group(); }");
  ASSERT_EQ(c.compiled.meshes.size(), 1u);
  EXPECT_TRUE(c.compiled.through_cgal);
  EXPECT_EQ(c.min_x(0), 0);
  // An empty first child empties the difference; an empty operand empties an intersection.
  EXPECT_EQ(Compiling("difference() { group(); cube(); }").compiled.expression.kind, Expression::Kind::kEmpty);
  EXPECT_EQ(Compiling("intersection() { cube(); group(); }").compiled.expression.kind, Expression::Kind::kEmpty);
}

TEST(Compile, TwoDimensionalChildrenOfA3DOperationAreIgnoredWithOpenSCADsWarning) {
  Compiling c("intersection() { cube(); square(size = [1, 1]); }");
  EXPECT_TRUE(c.warned("Ignoring 2D child object for 3D operation"));
  EXPECT_EQ(c.compiled.expression.kind, Expression::Kind::kEmpty);  // nothing to intersect with
  Compiling u("union() { cube(); circle(r = 1); sphere(); }");
  EXPECT_TRUE(u.warned("Ignoring 2D child object for 3D operation"));
  EXPECT_EQ(u.compiled.meshes.size(), 2u);
}

TEST(Compile, ModifiersSelectAndDropSubtrees) {
  Compiling c("union() { cube(); %sphere(); *cylinder(); #multmatrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(); }");
  EXPECT_EQ(c.compiled.meshes.size(), 2u);  // cube and the highlighted cube
  Compiling root("cube(); group() { !sphere(r = 2); } *group() { !cylinder(); }");
  ASSERT_EQ(root.compiled.meshes.size(), 1u);
  EXPECT_EQ(root.compiled.provenance[0].node, "sphere");
  EXPECT_EQ(root.compiled.provenance[0].location.line, 1u);
  EXPECT_EQ(root.compiled.provenance[0].location.column, 20u);
}

TEST(Compile, MirroredBooleansKeepTheirLeavesOutwardOriented) {
  Compiling c("multmatrix([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { cube(); sphere(); }");
  ASSERT_EQ(c.compiled.meshes.size(), 2u);
  EXPECT_GT(signed_volume(c.compiled.meshes[0]), 0.99);
  EXPECT_LT(c.min_x(0), -0.99);
}

TEST(Compile, ASingularMatrixOverABooleanRemovesIt) {
  Compiling c("multmatrix([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { cube(); sphere(); }");
  EXPECT_TRUE(c.warned("Scaling a 3D object with 0 - removing object"));
  EXPECT_EQ(c.compiled.expression.kind, Expression::Kind::kEmpty);
}

TEST(Compile, ColorIsProvenance) {
  Compiling c("union() { color([1, 0, 0, 1]) { color([0, 0, 1, 0.5]) cube(); } color(\"#00ff00\") sphere(); cylinder(); }");
  ASSERT_EQ(c.compiled.provenance.size(), 3u);
  EXPECT_EQ(c.compiled.provenance[0].color, (Rgba{0, 0, 1, 0.5f}));  // the innermost
  EXPECT_EQ(c.compiled.provenance[1].color, (Rgba{0, 1, 0, 1}));
  EXPECT_FALSE(c.compiled.provenance[2].color);
  EXPECT_EQ(c.compiled.provenance[2].node, "cylinder");
}

TEST(Compile, UnknownNodesAreErrorsWithTheirLocation) {
  try {
    Compiling c("union() {\n\tcube();\n\tfrobnicate(size = 1);\n}\n");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "t.csg:3:2: frobnicate(): unsupported node");
  }
}

TEST(Compile, ATwoDimensionalTopLevelIsAPolygon) {
  Compiling c(
      "difference() { square(size = [2, 2]); multmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]]) "
      "circle(r = 0.5); }");
  EXPECT_EQ(c.compiled.dimension, geometry::Dimension::k2);
  EXPECT_EQ(c.compiled.polygon.outlines.size(), 2u);
  EXPECT_TRUE(c.compiled.meshes.empty());
}

TEST(Compile, NothingToRender) {
  EXPECT_EQ(Compiling("").compiled.dimension, geometry::Dimension::kNone);
  EXPECT_EQ(Compiling("group() { group(); %cube(); }").compiled.dimension, geometry::Dimension::kNone);
}

}  // namespace
}  // namespace csgeval::compile

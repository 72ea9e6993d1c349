// engine/compile: the tree walk follows OpenSCAD 2021.01's GeometryEvaluator (which nodes are
// booleans, where snapping happens, how transforms reach the leaves, what drops out).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "engine/compile/compile.hpp"
#include "engine/compile/exact_transform.hpp"
#include "kernel/big_float.hpp"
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

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The double-double image with its error bound gives, bit for bit, the exact image's nearest
// doubles: for composed rotations, scales, mirrors and translations of random points, and where
// the exact image lies halfway between two doubles (ties to even), on zero, or near the ends of
// the double range (where the bound cannot be trusted and the exact path must be taken).
TEST(ExactTransform, RoundedImageIsTheExactImagesNearestDoubles) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1), angle(0, 6.283185307179586);
  auto rotation = [&](int axis, double a) {
    geometry::Matrix4 m = geometry::kIdentity;
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i][i] = std::cos(a), m[i][j] = -std::sin(a), m[j][i] = std::sin(a), m[j][j] = std::cos(a);
    return m;
  };
  auto random_matrix = [&] {
    geometry::Matrix4 m = geometry::kIdentity;
    switch (rng() % 5) {
      case 0: return rotation(int(rng() % 3), rng() % 2 ? angle(rng) : double(rng() % 8) * 0.7853981633974483);
      case 1: for (int k = 0; k < 3; ++k) m[k][k] = rng() % 2 ? unit(rng) * 10 : double(int(rng() % 5) - 2) * 0.5; return m;
      case 2: for (int k = 0; k < 3; ++k) m[k][3] = rng() % 2 ? unit(rng) * 1e3 : double(int(rng() % 7) - 3); return m;
      case 3: m[rng() % 3][rng() % 3] = -1; return m;
      default:
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 4; ++j) m[i][j] = unit(rng) * (j == 3 ? 100 : 2);
        return m;
    }
  };
  auto random_point = [&] {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      switch (rng() % 6) {
        case 0: p[k] = 0; break;
        case 1: p[k] = double(int(rng() % 9) - 4); break;
        case 2: p[k] = std::ldexp(double(rng() % 2 ? 1 : -1) * double((rng() >> 11) | 1), int(rng() % 120) - 60); break;
        default: p[k] = unit(rng) * 50;
      }
    }
    return p;
  };
  size_t checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    ExactAffine t;
    const int depth = 1 + int(rng() % 4);
    for (int d = 0; d < depth; ++d) t = t.then(ExactAffine(random_matrix()));
    const RoundedImage image(t);
    for (int i = 0; i < 40; ++i) {
      const Vec3 p = random_point();
      ASSERT_TRUE(same_bits(image(p), t.apply(p))) << "trial " << trial << " point " << p.x << " " << p.y << " " << p.z;
      ++checked;
    }
  }
  // Ties: 2^53 + 1 and 2^53 + 3 lie halfway between doubles (to even: 2^53, 2^53 + 4); a
  // rotation and its inverse bring a point back onto an axis (exactly 0 or a tiny remainder);
  // coordinates near the double range's ends.
  geometry::Matrix4 shift = geometry::kIdentity;
  shift[0][3] = 1, shift[1][3] = 3, shift[2][3] = -1;
  const ExactAffine by_one(shift);
  const double big = 0x1p53;
  for (const Vec3& p : {Vec3{big, big, big}, Vec3{big + 2, big, -big}, Vec3{-big, big + 2, big + 4}})
    ASSERT_TRUE(same_bits(RoundedImage(by_one)(p), by_one.apply(p)));
  EXPECT_EQ(RoundedImage(by_one)(Vec3{big, big, 0}).x, big);
  for (int trial = 0; trial < 300; ++trial) {
    const double a = angle(rng);
    const int axis = int(rng() % 3);
    const ExactAffine there_and_back = ExactAffine(rotation(axis, a)).then(ExactAffine(rotation(axis, -a)));
    const RoundedImage image(there_and_back);
    Vec3 p{0, 0, 0};
    p[axis] = unit(rng);
    p[(axis + 1) % 3] = rng() % 2 ? 0.0 : unit(rng);
    ASSERT_TRUE(same_bits(image(p), there_and_back.apply(p))) << "trial " << trial;
  }
  for (double x : {0x1p-1000, -0x1p-1060, 0x1p+1000, 4.9e-324}) {
    geometry::Matrix4 m = geometry::kIdentity;
    m[0][0] = 0.75, m[1][3] = x;
    const ExactAffine t(m);
    ASSERT_TRUE(same_bits(RoundedImage(t)(Vec3{x, 1, x}), t.apply(Vec3{x, 1, x}))) << x;
  }
  EXPECT_EQ(checked, 120000u);
  // Images moved to within a hair of halfway between two doubles: a composed transformation's x
  // image s, then a shift by the double closest to (half an ulp) - (s - nearest(s)). What is left
  // of s - nearest(s) after that double decides the side, far below what double-double keeps.
  size_t near_halfway = 0, up = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    ExactAffine t;
    for (int d = 0; d < 3; ++d) t = t.then(ExactAffine(random_matrix()));
    Vec3 p = random_point();
    if (p.x == 0) p.x = 0.3;
    kernel::BigFloat sx = t.entry(0, 3);
    for (int k = 0; k < 3; ++k) sx += t.entry(0, k) * kernel::BigFloat(p[k]);
    const double nearest = nearest_double(sx);
    if (!(std::fabs(nearest) > 1e-100 && std::fabs(nearest) < 1e100)) continue;
    const double half_ulp = 0.5 * (std::nextafter(std::fabs(nearest), INFINITY) - std::fabs(nearest));
    const kernel::BigFloat rest = sx - kernel::BigFloat(nearest);
    geometry::Matrix4 m = geometry::kIdentity;
    m[0][3] = half_ulp - nearest_double(rest);
    if (m[0][3] == 0) continue;
    const ExactAffine moved = t.then(ExactAffine(m));
    const Vec3 a = RoundedImage(moved)(p), b = moved.apply(p);
    ASSERT_TRUE(same_bits(a, b)) << "trial " << trial << ": " << a.x << " against " << b.x;
    ++near_halfway;
    up += b.x != nearest;
  }
  EXPECT_GT(near_halfway, 1000u);
  EXPECT_GT(up, 100u);  // both sides of halfway occur
  EXPECT_LT(up, near_halfway - 100);
}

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

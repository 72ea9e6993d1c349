// 3D leaves against the real OpenSCAD 2021.01: vertex sets of the exact .nef3 result equal ours
// exactly (both snapped to 2^-20; "ours" = the vertices of CGAL's Nef polyhedron of our
// boolean operand, so vertices in the middle of flat faces / straight edges are dropped as in
// OpenSCAD's result).
#include <gtest/gtest.h>

#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

Node sphere(double r, double fn, double fa = 12, double fs = 2) {
  return call("sphere", {arg("$fn", num(fn)), arg("$fa", num(fa)), arg("$fs", num(fs)), arg("r", num(r))});
}
Node cylinder(double h, double r1, double r2, bool center, double fn, double fa = 12, double fs = 2) {
  return call("cylinder", {arg("$fn", num(fn)), arg("$fa", num(fa)), arg("$fs", num(fs)), arg("h", num(h)),
                           arg("r1", num(r1)), arg("r2", num(r2)), arg("center", boolean(center))});
}
Node multmatrix(std::vector<std::vector<double>> m, Node child) {
  std::vector<Value> rows;
  for (const auto& r : m) {
    std::vector<Value> row;
    for (double d : r) row.push_back(num(d));
    rows.push_back(list(row));
  }
  return call("multmatrix", {arg("m", list(rows))}, {std::move(child)});
}

TEST(SphereVsOpenscad, EveryFnFrom3To100) {
  Harness h;
  for (int fn = 3; fn <= 100; ++fn) {
    SCOPED_TRACE("$fn = " + std::to_string(fn));
    EXPECT_SAME_VERTICES(h, sphere(1.5, fn));
  }
}

TEST(SphereVsOpenscad, FaFsPairs) {
  Harness h;
  const double cases[][3] = {{1, 12, 2}, {10, 5, 0.5}, {3, 1, 0.1}, {50, 30, 5}, {0.3, 12, 0.01}, {7.25, 2, 2}};
  for (const auto& c : cases) {
    SCOPED_TRACE("r=" + std::to_string(c[0]) + " $fa=" + std::to_string(c[1]) + " $fs=" + std::to_string(c[2]));
    EXPECT_SAME_VERTICES(h, sphere(c[0], 0, c[1], c[2]));
  }
}

TEST(SphereVsOpenscad, RadiusBelowTheGridGivesThreeFragments) {
  Harness h;
  EXPECT_EQ(get_fragments_from_r(5e-7, Resolution{}), 3);
  // 3 fragments, 2 rings: the snapped points are few and may collapse; both sides agree.
  const Node s = sphere(0.9e-6, 0);
  const auto ref = h.reference(s);
  if (::testing::Test::IsSkipped()) return;
  EXPECT_EQ(h.ours(s), ref) << describe(h.ours(s), ref);
}

TEST(CylinderVsOpenscad, ConesAndCentering) {
  Harness h;
  EXPECT_SAME_VERTICES(h, cylinder(2, 1, 0, false, 12));
  EXPECT_SAME_VERTICES(h, cylinder(2, 1, 0, true, 12));
  EXPECT_SAME_VERTICES(h, cylinder(3, 0, 2, true, 7));
  EXPECT_SAME_VERTICES(h, cylinder(1.1, 1.3, 0.7, false, 0, 12, 2));
  EXPECT_SAME_VERTICES(h, cylinder(5, 2, 2, true, 0, 6, 0.3));
  EXPECT_SAME_VERTICES(h, cylinder(0.1, 10, 10, false, 100));
}

TEST(CylinderVsOpenscad, DiameterArguments) {
  Harness h;
  const Node c = call("cylinder", {arg("h", num(2)), arg("d1", num(3)), arg("d2", num(1)), arg("$fn", num(9))});
  EXPECT_SAME_VERTICES(h, c);
}

TEST(CubeVsOpenscad, SizesCenterAndTransforms) {
  Harness h;
  EXPECT_SAME_VERTICES(h, call("cube", {arg("size", vec({1, 2, 3})), arg("center", boolean(false))}));
  EXPECT_SAME_VERTICES(h, call("cube", {arg("size", num(0.3)), arg("center", boolean(true))}));
  // A rotation with 6-digit coefficients, as .csg export writes it: snapping decides the vertices.
  EXPECT_SAME_VERTICES(h, multmatrix({{0.813798, -0.44097, 0.378522, 1.5}, {0.469846, 0.882564, 0.0180283, -2},
                                      {-0.34202, 0.163176, 0.925417, 0.1}, {0, 0, 0, 1}},
                                     call("cube", {arg("size", vec({1, 1, 1}))})));
  // Nested transformations are applied one after the other, as OpenSCAD does.
  EXPECT_SAME_VERTICES(h, multmatrix({{-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}},
                                     multmatrix({{0.5, 0.866025, 0, 0}, {-0.866025, 0.5, 0, 0}, {0, 0, 1, 3}, {0, 0, 0, 1}},
                                                cylinder(1, 1, 0.5, false, 30))));
}

Node polyhedron(std::vector<std::vector<double>> pts, std::vector<std::vector<double>> faces) {
  std::vector<Value> p, f;
  for (const auto& v : pts) {
    std::vector<Value> q;
    for (double d : v) q.push_back(num(d));
    p.push_back(list(q));
  }
  for (const auto& v : faces) {
    std::vector<Value> q;
    for (double d : v) q.push_back(num(d));
    f.push_back(list(q));
  }
  return call("polyhedron", {arg("points", list(p)), arg("faces", list(f)), arg("convexity", num(1))});
}

TEST(PolyhedronVsOpenscad, ConvexAndNonConvex) {
  Harness h;
  EXPECT_SAME_VERTICES(h, polyhedron({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                     {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}));
  // An L-shaped prism with non-convex planar faces (clockwise seen from outside).
  const std::vector<std::vector<double>> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::vector<std::vector<double>> pts;
  for (double z : {0.0, 1.0})
    for (const auto& p : l) pts.push_back({p[0], p[1], z});
  std::vector<std::vector<double>> faces = {{0, 1, 2, 3, 4, 5}, {11, 10, 9, 8, 7, 6}};
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    faces.push_back({double(i), double(i + 6), double(j + 6), double(j)});
  }
  EXPECT_SAME_VERTICES(h, polyhedron(pts, faces));
  // The same rotated: its quads are no longer planar after snapping, so OpenSCAD falls back to the
  // (float) tessellated faces.
  EXPECT_SAME_VERTICES(h, multmatrix({{0.813798, -0.44097, 0.378522, 0}, {0.469846, 0.882564, 0.0180283, 0},
                                      {-0.34202, 0.163176, 0.925417, 0}, {0, 0, 0, 1}},
                                     polyhedron(pts, faces)));
}

}  // namespace
}  // namespace csgeval::geometry::test

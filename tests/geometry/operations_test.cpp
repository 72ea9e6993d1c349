// Unit tests of the building blocks (no openscad needed): fragments, degree trigonometry, the
// order-dependent grid snapping, and the convex fast path against CGAL's hull.
#include <gtest/gtest.h>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/geometry.hpp"
#include "tests/geometry/reference.hpp"

namespace csgeval::geometry::test {
namespace {

TEST(Fragments, AsOpenscad2021) {
  EXPECT_EQ(get_fragments_from_r(1, {0, 12, 2}), 5);      // 2 pi r / $fs = 3.14 -> at least 5
  EXPECT_EQ(get_fragments_from_r(10, {0, 12, 2}), 30);    // 360 / $fa
  EXPECT_EQ(get_fragments_from_r(10, {0, 12, 0.5}), 30);
  EXPECT_EQ(get_fragments_from_r(3, {0, 1, 0.1}), 189);   // ceil(6 pi / 0.1)
  EXPECT_EQ(get_fragments_from_r(1, {2.5, 12, 2}), 3);    // $fn below 3
  EXPECT_EQ(get_fragments_from_r(1, {7.9, 12, 2}), 7);    // truncated
  EXPECT_EQ(get_fragments_from_r(1, {1.0 / 0.0, 12, 2}), 3);
  EXPECT_EQ(get_fragments_from_r(9e-7, {100, 12, 2}), 3);  // below the 2^-20 grid
}

TEST(DegreeTrig, ExactAtSpecialAngles) {
  EXPECT_EQ(cos_degrees(90), 0.0);
  EXPECT_EQ(sin_degrees(180), 0.0);
  EXPECT_EQ(sin_degrees(30), 0.5);
  EXPECT_EQ(cos_degrees(60), 0.5);
  EXPECT_EQ(sin_degrees(-90), -1.0);
  EXPECT_EQ(cos_degrees(720 + 45), M_SQRT1_2);
}

TEST(Quantize, TruncatesAndMergesWithAnAlreadySeenNeighbour) {
  const double g = kGridFine;
  auto snap = [](std::vector<Vec3> pts) {
    PolySet ps;
    ps.begin_polygon();
    for (const Vec3& p : pts) ps.append_vertex(p);
    ps.begin_polygon();
    for (const Vec3& p : pts) ps.append_vertex(p);
    quantize_vertices(ps);
    return ps;
  };
  // Truncation toward zero: 2.9 cells -> 2, -2.9 cells -> -2.
  PolySet a = snap({{2.9 * g, -2.9 * g, 0}, {100 * g, 0, 0}, {0, 100 * g, 0}});
  EXPECT_EQ(a.points[0], (Vec3{2 * g, -2 * g, 0}));
  // (10.5 g) lands in cell 10; (11.5 g) in cell 11, next to an already-seen cell: merged into it.
  PolySet b = snap({{10.5 * g, 0, 0}, {11.5 * g, 0, 0}, {0, 50 * g, 0}, {50 * g, 50 * g, 0}});
  ASSERT_EQ(b.polygon_count(), 2u);
  EXPECT_EQ(b.polygon(0).size(), 3u);  // the two collapsed into one vertex
  EXPECT_EQ(b.points[0], (Vec3{10 * g, 0, 0}));
  // The other order keeps cell 11.
  PolySet c = snap({{11.5 * g, 0, 0}, {10.5 * g, 0, 0}, {0, 50 * g, 0}, {50 * g, 50 * g, 0}});
  EXPECT_EQ(c.points[0], (Vec3{11 * g, 0, 0}));
  // A triangle that collapses to a point is removed.
  PolySet d = snap({{0.1 * g, 0, 0}, {0.2 * g, 0, 0}, {0.3 * g, 0, 0}});
  EXPECT_TRUE(d.empty());
}

TEST(ConvexFastPath, SameNefAsCgalHull) {
  const Matrix4 rot{{{-0.67549, -0.730032, -0.103761, -0.103761},
                     {-0.737369, 0.668768, 0.0950534, 0.0950534},
                     {0, 0.140718, -0.99005, -0.99005},
                     {0, 0, 0, 1}}};
  std::vector<PolySet> shapes = {mesh_sphere(1, {30, 12, 2}), mesh_sphere(0.2, {64, 12, 2}), mesh_sphere(3e-5, {40, 12, 2}),
                                 mesh_cylinder(2, 1, 0.5, true, {50, 12, 2}), mesh_cube(1, 2, 3, false)};
  for (size_t i = 0; i < shapes.size(); ++i) {
    SCOPED_TRACE(i);
    PolySet ps = shapes[i];
    transform(ps, rot);
    const BooleanOperand op = to_boolean_operand(ps, true);
    ASSERT_TRUE(op.convex_hull);
    PolySet q = ps;
    quantize_vertices(q);
    PolySet hull;
    ASSERT_TRUE(hull_3d(q.points, hull));
    TriangleMesh hm;
    std::map<Vec3, uint32_t> index;
    for (size_t f = 0; f < hull.polygon_count(); ++f) {
      Triangle t{};
      for (int k = 0; k < 3; ++k) {
        auto [it, inserted] = index.emplace(hull.polygon(f)[k], uint32_t(hm.vertices.size()));
        if (inserted) hm.vertices.push_back(hull.polygon(f)[k]);
        t[k] = it->second;
      }
      hm.triangles.push_back(t);
    }
    EXPECT_EQ(nef_vertices(op.mesh), nef_vertices(hm));
  }
}

}  // namespace
}  // namespace csgeval::geometry::test

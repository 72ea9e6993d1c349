// Unit tests of the building blocks (no openscad needed): fragments, degree trigonometry and the
// order-dependent grid snapping.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/geometry/operations.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/geometry/geometry.hpp"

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

// Grid3 against OpenSCAD's Grid3d<int>::align written plainly (an ordered map, all 26 neighbours
// looked up for every new cell), on clustered points of both signs so that merging, ties and
// block boundaries all occur.
TEST(Quantize, GridMatchesPlainNeighbourSearch) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::map<std::array<int64_t, 3>, int> cells;
    Grid3 grid;
    const double spread = double(2 + trial % 40);
    std::uniform_real_distribution<double> u(-spread, spread);
    for (int i = 0; i < 300; ++i) {
      Vec3 v{u(rng) * kGridFine, u(rng) * kGridFine, (u(rng) + 1e6 * (trial % 3)) * kGridFine};
      std::array<int64_t, 3> key{int64_t(v.x / kGridFine), int64_t(v.y / kGridFine), int64_t(v.z / kGridFine)};
      auto it = cells.find(key);
      if (it == cells.end()) {
        float dist = 10.0f;
        for (int64_t jx = key[0] - 1; jx <= key[0] + 1; ++jx)
          for (int64_t jy = key[1] - 1; jy <= key[1] + 1; ++jy)
            for (int64_t jz = key[2] - 1; jz <= key[2] + 1; ++jz) {
              auto n = cells.find({jx, jy, jz});
              if (n == cells.end()) continue;
              const int64_t dx = key[0] - jx, dy = key[1] - jy, dz = key[2] - jz;
              const float d = std::sqrt(double(dx * dx + dy * dy + dz * dz));
              if (d < dist) dist = d, it = n;
            }
      }
      int expected;
      if (it == cells.end()) {
        expected = int(cells.size());
        cells.emplace(key, expected);
      } else {
        key = it->first;
        expected = it->second;
      }
      const Vec3 snapped{key[0] * kGridFine, key[1] * kGridFine, key[2] * kGridFine};
      ASSERT_EQ(grid.align(v), expected) << trial << " " << i;
      ASSERT_EQ(v, snapped) << trial << " " << i;
    }
  }
}

}  // namespace
}  // namespace csgeval::geometry::test

namespace csgeval::geometry::test {
namespace {

// OpenSCAD's convexity test (convexity.cpp), which decides whether a leaf goes into a boolean as
// its convex hull: convex solids pass; a dented one, two pieces, an open or non-manifold one do
// not; a coordinate -0 is the same as 0 (its edges still meet their twins).
TEST(Convexity, ApproximatelyConvexAsOpenscad) {
  const Resolution fine{24, 12, 2};
  EXPECT_TRUE(is_approximately_convex(tessellate_faces(mesh_cube(1, 2, 3, false))));
  EXPECT_TRUE(is_approximately_convex(tessellate_faces(mesh_sphere(2, fine))));
  EXPECT_TRUE(is_approximately_convex(tessellate_faces(mesh_cylinder(3, 2, 1, true, fine))));
  // -0 where 0 was, in every other polygon (its quads as they are: tessellation would merge the
  // two zeros into one vertex).
  PolySet signed_zero = mesh_cube(1, 1, 1, false);
  for (size_t i = 0; i < signed_zero.polygon_count(); i += 2)
    for (Vec3& v : signed_zero.polygon(i))
      for (int k = 0; k < 3; ++k)
        if (v[k] == 0) v[k] = -0.0;
  EXPECT_TRUE(is_approximately_convex(signed_zero));
  // A corner pushed in towards the centre: concave there.
  PolySet dented = mesh_cube(1, 1, 1, false);
  for (Vec3& v : dented.points)
    if (v == Vec3{1, 1, 1}) v = Vec3{0.6, 0.6, 0.6};
  EXPECT_FALSE(is_approximately_convex(tessellate_faces(dented)));
  // Two cubes apart: the second's faces are not reached from the first's.
  PolySet two = mesh_cube(1, 1, 1, false), other = mesh_cube(1, 1, 1, false);
  for (Vec3& v : other.points) v.x += 3;
  two.append(other);
  EXPECT_FALSE(is_approximately_convex(tessellate_faces(two)));
  // A face missing (open), a face twice (an edge used twice in one direction).
  PolySet cube = tessellate_faces(mesh_cube(1, 1, 1, false));
  PolySet open, doubled = cube;
  for (size_t i = 1; i < cube.polygon_count(); ++i) {
    open.begin_polygon();
    for (const Vec3& v : cube.polygon(i)) open.append_vertex(v);
  }
  doubled.begin_polygon();
  for (const Vec3& v : cube.polygon(0)) doubled.append_vertex(v);
  EXPECT_FALSE(is_approximately_convex(open));
  EXPECT_FALSE(is_approximately_convex(doubled));
}

// Why OpenSCAD's CGAL would refuse a leaf (to_boolean_operand's note): a closed non-convex solid
// passes; an open one is "not closed"; two solids sharing one corner have a vertex whose faces
// form two fans.
TEST(BooleanOperand, ClosednessAsCgalsBuilder) {
  auto polyset = [](const std::vector<std::vector<Vec3>>& faces) {
    PolySet ps;
    for (const auto& f : faces) {
      ps.begin_polygon();
      for (const Vec3& v : f) ps.append_vertex(v);
    }
    return ps;
  };
  // A tetrahedron's faces as OpenSCAD's polyhedron() makes them (clockwise from outside).
  auto tetrahedron = [](Vec3 o, double s) {
    const Vec3 a = o, b{o.x + s, o.y, o.z}, c{o.x, o.y + s, o.z}, d{o.x, o.y, o.z + s};
    return std::vector<std::vector<Vec3>>{{a, b, c}, {a, d, b}, {a, c, d}, {b, d, c}};
  };
  const auto closed = [&](const PolySet& ps) { return to_boolean_operand(ps, false); };
  // Two tetrahedra apart: closed, not convex (two pieces).
  auto apart = tetrahedron({0, 0, 0}, 1), far = tetrahedron({5, 0, 0}, 1);
  apart.insert(apart.end(), far.begin(), far.end());
  const BooleanOperand two = closed(polyset(apart));
  EXPECT_FALSE(two.convex_hull);
  EXPECT_EQ(two.note, "");
  EXPECT_FALSE(two.openscad_drops);
  // One face missing.
  auto open = tetrahedron({0, 0, 0}, 1);
  open.pop_back();
  const BooleanOperand o = closed(polyset(open));
  EXPECT_TRUE(o.openscad_drops);
  EXPECT_EQ(o.note, "The given mesh is not closed!");
  // Sharing the corner (1, 0, 0): two fans there.
  auto touching = tetrahedron({0, 0, 0}, 1), other = tetrahedron({1, 0, 0}, 1);
  touching.insert(touching.end(), other.begin(), other.end());
  const BooleanOperand t = closed(polyset(touching));
  EXPECT_TRUE(t.openscad_drops);
  EXPECT_EQ(t.note, "a vertex is not manifold (its faces form several fans)");
}

}  // namespace
}  // namespace csgeval::geometry::test

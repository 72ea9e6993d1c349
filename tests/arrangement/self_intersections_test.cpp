// The rounding's exact self-intersection test against a brute force that intersects every pair
// in exact rational arithmetic (CGAL's, not the engine's triangle test): named neighbour
// configurations (the projection shortcut decides those), and random meshes on a coarse grid,
// where shared edges, folds, coplanar neighbours and vertices on faces are common.
#include "engine/round/self_intersections.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "tests/arrangement/rational_self_intersections.hpp"

namespace csgeval::round {
namespace {

using Pairs = std::vector<std::pair<uint32_t, uint32_t>>;

// The oracle: CGAL's exact rational intersection of every pair (rational_self_intersections.hpp).
Pairs brute_force(const TriangleMesh& mesh) { return test::rational_self_intersections(mesh); }

Pairs found(const TriangleMesh& mesh) {
  Pairs p = find_self_intersections(mesh);
  std::sort(p.begin(), p.end());
  return p;
}

TriangleMesh two_triangles(std::vector<Vec3> vertices, Triangle a, Triangle b) {
  TriangleMesh m;
  m.vertices = std::move(vertices);
  m.triangles = {a, b};
  return m;
}

TEST(SelfIntersections, NeighbourConfigurations) {
  // Flat neighbours on opposite sides of their shared edge: fine.
  TriangleMesh flat = two_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {0, 1, 2}, {1, 3, 2});
  EXPECT_TRUE(found(flat).empty());
  // Folded onto each other (same side of the shared edge, coplanar): they overlap.
  TriangleMesh folded = two_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.2, 0}}, {0, 1, 2}, {1, 0, 3});
  EXPECT_EQ(found(folded), (Pairs{{0, 1}}));
  // Bent along the shared edge: fine.
  TriangleMesh bent = two_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.2, 1}}, {0, 1, 2}, {1, 0, 3});
  EXPECT_TRUE(found(bent).empty());
  // One shared corner, the other triangle crossing through the first: they cross.
  TriangleMesh crossing = two_triangles({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 1, -1}, {1, 1, 1}}, {0, 1, 2}, {0, 3, 4});
  EXPECT_EQ(found(crossing), (Pairs{{0, 1}}));
  // One shared corner, apart otherwise: fine.
  TriangleMesh fan = two_triangles({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {-1, -1, 0}, {-1, -2, 1}}, {0, 1, 2}, {0, 3, 4});
  EXPECT_TRUE(found(fan).empty());
  // A corner on the other's edge, not shared: they touch there.
  TriangleMesh t_junction = two_triangles({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 0, 0}, {1, -1, 1}, {2, -1, 0}},
                                          {0, 1, 2}, {3, 4, 5});
  EXPECT_EQ(found(t_junction), (Pairs{{0, 1}}));
  // Equal coordinates under two indices are the same corner (no intersection beyond it).
  TriangleMesh duplicate_corner = two_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {0, 1, 2},
                                                {3, 4, 2});
  EXPECT_EQ(found(duplicate_corner), brute_force(duplicate_corner));
  // The same triangle twice, either way round: they meet in all their area (the rational oracle
  // found the engine's test missing this: every point it reported was a shared corner).
  TriangleMesh back_to_back = two_triangles({{0, 2, 1}, {0, 0, 1}, {3, 3, 1}}, {0, 1, 2}, {1, 0, 2});
  EXPECT_EQ(found(back_to_back), (Pairs{{0, 1}}));
  TriangleMesh twice = two_triangles({{0, 2, 1}, {0, 0, 1}, {3, 3, 1}}, {0, 1, 2}, {1, 2, 0});
  EXPECT_EQ(found(twice), (Pairs{{0, 1}}));
  EXPECT_EQ(brute_force(twice), (Pairs{{0, 1}}));
}

// Random triangles over few grid points, in a plane now and then: every kind of contact.
TriangleMesh random_mesh(std::mt19937& rng, bool planar) {
  std::uniform_int_distribution<int> at(0, 3), pick(0, 15);
  std::map<std::array<int, 3>, uint32_t> index;
  TriangleMesh m;
  for (int i = 0; i < 16; ++i) {
    std::array<int, 3> p{at(rng), at(rng), planar ? 1 : at(rng)};
    if (index.count(p)) continue;
    index[p] = uint32_t(m.vertices.size());
    m.vertices.push_back({double(p[0]), double(p[1]), double(p[2])});
  }
  std::uniform_int_distribution<uint32_t> corner(0, uint32_t(m.vertices.size() - 1));
  for (int t = 0; t < 8; ++t) {
    Triangle tri{corner(rng), corner(rng), corner(rng)};
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    m.triangles.push_back(tri);
  }
  return m;
}

TEST(SelfIntersections, MatchesRationalIntersectionsOnEveryPair) {
  std::mt19937 rng(11);
  size_t with_intersections = 0;
  for (int i = 0; i < 3000; ++i) {
    TriangleMesh m = random_mesh(rng, i % 3 == 0);
    Pairs expected = brute_force(m);
    with_intersections += !expected.empty();
    ASSERT_EQ(found(m), expected) << "case " << i;
  }
  EXPECT_GT(with_intersections, 1000u);  // the cases are not all trivially apart
}

}  // namespace
}  // namespace csgeval::round

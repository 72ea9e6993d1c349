// The broad phase's plane sieve (pair_filter.hpp) against the exact intersection: a pair it drops
// meets in nothing but its shared corners (intersect_triangles reports no other point), over random triangles on a coarse grid
// (shared corners, coplanar pairs and corners exactly on the other's plane are common), corners
// exactly on the other's edge in generic position (where a plain sign test fails), and the named
// cases it must keep or may drop.
#include "engine/arrangement/pair_filter.hpp"

#include <gtest/gtest.h>

#include <random>

#include "engine/arrangement/triangle_intersection.hpp"

namespace csgeval::arrangement {
namespace {

// A soup of the given triangles over the given vertices (operand 0; the filter ignores operands).
Soup soup_of(std::vector<Vec3> vertices, const std::vector<std::array<uint32_t, 3>>& triangles) {
  Soup s;
  s.vertices = std::move(vertices);
  for (uint32_t i = 0; i < triangles.size(); ++i) s.triangles.push_back({triangles[i], 0, i});
  s.operand_count = 1;
  return s;
}

TEST(PairFilter, NamedCases) {
  // Corners 0-2: a triangle in z = 0; the others around it.
  const Soup s = soup_of({{0, 0, 0}, {4, 0, 0}, {0, 4, 0},  // 0 1 2
                          {0, 0, 1}, {4, 0, 2},             // 3 4: above
                          {1, 1, -1}, {1, 1, 1},            // 5 6: through the triangle
                          {1, 1, 0}, {5, 5, 0},             // 7 8: in its plane
                          {0, 4, 3},                        // 9
                          {2, -3, 0}},                      // 10: in its plane, beyond edge 0-1
                         {{0, 1, 2},                        // 0
                          {3, 4, 9},                        // 1: strictly above
                          {5, 6, 4},                        // 2: crosses the plane inside the triangle
                          {0, 1, 3},                        // 3: shares edge 0-1, corner 3 above
                          {0, 7, 8},                        // 4: coplanar, overlapping
                          {0, 3, 4},                        // 5: shares corner 0, others above
                          {7, 3, 4},                        // 6: a corner on the triangle, others above
                          {1, 2, 9},                        // 7: shares edge 1-2
                          {1, 0, 10},                       // 8: coplanar, across edge 0-1
                          {1, 0, 7}});                      // 9: coplanar, folded over edge 0-1
  EXPECT_TRUE(certainly_apart(s, 0, 1));
  EXPECT_FALSE(certainly_apart(s, 0, 2));
  EXPECT_TRUE(certainly_apart(s, 0, 3));
  EXPECT_FALSE(certainly_apart(s, 0, 4));
  EXPECT_TRUE(certainly_apart(s, 0, 5));
  EXPECT_FALSE(certainly_apart(s, 0, 6));  // corner 7 touches the triangle's interior
  EXPECT_TRUE(certainly_apart(s, 0, 7));
  EXPECT_TRUE(certainly_apart(s, 0, 8));
  EXPECT_FALSE(certainly_apart(s, 0, 9));
  for (uint32_t u = 1; u < 10; ++u)
    EXPECT_EQ(certainly_apart(s, 0, u), certainly_apart(s, u, 0)) << u;
}

// The pair meets in more than the corners it shares (what co-refinement and rounding's check
// act on: a point that is the same vertex of both triangles adds nothing to either).
bool meets_beyond_shared_corners(const Soup& s, uint32_t t, uint32_t u) {
  for (const IntersectionPoint& p : intersect_triangles(s, t, u).points)
    if (!is_vertex(p.in_first) || !is_vertex(p.in_second) ||
        s.triangles[t].v[p.in_first] != s.triangles[u].v[p.in_second])
      return true;
  return false;
}

void expect_dropped_pairs_do_not_meet(const Soup& s, size_t& dropped, size_t& kept_apart) {
  for (uint32_t t = 0; t < s.triangles.size(); ++t)
    for (uint32_t u = t + 1; u < s.triangles.size(); ++u) {
      const bool meets = meets_beyond_shared_corners(s, t, u);
      if (certainly_apart(s, t, u)) {
        ++dropped;
        ASSERT_FALSE(meets) << "pair " << t << ", " << u << " dropped but meets";
      } else if (!meets) {
        ++kept_apart;
      }
    }
}

TEST(PairFilter, DroppedPairsNeverMeetOnAGrid) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> at(0, 3);
  std::vector<Vec3> vertices;
  for (int x = 0; x <= 3; ++x)
    for (int y = 0; y <= 3; ++y)
      for (int z = 0; z <= 3; ++z) vertices.push_back({double(x), double(y), double(z)});
  std::uniform_int_distribution<uint32_t> vertex(0, uint32_t(vertices.size() - 1));
  size_t dropped = 0, kept_apart = 0;
  for (int round = 0; round < 20; ++round) {
    std::vector<std::array<uint32_t, 3>> triangles;
    while (triangles.size() < 60) {
      std::array<uint32_t, 3> v{vertex(rng), vertex(rng), vertex(rng)};
      const Vec3 a = vertices[v[0]], b = vertices[v[1]], c = vertices[v[2]];
      const Vec3 n = cross(b - a, c - a);
      if (n.x == 0 && n.y == 0 && n.z == 0) continue;  // the soup holds no degenerate triangles
      triangles.push_back(v);
    }
    expect_dropped_pairs_do_not_meet(soup_of(vertices, triangles), dropped, kept_apart);
  }
  EXPECT_GT(dropped, 10000u);  // the sieve does drop most pairs that do not meet
}

TEST(PairFilter, KeepsACornerOnTheOthersEdgeInGenericPosition) {
  // u's corner q is the midpoint of t's edge ab (exact in doubles, so exactly on t's plane), its
  // other corners well above: they touch at q. In doubles n . (q - a) is a rounding error of
  // either sign, so only a certified bound keeps every such pair (a plain sign test drops about
  // half of them).
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int64_t> fine(-(int64_t(1) << 30), int64_t(1) << 30);
  auto on_grid = [&] { return std::ldexp(double(fine(rng)), -30); };  // a + b is exact
  int kept = 0;
  for (int round = 0; round < 2000; ++round) {
    const Vec3 a{on_grid(), on_grid(), on_grid()}, b{on_grid(), on_grid(), on_grid()}, c{unit(rng), unit(rng), unit(rng)};
    const Vec3 n = cross(b - a, c - a);
    const Vec3 q = 0.5 * (a + b);
    const Soup s = soup_of({a, b, c, q, q + 3.0 * n, q + 3.0 * n + (c - a)}, {{0, 1, 2}, {3, 4, 5}});
    ASSERT_TRUE(meets_beyond_shared_corners(s, 0, 1));
    ASSERT_FALSE(certainly_apart(s, 0, 1)) << "round " << round;
    ++kept;
  }
  EXPECT_EQ(kept, 2000);
}

}  // namespace
}  // namespace csgeval::arrangement

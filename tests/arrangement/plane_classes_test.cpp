// One name per point where triangles share a plane: the classes hold exactly coplanar
// triangles only, renamed keys are the same points, and a re-triangulation given one point
// under several names -- renamed or not -- makes one vertex of it and loses no other point.
#include "engine/arrangement/plane_classes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/arrangement/triangle_remesh.hpp"
#include "kernel/predicates.hpp"
#include "tests/arrangement/soup_checks.hpp"
#include "tests/arrangement/test_meshes.hpp"

namespace csgeval::arrangement {
namespace {

using kernel::Sign;

using testing::coplanar_triangles;

bool same_point(const kernel::ExactPoint3& a, const kernel::ExactPoint3& b) {
  for (int k = 0; k < 3; ++k)
    if (kernel::coordinate(a, k) != kernel::coordinate(b, k)) return false;
  return true;
}

// A big triangle in z = 0, a turned cube through it (its walls' faces are two coplanar
// triangles each) and an axis-aligned box whose top and bottom lie in z = +-1 like the cube's.
Soup scene() {
  std::vector<TriangleMesh> operands{
      TriangleMesh{{{-2, -0.2, 0}, {2, -0.2, 0}, {0, 2, 0}}, {{0, 1, 2}}},
      testing::rotated_z(testing::box({-0.5, -0.5, -1}, {0.5, 0.5, 1}), 30),
      testing::box({0.2, 0.1, -1}, {1.5, 1.2, 1})};
  return make_soup(operands);
}

TEST(PlaneClasses, ExactlyCoplanarTrianglesOnly) {
  const Soup soup = scene();
  const uint32_t n = uint32_t(soup.triangles.size());
  std::vector<char> member(n, 1);
  member[n - 1] = 0;  // one left out keeps its own name
  const PlaneClasses classes(soup, member);
  EXPECT_EQ(classes.of(n - 1), n - 1);
  size_t joined = 0;
  for (uint32_t t = 0; t < n; ++t) {
    EXPECT_LE(classes.of(t), t);
    for (uint32_t u = t + 1; u < n; ++u) {
      const bool same = classes.of(t) == classes.of(u);
      if (same) {
        EXPECT_TRUE(coplanar_triangles(soup, t, u)) << t << " " << u;
      }
      // Axis-aligned and the turned cube's own halves: every coplanar pair is found.
      if (member[t] && member[u] && coplanar_triangles(soup, t, u)) {
        EXPECT_TRUE(same) << t << " " << u;
      }
      joined += same;
    }
  }
  // The cube's six faces' halves, the box's six, and the two tops and bottoms shared.
  EXPECT_GT(joined, 12u);
  // No classes: nothing renamed.
  const PlaneClasses none;
  EXPECT_EQ(none.of(5), 5u);
  EXPECT_EQ(none.canonical(edge_plane_key(0, 1, 5)), edge_plane_key(0, 1, 5));
}

TEST(PlaneClasses, ManyParallelPlanesCloseTogether) {
  // Fifty unit boxes shifted by 1e-7 along x: a hundred planes x = c a little apart, and the
  // planes y = 0, 1 and z = 0, 1 that all share.
  std::vector<TriangleMesh> operands;
  for (int k = 0; k < 50; ++k) operands.push_back(testing::box({k * 1e-7, 0, 0}, {1 + k * 1e-7, 1, 1}));
  const Soup soup = make_soup(operands);
  const uint32_t n = uint32_t(soup.triangles.size());
  const PlaneClasses classes(soup, std::vector<char>(n, 1));
  size_t distinct = 0;
  for (uint32_t t = 0; t < n; ++t) {
    distinct += classes.of(t) == t;
    for (uint32_t u = t + 1; u < n; ++u)
      EXPECT_EQ(classes.of(t) == classes.of(u), coplanar_triangles(soup, t, u)) << t << " " << u;
  }
  EXPECT_EQ(distinct, 104u);
}

// Where an edge of the big triangle crosses a wall's plane, once per triangle of that plane.
std::vector<PointKey> crossings_of_the_walls(const Soup& soup, uint32_t big) {
  std::vector<PointKey> keys;
  const SoupTriangle& T = soup.triangles[big];
  for (uint32_t w = 0; w < soup.triangles.size(); ++w) {
    if (w == big) continue;
    const Vec3 a = soup.corner(w, 0), b = soup.corner(w, 1), c = soup.corner(w, 2);
    for (int e = 0; e < 3; ++e) {
      const uint32_t p = T.v[e], q = T.v[(e + 1) % 3];
      const Sign sp = kernel::orient3d(a, b, c, soup.point(p)), sq = kernel::orient3d(a, b, c, soup.point(q));
      if (sp != Sign::Zero && sq != Sign::Zero && sp != sq) keys.push_back(edge_plane_key(p, q, w));
    }
  }
  return keys;
}

TEST(PlaneClasses, RenamedKeysAreTheSamePoints) {
  const Soup soup = scene();
  const PlaneClasses classes(soup, std::vector<char>(soup.triangles.size(), 1));
  size_t renamed = 0;
  for (const PointKey& k : crossings_of_the_walls(soup, 0)) {
    const PointKey c = classes.canonical(k);
    renamed += !(c == k);
    EXPECT_TRUE(same_point(exact_of(k, soup), exact_of(c, soup)));
  }
  EXPECT_GT(renamed, 3u);
  // Three planes: the big triangle's and two of the box's walls (one along x, one along y),
  // under the names of the walls' first halves.
  size_t triples = 0, triples_renamed = 0;
  for (uint32_t u = 1; u < soup.triangles.size(); ++u)
    for (uint32_t w = u + 1; w < soup.triangles.size(); ++w) {
      if (soup.triangles[u].operand != 2 || soup.triangles[w].operand != 2) continue;
      const PointKey k = three_planes_key(0, u, w);
      const auto n = [&](uint32_t t) {
        Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
        return Vec3{(b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y), (b.z - a.z) * (c.x - a.x) - (b.x - a.x) * (c.z - a.z),
                    (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)};
      };
      const Vec3 nu = n(u), nw = n(w);
      const bool vertical_walls_apart = nu.z == 0 && nw.z == 0 && (nu.x == 0) != (nw.x == 0);
      if (!vertical_walls_apart) continue;
      ++triples;
      triples_renamed += !(classes.canonical(k) == k);
      EXPECT_TRUE(same_point(exact_of(k, soup), exact_of(classes.canonical(k), soup)));
    }
  EXPECT_EQ(triples, 16u);  // 4 triangles along x by 4 along y
  EXPECT_GT(triples_renamed, 0u);
}

// Output vertices as exact points.
std::vector<kernel::ExactPoint3> points_of(const Soup& soup, const RemeshOutput& out) {
  std::vector<kernel::ExactPoint3> points;
  for (const PointKey& k : out.vertices) points.push_back(exact_of(k, soup));
  return points;
}

TEST(PlaneClasses, ARemeshMakesOneVertexOfAPointNamedTwice) {
  const Soup soup = scene();
  const std::vector<PointKey> keys = crossings_of_the_walls(soup, 0);
  // Distinct points among the keys (by exact comparison), with the big triangle's corners.
  std::vector<kernel::ExactPoint3> distinct;
  for (uint32_t v : soup.triangles[0].v) distinct.push_back(kernel::exact_point(soup.point(v)));
  for (const PointKey& k : keys) {
    const kernel::ExactPoint3 p = exact_of(k, soup);
    bool seen = false;
    for (const auto& q : distinct) seen = seen || same_point(p, q);
    if (!seen) distinct.push_back(p);
  }
  ASSERT_LT(distinct.size(), keys.size() + 3) << "the scene must name some point twice";
  RemeshInput input;
  input.triangles = {0};
  input.points = keys;
  const PlaneClasses classes(soup, std::vector<char>(soup.triangles.size(), 1));
  for (const PlaneClasses* c : {static_cast<const PlaneClasses*>(nullptr), &classes}) {
    const RemeshOutput out = c ? remesh(soup, input, *c) : remesh(soup, input);
    const std::vector<kernel::ExactPoint3> made = points_of(soup, out);
    ASSERT_EQ(made.size(), distinct.size());
    for (const auto& p : distinct) {
      size_t found = 0;
      for (const auto& q : made) found += same_point(p, q);
      EXPECT_EQ(found, 1u);
    }
    // The triangle's area, split (twice the projected area of the big triangle: 4 * 2.2).
    double area2 = 0;
    for (const auto& t : out.triangles) {
      const Vec3 a = kernel::nearest_double(made[t[0]]), b = kernel::nearest_double(made[t[1]]),
               d = kernel::nearest_double(made[t[2]]);
      area2 += std::abs((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x));
    }
    EXPECT_NEAR(area2, 4 * 2.2, 1e-9);
  }
}

}  // namespace
}  // namespace csgeval::arrangement

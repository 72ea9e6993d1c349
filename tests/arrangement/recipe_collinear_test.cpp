// What the arrangement takes from the points' recipes must be exact: every triple the
// re-triangulation claims collinear is collinear in exact arithmetic (in all three
// projections), and every point a recipe claims at doubles is exactly there, on points
// constructed as co-refinement constructs them (intersections of edges with planes, crossings
// of coplanar edges, three planes); and both must find the cases they exist for.
#include "engine/arrangement/recipe_collinear.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "engine/arrangement/lazy_point.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "kernel/predicates.hpp"
#include "tests/arrangement/soup_checks.hpp"
#include "tests/arrangement/test_meshes.hpp"

namespace csgeval::arrangement {
namespace {

using kernel::Sign;

using testing::coplanar_triangles;

// Points in the plane of triangle t: its corners, where other triangles' edges cross its
// plane, where its edges cross other triangles' planes, and (for coplanar triangles) where
// its edges cross theirs.
std::vector<PointKey> keys_in_plane(const Soup& soup, uint32_t t) {
  std::vector<PointKey> keys;
  const SoupTriangle& T = soup.triangles[t];
  Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
  for (uint32_t v : T.v) keys.push_back(vertex_key(v));
  int axis = dominant_axis(a, b, c);
  for (uint32_t u = 0; u < soup.triangles.size(); ++u) {
    if (u == t) continue;
    const SoupTriangle& U = soup.triangles[u];
    for (int k = 0; k < 3; ++k) {
      uint32_t p = U.v[k], q = U.v[(k + 1) % 3];
      Sign sp = kernel::orient3d(a, b, c, soup.point(p)), sq = kernel::orient3d(a, b, c, soup.point(q));
      if (sp != Sign::Zero && sq != Sign::Zero && sp != sq) keys.push_back(edge_plane_key(p, q, t));
      uint32_t r = T.v[k], s = T.v[(k + 1) % 3];
      Vec3 x = soup.corner(u, 0), y = soup.corner(u, 1), z = soup.corner(u, 2);
      Sign sr = kernel::orient3d(x, y, z, soup.point(r)), ss = kernel::orient3d(x, y, z, soup.point(s));
      if (sr != Sign::Zero && ss != Sign::Zero && sr != ss) keys.push_back(edge_plane_key(r, s, u));
      // Coplanar triangles: crossings of t's edges with u's edges.
      if (sp == Sign::Zero && sq == Sign::Zero)
        for (int j = 0; j < 3; ++j) {
          uint32_t e0 = T.v[j], e1 = T.v[(j + 1) % 3];
          Vec3 P = soup.point(p), Q = soup.point(q), E0 = soup.point(e0), E1 = soup.point(e1);
          Sign s1 = kernel::orient2d(P, Q, E0, axis), s2 = kernel::orient2d(P, Q, E1, axis);
          Sign s3 = kernel::orient2d(E0, E1, P, axis), s4 = kernel::orient2d(E0, E1, Q, axis);
          if (s1 != Sign::Zero && s2 != Sign::Zero && s1 != s2 && s3 != Sign::Zero && s4 != Sign::Zero && s3 != s4)
            keys.push_back(coplanar_edges_key(p, q, e0, e1, axis));
        }
    }
  }
  // Triangles coplanar with t: their corners, and the crossings of t's plane under their
  // name (a coplanar group's members describe one point by several recipes).
  std::vector<PointKey> renamed;
  for (uint32_t u = 0; u < soup.triangles.size(); ++u) {
    if (u == t) continue;
    if (!coplanar_triangles(soup, t, u)) continue;
    for (uint32_t v : soup.triangles[u].v) renamed.push_back(vertex_key(v));
    for (const PointKey& k : keys)
      if (k.kind == PointKind::EdgePlane && k.id[2] == t) renamed.push_back(edge_plane_key(k.id[0], k.id[1], u));
  }
  keys.insert(keys.end(), renamed.begin(), renamed.end());
  return keys;
}

bool exactly_collinear(const Soup& soup, const PointKey& p, const PointKey& q, const PointKey& r) {
  kernel::ExactPoint3 a = exact_of(p, soup), b = exact_of(q, soup), c = exact_of(r, soup);
  for (int axis = 0; axis < 3; ++axis)
    if (kernel::orient2d(a, b, c, axis) != Sign::Zero) return false;
  return true;
}

// Every claim on random triples (biased towards points that share an edge or a plane) holds.
void check_soup(const Soup& soup, uint32_t seed, size_t& proofs) {
  std::mt19937 rng(seed);
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    std::vector<PointKey> keys = keys_in_plane(soup, t);
    if (keys.size() < 3) continue;
    std::uniform_int_distribution<size_t> pick(0, keys.size() - 1);
    for (int trial = 0; trial < 200; ++trial) {
      const PointKey &p = keys[pick(rng)], &q = keys[pick(rng)], &r = keys[pick(rng)];
      if (!recipes_prove_collinear(soup, t, p, q, r)) continue;
      ++proofs;
      ASSERT_TRUE(exactly_collinear(soup, p, q, r)) << "seed " << seed << " triangle " << t;
    }
  }
}

TEST(RecipeCollinear, ClaimsHoldExactly) {
  size_t proofs = 0;
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(0, 90), shift(-0.4, 0.4);
    std::vector<TriangleMesh> operands{testing::octahedron({0, 0, 0}, 1),
                                       testing::rotated_z(testing::cube(1.2, {-0.6, -0.6, -0.6}), angle(rng),
                                                          {shift(rng), shift(rng), shift(rng)}),
                                       testing::sphere({shift(rng), shift(rng), 0.2}, 0.8, 6, 5)};
    Soup soup = make_soup(operands);
    check_soup(soup, seed, proofs);
  }
  EXPECT_GT(proofs, 1000u);
}

TEST(RecipeCollinear, CoplanarCrossingsAndTheirPlanes) {
  // Two boxes sharing the planes z = 0 and z = 1, one turned: coplanar edge crossings.
  size_t proofs = 0;
  std::vector<TriangleMesh> operands{testing::box({0, 0, 0}, {1, 1, 1}),
                                     testing::rotated_z(testing::box({-0.5, -0.5, 0}, {0.5, 0.5, 1}), 30, {0.5, 0.5, 0})};
  Soup soup = make_soup(operands);
  check_soup(soup, 7, proofs);
  EXPECT_GT(proofs, 100u);
}

TEST(RecipeCollinear, TheZerosItExistsFor) {
  std::vector<TriangleMesh> operands{testing::cube(1), testing::rotated_z(testing::cube(1), 20, {0.3, 0.2, 0.4})};
  Soup soup = make_soup(operands);
  // Per soup triangle u: the crossing points of triangle t's plane that lie on u's plane too
  // (u's edges through t's plane, t's edges through u's plane), on pairwise different lines.
  size_t line_zeros = 0, plane_zeros = 0;
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    const SoupTriangle& T = soup.triangles[t];
    std::vector<PointKey> keys = keys_in_plane(soup, t);
    for (const PointKey& k : keys) {
      if (k.kind != PointKind::EdgePlane) continue;
      for (int e = 0; e < 3; ++e) {
        uint32_t a = T.v[e], b = T.v[(e + 1) % 3];
        if (k.id[0] != std::min(a, b) || k.id[1] != std::max(a, b)) continue;
        EXPECT_TRUE(recipes_prove_collinear(soup, t, vertex_key(a), vertex_key(b), k));  // on t's own edge
        ++line_zeros;
      }
    }
    for (uint32_t u = 0; u < soup.triangles.size(); ++u) {
      if (coplanar_triangles(soup, t, u)) continue;  // t's own plane, under another name: no line
      const auto& U = soup.triangles[u].v;
      auto corner = [&](uint32_t v) { return v == U[0] || v == U[1] || v == U[2]; };
      std::vector<PointKey> on_u;
      for (const PointKey& k : keys)
        if (k.kind == PointKind::EdgePlane && (k.id[2] == u || (k.id[2] == t && corner(k.id[0]) && corner(k.id[1]))))
          on_u.push_back(k);
      for (size_t i = 0; i + 2 < on_u.size(); ++i) {
        const PointKey &p = on_u[i], &q = on_u[i + 1], &r = on_u[i + 2];
        auto line = [](const PointKey& k) { return std::pair{k.id[0], k.id[1]}; };
        if (line(p) == line(q) || line(q) == line(r) || line(r) == line(p)) continue;
        EXPECT_TRUE(recipes_prove_collinear(soup, t, p, q, r));
        ++plane_zeros;
      }
    }
  }
  EXPECT_GT(line_zeros, 10u);
  EXPECT_GT(plane_zeros, 0u);
  const SoupTriangle& T = soup.triangles[0];
  EXPECT_TRUE(recipes_prove_collinear(soup, 0, vertex_key(T.v[0]), vertex_key(T.v[0]), vertex_key(T.v[1])));
  // Three corners of a triangle are not collinear.
  EXPECT_FALSE(recipes_prove_collinear(soup, 0, vertex_key(T.v[0]), vertex_key(T.v[1]), vertex_key(T.v[2])));
}

TEST(RecipeCollinear, CrossingsOfAFaceSplitInTwo) {
  // A turned cube's faces are two triangles each. Where their edges cross another triangle's
  // plane, the points lie on the line where that plane meets the face's, though no recipe names
  // a triangle of the face: the rule through an edge's ends and another edge's vertex proves them
  // (one edge from each half).
  std::vector<TriangleMesh> operands{testing::cube(1), testing::rotated_z(testing::cube(1), 20, {0.3, 0.2, 0.4})};
  Soup soup = make_soup(operands);
  size_t zeros = 0;
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    const std::vector<PointKey> keys = keys_in_plane(soup, t);
    for (uint32_t u1 = 0; u1 < soup.triangles.size(); ++u1)
      for (uint32_t u2 = u1 + 1; u2 < soup.triangles.size(); ++u2) {
        if (soup.triangles[u1].operand != soup.triangles[u2].operand || !coplanar_triangles(soup, u1, u2) ||
            coplanar_triangles(soup, t, u1))
          continue;
        // Crossings of t's plane by u1's and u2's edges, each tagged with the halves it is an edge of.
        auto edge_of = [&](const PointKey& k, uint32_t u) {
          const auto& c = soup.triangles[u].v;
          auto corner = [&](uint32_t v) { return v == c[0] || v == c[1] || v == c[2]; };
          return corner(k.id[0]) && corner(k.id[1]);
        };
        // (A plane crosses a face at most twice on its outline, once more on the shared diagonal.)
        std::vector<PointKey> only1, only2, both;
        for (const PointKey& k : keys) {
          if (k.kind != PointKind::EdgePlane || k.id[2] != t) continue;
          const bool in1 = edge_of(k, u1), in2 = edge_of(k, u2);
          if (in1 && in2) both.push_back(k);
          else if (in1) only1.push_back(k);
          else if (in2) only2.push_back(k);
        }
        for (const PointKey& a : only1)
          for (const PointKey& b : only2)
            for (const PointKey& c : both) {
              ASSERT_TRUE(exactly_collinear(soup, a, b, c));
              EXPECT_TRUE(recipes_prove_collinear(soup, t, a, b, c));
              ++zeros;
            }
      }
  }
  EXPECT_GT(zeros, 10u);
}

bool same_point(const kernel::ExactPoint3& a, const kernel::ExactPoint3& b) {
  for (int k = 0; k < 3; ++k)
    if (kernel::compare_coordinate(a, b, k) != Sign::Zero) return false;
  return true;
}

// Axis-aligned boxes at coordinates that are not dyadic, one turned about z, an octahedron:
// axis-parallel edges through axis planes, diagonals through them (not at doubles), turned
// faces, coplanar crossings in the shared planes z = 0.1 and z = 0.7.
Soup mixed_boxes() {
  std::vector<TriangleMesh> operands{testing::box({0.1, 0.2, 0.1}, {0.7, 0.9, 0.7}),
                                     testing::box({0.3, -0.3, 0.1}, {1.3, 0.6, 0.7}),
                                     testing::rotated_z(testing::box({-0.3, -0.3, 0.1}, {0.3, 0.3, 0.7}), 25, {0.5, 0.5, 0}),
                                     testing::octahedron({0.6, 0.5, 0.4}, 0.45)};
  return make_soup(operands);
}

// Every point co-refinement would construct in the soup, and three-plane points of some
// triples of triangles whose planes meet in one point.
template <class Visit>
void for_each_constructed(const Soup& soup, Visit visit) {
  for (uint32_t t = 0; t < soup.triangles.size(); ++t)
    for (const PointKey& k : keys_in_plane(soup, t)) visit(k);
  for (uint32_t t = 0; t < soup.triangles.size(); t += 2)
    for (uint32_t u = t + 1; u < soup.triangles.size(); u += 3)
      for (uint32_t w = u + 1; w < soup.triangles.size(); w += 5) {
        Vec3 n[3];
        for (int i = 0; i < 3; ++i) {
          uint32_t x = i == 0 ? t : i == 1 ? u : w;
          n[i] = cross(soup.corner(x, 1) - soup.corner(x, 0), soup.corner(x, 2) - soup.corner(x, 0));
        }
        if (std::fabs(dot(n[0], cross(n[1], n[2]))) < 1e-6) continue;  // (near) parallel planes: no point
        visit(three_planes_key(t, u, w));
      }
}

TEST(DoublePoint, ClaimsAreTheExactPoint) {
  Soup soup = mixed_boxes();
  size_t claimed[4] = {}, open[4] = {};
  for_each_constructed(soup, [&](const PointKey& k) {
    Vec3 d;
    const bool whole = double_coordinates(k, soup, d) == 7;
    (whole ? claimed : open)[int(k.kind)]++;
    if (whole) {ASSERT_TRUE(same_point(exact_of(k, soup), kernel::exact_point(d))) << "kind " << int(k.kind);}
  });
  for (PointKind kind : {PointKind::Vertex, PointKind::EdgePlane, PointKind::CoplanarEdges, PointKind::ThreePlanes})
    EXPECT_GT(claimed[int(kind)], 0u) << "kind " << int(kind);
  // Diagonals and turned faces: points the recipe leaves open.
  EXPECT_GT(open[int(PointKind::EdgePlane)], 0u);
  EXPECT_EQ(open[int(PointKind::Vertex)], 0u);
}

TEST(DoubleCoordinates, EachClaimIsTheExactCoordinate) {
  // A diagonal of a box's face crossing another box's wall is known in two coordinates (the
  // face's and the wall's), a turned face's edge crossing an axis plane in one; each claimed
  // coordinate must be the exact point's.
  Soup soup = mixed_boxes();
  size_t partial[4] = {}, claims = 0;
  for_each_constructed(soup, [&](const PointKey& k) {
    Vec3 values;
    const unsigned mask = double_coordinates(k, soup, values);
    ASSERT_LT(mask, 8u);
    const kernel::ExactPoint3 exact = exact_of(k, soup);
    for (int c = 0; c < 3; ++c) {
      if (!(mask & (1u << c))) continue;
      ++claims;
      ASSERT_EQ(kernel::compare_coordinate(exact, kernel::exact_point(values), c), Sign::Zero)
          << "kind " << int(k.kind) << " coordinate " << c;
    }
    if (mask != 0 && mask != 7) partial[int(k.kind)]++;
    // The lazy point's box holds each claimed coordinate as that one double.
    const LazyPoint lazy(k, soup);
    for (int c = 0; c < 3; ++c) {
      if (mask & (1u << c)) {
        EXPECT_TRUE(lazy.box().c[c].lo == values[c] && lazy.box().c[c].hi == values[c]);
      }
    }
  });
  EXPECT_GT(claims, 0u);
  for (PointKind kind : {PointKind::EdgePlane, PointKind::CoplanarEdges, PointKind::ThreePlanes})
    EXPECT_GT(partial[int(kind)], 0u) << "kind " << int(kind);
}

}  // namespace
}  // namespace csgeval::arrangement

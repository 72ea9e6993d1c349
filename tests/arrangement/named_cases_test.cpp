// Named degenerate configurations: each asserts the exact volume, the Euler characteristic,
// the components and the validity of the rounded result.
#include <gtest/gtest.h>

#include "engine/extract/boolean_functions.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "engine/round/round.hpp"
#include "exact_result.hpp"
#include "test_meshes.hpp"

namespace csgeval::testing {
namespace {

using extract::at_least;
using extract::difference_of;
using extract::intersection_of;
using extract::union_of;

void expect_solid(const ExactResult& r, const mpq_class& volume, size_t components, long euler) {
  EXPECT_TRUE(r.valid()) << r.describe();
  EXPECT_EQ(r.volume, volume) << r.describe();
  EXPECT_EQ(r.components, components) << r.describe();
  EXPECT_EQ(r.euler, euler) << r.describe();
  // The rounded mesh keeps the exact volume here (all vertices are exact doubles).
  EXPECT_EQ(exact_volume(r.mesh), volume) << r.describe();
}

void expect_empty(const ExactResult& r) {
  EXPECT_EQ(r.volume, 0) << r.describe();
  EXPECT_TRUE(r.mesh.triangles.empty()) << r.describe();
}

TEST(NamedCases, IdenticalCubes) {
  std::vector<TriangleMesh> ops = {cube(1), cube(1)};
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  EXPECT_EQ(arr.cells.size(), 2u);  // outside, inside both
  expect_solid(evaluate_exact(arr, union_of()), 1, 1, 2);
  expect_solid(evaluate_exact(arr, intersection_of(2)), 1, 1, 2);
  expect_empty(evaluate_exact(arr, difference_of()));
}

TEST(NamedCases, CubesSharingAFace) {
  std::vector<TriangleMesh> ops = {cube(1), cube(1, {1, 0, 0})};
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  expect_solid(evaluate_exact(arr, union_of()), 2, 1, 2);
  expect_empty(evaluate_exact(arr, intersection_of(2)));
  expect_solid(evaluate_exact(arr, difference_of()), 1, 1, 2);
}

TEST(NamedCases, CubesSharingAnEdge) {
  std::vector<TriangleMesh> ops = {cube(1), cube(1, {1, 1, 0})};
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  EXPECT_EQ(arr.stats.nonmanifold_edges, 1u);
  // Two spheres glued along an edge: V - E + F = 2 + 2 - (2 - 1) = 3.
  expect_solid(evaluate_exact(arr, union_of()), 2, 1, 3);
  expect_empty(evaluate_exact(arr, intersection_of(2)));
  expect_solid(evaluate_exact(arr, difference_of()), 1, 1, 2);
}

TEST(NamedCases, CubesSharingAVertex) {
  std::vector<TriangleMesh> ops = {cube(1), cube(1, {1, 1, 1})};
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  // Glued at one vertex: 2 + 2 - 1 = 3.
  expect_solid(evaluate_exact(arr, union_of()), 2, 1, 3);
  expect_empty(evaluate_exact(arr, intersection_of(2)));
}

TEST(NamedCases, VertexTouchingAFaceOnItsDiagonal) {
  // An octahedron's vertex touches a cube face exactly on the diagonal that splits the face:
  // the face is re-triangulated through that vertex, and merging the face's coplanar
  // triangles again must keep it (the octahedron uses it).
  TriangleMesh c = cube(2, {-1, -1, -1});
  TriangleMesh o = octahedron({0, 0, 1.5}, 0.5);  // bottom vertex (0, 0, 1) on the top face
  std::vector<TriangleMesh> ops = {c, o};
  mpq_class octa = exact_volume(o);
  expect_solid(evaluate_exact(ops, union_of()), 8 + octa, 1, 3);
  expect_empty(evaluate_exact(ops, intersection_of(2)));
}

TEST(NamedCases, TenNestedCubes) {
  std::vector<TriangleMesh> ops;
  for (int i = 10; i >= 1; --i) ops.push_back(cube(i, {-i / 2.0, -i / 2.0, -i / 2.0}));
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  EXPECT_EQ(arr.component_count, 10u);
  EXPECT_EQ(arr.region_count(), 11u);
  expect_solid(evaluate_exact(arr, union_of()), 1000, 1, 2);
  expect_solid(evaluate_exact(arr, intersection_of(10)), 1, 1, 2);
  // The largest minus the rest: a shell of two surfaces.
  expect_solid(evaluate_exact(arr, difference_of()), 1000 - 729, 2, 4);
  // Inside an odd number of cubes: five nested shells.
  auto odd = [](const arrangement::WindingVector& w) { return extract::inside_count(w) % 2 == 1; };
  mpq_class v = 0;
  for (int i = 10; i >= 1; i -= 2) v += i * i * i - (i - 1) * (i - 1) * (i - 1);
  expect_solid(evaluate_exact(arr, odd), v, 10, 20);
}

TEST(NamedCases, FiftyRotatedCubesDifference) {
  // As ThingiCSG's nasty_gear: a set of rotated cubes minus another, all with the same top
  // and bottom planes, so coplanar overlap is everywhere.
  std::vector<TriangleMesh> ops;
  for (int i = 0; i < 25; ++i) ops.push_back(rotated_z(box({-1, -1, 0}, {1, 1, 1}), 3.6 * i));
  for (int i = 0; i < 25; ++i) ops.push_back(rotated_z(box({-0.8, -0.8, 0}, {0.8, 0.8, 1}), 1.8 + 3.6 * i));
  auto first_set_minus_second = [](const arrangement::WindingVector& w) {
    bool a = false, b = false;
    for (const auto& [op, value] : w.entries()) (op < 25 ? a : b) |= value > 0;
    return a && !b;
  };
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  ExactResult r = evaluate_exact(arr, first_set_minus_second);
  EXPECT_TRUE(r.valid()) << r.describe();
  EXPECT_EQ(r.components, 1u) << r.describe();  // a ring: one torus-shaped surface
  EXPECT_EQ(r.euler, 0) << r.describe();
  // Both unions are nearly disks (radius ~ half-diagonal): the ring's volume is close to
  // pi (2 - 1.28) and the exact value matches the Nef oracle (oracle_test).
  EXPECT_GT(r.volume, 2);
  EXPECT_LT(r.volume, mpq_class(23, 10));
}

TEST(NamedCases, TwentyByTwentyBeams) {
  // EMBER Fig. 24: 20 beams along x crossing 20 along y, all in one slab.
  std::vector<TriangleMesh> ops;
  for (int i = 0; i < 20; ++i) ops.push_back(box({-1, 2.0 * i, 0}, {40, 2.0 * i + 1, 1}));
  for (int j = 0; j < 20; ++j) ops.push_back(box({2.0 * j, -1, 0}, {2.0 * j + 1, 40, 1}));
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  size_t both = 0;
  for (const arrangement::Cell& c : arr.cells) both += extract::inside_count(c.winding) == 2;
  EXPECT_EQ(both, 400u);
  // Outside, 40 beams in 21 pieces each, 400 crossings.
  EXPECT_EQ(arr.region_count(), 1u + 40u * 21u + 400u);
  expect_solid(evaluate_exact(arr, at_least(2)), 400, 400, 800);
  ExactResult u = evaluate_exact(arr, union_of());
  EXPECT_TRUE(u.valid()) << u.describe();
  EXPECT_EQ(u.volume, 40 * 41 - 400);
  EXPECT_EQ(u.components, 1u);
  // A grid with 19 x 19 holes: genus 361, euler 2 - 2 * 361.
  EXPECT_EQ(u.euler, 2 - 2 * 361);
}

TEST(NamedCases, TwentyCubesSharingTopAndBottom) {
  // EMBER Fig. 25: overlapping cubes in a row, all between z = 0 and z = 1.
  std::vector<TriangleMesh> ops;
  for (int i = 0; i < 20; ++i) ops.push_back(cube(1, {0.5 * i, 0.25 * (i % 2), 0}));
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  ExactResult u = evaluate_exact(arr, union_of());
  EXPECT_TRUE(u.valid()) << u.describe();
  EXPECT_EQ(u.components, 1u);
  EXPECT_EQ(u.euler, 2);
  // Union of the 2D footprints times height 1, computed by strips of width 0.5.
  mpq_class area = 0;
  for (int s = 0; s < 21; ++s) {
    // Strip [0.5 s, 0.5 s + 0.5] is covered by cubes i with 0.5 i <= 0.5 s < 0.5 i + 1, i.e. i = s-1, s.
    bool even = false, odd = false;
    for (int i : {s - 1, s})
      if (i >= 0 && i < 20) {
        (i % 2 ? odd : even) = true;
      }
    mpq_class lo = even ? 0 : mpq_class(1, 4), hi = odd ? mpq_class(5, 4) : 1;
    area += mpq_class(1, 2) * (hi - lo);
  }
  EXPECT_EQ(u.volume, area);
  expect_empty(evaluate_exact(arr, intersection_of(20)));
}

TEST(NamedCases, SelfUnionOfSelfIntersectingMesh) {
  // One operand: two overlapping cubes in one mesh (self-intersecting, PWN).
  TriangleMesh m = cube(2), b = cube(2, {1, 1, 1});
  uint32_t base = uint32_t(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Triangle t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  std::vector<TriangleMesh> ops = {m};
  expect_solid(evaluate_exact(ops, [](const arrangement::WindingVector& w) { return w[0] > 0; }), 15, 1, 2);
  // Winding number 2 where the cubes overlap.
  expect_solid(evaluate_exact(ops, [](const arrangement::WindingVector& w) { return w[0] > 1; }), 1, 1, 2);
}

TEST(NamedCases, HollowBall) {
  TriangleMesh outer = sphere({0, 0, 0}, 2, 24, 12), inner = sphere({0, 0, 0}, 1, 24, 12);
  std::vector<TriangleMesh> ops = {outer, inner};
  ExactResult r = evaluate_exact(ops, difference_of());
  EXPECT_TRUE(r.valid()) << r.describe();
  EXPECT_EQ(r.volume, exact_volume(outer) - exact_volume(inner));
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.euler, 4);
  // The cavity is its own component, nested: its cell knows it is inside the outer ball.
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  EXPECT_EQ(arr.component_count, 2u);
}

TEST(NamedCases, InsideAtLeastKOfNSpheres) {
  // Zhou Fig. 31: regions inside >= k of n overlapping spheres. Each point inside m spheres is
  // counted by the m results k = 1..m, so the volumes add up to the spheres' total.
  std::vector<TriangleMesh> ops;
  for (int i = 0; i < 5; ++i) {
    double a = 2 * M_PI * i / 5;
    ops.push_back(sphere({0.6 * std::cos(a), 0.6 * std::sin(a), 0.1 * i}, 1, 20, 10));
  }
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  mpq_class total = 0, spheres = 0;
  for (const TriangleMesh& s : ops) spheres += exact_volume(s);
  mpq_class previous = -1;
  for (uint32_t k = 1; k <= 5; ++k) {
    ExactResult r = evaluate_exact(arr, at_least(k));
    EXPECT_TRUE(r.valid()) << "k " << k << ": " << r.describe();
    EXPECT_GT(r.volume, 0) << "k " << k;
    if (k > 1) {
      EXPECT_LT(r.volume, previous) << "k " << k;
    }
    previous = r.volume;
    total += r.volume;
  }
  EXPECT_EQ(total, spheres);
}

TEST(NamedCases, ZeroVolumePartsVanish) {
  // A flat "box" of zero height: every face has its reverse twin, nothing bounds volume.
  std::vector<TriangleMesh> ops = {cube(1), box({0.25, 0.25, 0.5}, {0.75, 0.75, 0.5})};
  ExactResult r = evaluate_exact(ops, union_of());
  expect_solid(r, 1, 1, 2);
}

TEST(NamedCases, InvertedOperandHasNegativeWinding) {
  std::vector<TriangleMesh> ops = {cube(2), reversed(cube(1))};
  arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  // Inside the reversed cube the winding number of operand 1 is -1.
  bool found = false;
  for (const arrangement::Cell& c : arr.cells) found |= c.winding[1] == -1;
  EXPECT_TRUE(found);
  // Sum of windings > 0 removes the small cube from the big one.
  auto sum_positive = [](const arrangement::WindingVector& w) { return w[0] + w[1] > 0; };
  expect_solid(evaluate_exact(arr, sum_positive), 7, 1, 2);
}

// Rounding re-arranges the engine's own result when it must repair it; were that result not
// closed (a bug upstream), the re-arrangement's NotClosedError would name "operand 0" and the
// caller would drop a user's leaf for it: it is a RoundingError (an internal error) instead.
TEST(NamedCases, AnOpenResultIsARoundingErrorNotAnOpenOperand) {
  const std::vector<TriangleMesh> ops = {cube(2), cube(2, {1, 1, 1})};
  const arrangement::Arrangement arr = arrangement::build_arrangement(ops);
  std::vector<std::array<uint32_t, 3>> triangles = extract::extract_boundary(arr, union_of());
  // A triangle through the solid's surface (the crossing forces the repair's re-arrangement),
  // whose edges nothing cancels.
  auto vertex = [&](Vec3 p) {
    for (uint32_t v = 0; v < arr.vertices.size(); ++v)
      if (arrangement::nearest_doubles(arr.vertices[v]) == p) return v;
    ADD_FAILURE() << "no vertex at " << p.x << " " << p.y << " " << p.z;
    return 0u;
  };
  triangles.push_back({vertex({0, 0, 0}), vertex({3, 3, 3}), vertex({0, 2, 2})});
  EXPECT_THROW(round::round_solid(arr, triangles), round::RoundingError);
}

// The check evaluate_boolean makes on every exact result before rounding (a culled arrangement
// whose result does not close is built again in full; a full one is an internal error): a
// union's boundary closes, also where the solids touch along an edge (four faces there); one
// triangle less does not.
TEST(NamedCases, TheExactResultsEdgesCancel) {
  for (const std::vector<TriangleMesh>& ops :
       {std::vector<TriangleMesh>{cube(2), cube(2, {1, 1, 1})}, std::vector<TriangleMesh>{cube(1), cube(1, {1, 1, 0})}}) {
    const arrangement::Arrangement arr = arrangement::build_arrangement(ops);
    std::vector<std::array<uint32_t, 3>> triangles = extract::extract_boundary(arr, union_of());
    ASSERT_FALSE(triangles.empty());
    EXPECT_TRUE(edges_cancel(triangles));
    triangles.pop_back();
    EXPECT_FALSE(edges_cancel(triangles));
  }
}

}  // namespace
}  // namespace csgeval::testing

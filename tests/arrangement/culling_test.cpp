// Culling before co-refinement gives the same exact solid as the full arrangement: on random
// configurations (most on a lattice: coplanar faces, shared edges and vertices, copies, nested
// shells) under random read-once formulas, and on named cases -- an operand swallowed whole by a
// union, nested differences, an intersection with a far operand, solids touching along a face,
// an edge or a vertex where the tree's boxes are cut. The trees are forced deep (a few triangles
// per box) so that many cuts cross the solids. Union, intersection and difference are also
// checked against CGAL's Nef polyhedra over rationals.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <cstring>
#include <random>

#include "engine/arrangement/arrangement.hpp"
#include "engine/evaluate.hpp"
#include "engine/extract/extract.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "exact_result.hpp"
#include "nef_oracle.hpp"
#include "random_configurations.hpp"
#include "same_solid_checks.hpp"

namespace csgeval::testing {
namespace {

using arrangement::BooleanFormula;
using F = BooleanFormula;

F formula_of(F::Op op, uint32_t n) {
  std::vector<F::Node> nodes;
  for (uint32_t i = 0; i < n; ++i) nodes.push_back({F::Op::kLeaf, 0, i});
  nodes.push_back({op, n, 0});
  return F(std::move(nodes));
}

extract::InsideFunction inside_of(const F& f) {
  return [&f](const arrangement::WindingVector& w) { return f.evaluate(w); };
}

// A straight prism over triangle abc (in the xy plane) from z0 to z1, outward.
TriangleMesh prism(std::array<double, 2> a, std::array<double, 2> b, std::array<double, 2> c, double z0, double z1) {
  if ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0) std::swap(b, c);  // counter-clockwise
  TriangleMesh m;
  for (double z : {z0, z1})
    for (const auto& p : {a, b, c}) m.vertices.push_back({p[0], p[1], z});
  m.triangles = {{0, 2, 1}, {3, 4, 5}};
  for (uint32_t i = 0; i < 3; ++i) {
    const uint32_t j = (i + 1) % 3;
    m.triangles.push_back({i, j, j + 3});
    m.triangles.push_back({i, j + 3, i + 3});
  }
  return m;
}

// Geometry fuzzer seed 39, minimized: a union whose prism's caps lie in the planes of a box's
// faces (coplanar groups, whose member edges culling clips to the leaves) and whose cap edge
// from (2, 0) to (1, 3) passes through the tree's edge x = y = 1.5: it runs from one leaf into
// another through the corner of a third, which it only touches there.
std::vector<TriangleMesh> edge_through_a_box_edge() {
  return {prism({-2, 0}, {2, 0}, {1, 3}, -1, 2), tetrahedron({-1, -1, -2}, {3, 2, -2}, {0, -1, 1}, {2, 0, -2}),
          box({2, 2, -2}, {4, 4, 0}), prism({-2, 0}, {1, -1}, {-1, 3}, -1, 1), box({-1, -1, -1}, {0, 1, 2})};
}

struct Both {
  ExactResult full, culled;
  bool was_culled = false;
  size_t plane_leaves = 0;  // leaves a coplanar stack's plane decided
  size_t full_faces = 0, culled_faces = 0;
};

// The function through the full arrangement and through a forced, deep culled one.
Both evaluate_both(const std::vector<TriangleMesh>& solids, const F& f, uint32_t leaf_triangles = 3) {
  Both b;
  const arrangement::Arrangement full = arrangement::build_arrangement(solids);
  b.full_faces = full.stats.faces;
  b.full = evaluate_exact(full, inside_of(f));
  arrangement::ArrangementOptions options;
  options.formula = &f;
  options.always_cull = true;
  options.cull.leaf_triangles = leaf_triangles;
  options.cull.work_per_triangle = 1u << 20;
  const arrangement::Arrangement arr = arrangement::build_arrangement(solids, options);
  b.was_culled = arr.stats.culled;
  b.plane_leaves = arr.stats.cull_plane_leaves;
  b.culled_faces = arr.stats.faces;
  b.culled = evaluate_exact(arr, inside_of(f));
  return b;
}

void expect_same(const Both& b, const std::string& what) { expect_same_solid(b.culled, b.full, what); }

TEST(Culling, RandomConfigurationsMatchTheFullArrangement) {
  size_t culled = 0;
  for (uint64_t seed = 0; seed < 160; ++seed) {
    const std::vector<TriangleMesh> solids = random_configuration(seed);
    std::mt19937_64 rng(seed * 7 + 3);
    const F f = random_formula(rng, uint32_t(solids.size()));
    const Both b = evaluate_both(solids, f, 2 + uint32_t(seed % 4));
    culled += b.was_culled;
    expect_same(b, "seed " + std::to_string(seed));
    if (HasFailure()) return;
  }
  EXPECT_GT(culled, 140u);  // the rest met a configuration culling hands back
}

TEST(Culling, UnionIntersectionDifferenceMatchNef) {
  for (uint64_t seed = 1000; seed < 1060; ++seed) {
    const std::vector<TriangleMesh> solids = random_configuration(seed);
    const uint32_t n = uint32_t(solids.size());
    const std::pair<F::Op, NefOperation> cases[] = {{F::Op::kUnion, NefOperation::Union},
                                                    {F::Op::kIntersection, NefOperation::Intersection},
                                                    {F::Op::kDifference, NefOperation::Difference}};
    for (auto [op, nef] : cases) {
      const F f = formula_of(op, n);
      const Both b = evaluate_both(solids, f);
      ASSERT_EQ(b.culled.volume, nef_volume(solids, nef)) << "seed " << seed << ": " << b.culled.describe();
      ASSERT_TRUE(b.culled.valid()) << "seed " << seed;
    }
  }
}

TEST(Culling, NamedCases) {
  // A union where one operand is swallowed whole by another.
  {
    const std::vector<TriangleMesh> s = {box({0, 0, 0}, {4, 4, 4}), box({1, 1, 1}, {2, 2, 2}),
                                         box({3.5, 1, 1}, {5, 2, 2})};
    const Both b = evaluate_both(s, formula_of(F::Op::kUnion, 3));
    EXPECT_TRUE(b.was_culled);
    expect_same(b, "swallowed");
    EXPECT_EQ(b.culled.volume, mpq_class(64 + 1));  // the third box reaches 1 beyond the first
  }
  // Nested differences: (A - (B - (C - D))).
  {
    const std::vector<TriangleMesh> s = {box({0, 0, 0}, {8, 8, 8}), box({1, 1, 1}, {7, 7, 9}),
                                         box({2, 2, 2}, {6, 6, 10}), box({3, 3, 3}, {5, 5, 11})};
    const F f = nested_differences_formula();
    const Both b = evaluate_both(s, f);
    EXPECT_TRUE(b.was_culled);
    expect_same(b, "nested differences");
  }
  // An intersection with a far operand: empty, found without co-refining anything.
  {
    const std::vector<TriangleMesh> s = {sphere({0, 0, 0}, 1, 16, 8), sphere({0.5, 0, 0}, 1, 16, 8),
                                         box({10, 10, 10}, {11, 11, 11})};
    const Both b = evaluate_both(s, formula_of(F::Op::kIntersection, 3));
    EXPECT_TRUE(b.was_culled);
    expect_same(b, "far intersection");
    EXPECT_EQ(b.culled.volume, 0);
  }
  // An edge passing through a box's edge (the leaf it touches there must not split it).
  for (uint32_t leaf : {24u, 3u, 8u}) {
    const Both b = evaluate_both(edge_through_a_box_edge(), formula_of(F::Op::kUnion, 5), leaf);
    EXPECT_TRUE(b.was_culled);
    expect_same(b, "edge through a box edge, leaves of " + std::to_string(leaf));
    EXPECT_EQ(b.culled.volume, nef_volume(edge_through_a_box_edge(), NefOperation::Union));
  }
  // Touching along a face, an edge and a vertex, with coplanar faces: the boxes of a deep tree
  // cut through every contact.
  {
    const std::vector<TriangleMesh> s = {box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 1, 1}),
                                         box({1, 1, 0}, {2, 2, 1}), box({2, 2, 1}, {3, 3, 2}),
                                         box({0.25, 0.25, 1}, {0.75, 0.75, 1.5})};
    for (F::Op op : {F::Op::kUnion, F::Op::kDifference}) {
      const Both b = evaluate_both(s, formula_of(op, uint32_t(s.size())), 2);
      EXPECT_TRUE(b.was_culled);
      expect_same(b, "touching");
    }
  }
}

// `m` turned about the z axis by the angle whose cosine and sine are c and s.
TriangleMesh turned(TriangleMesh m, double c, double s) {
  for (Vec3& p : m.vertices) p = {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
  return m;
}

// Coplanar stacks (cull_tree.cpp, reduced_by_plane): boxes turned about z share their top and
// bottom planes, as 2.5D models' parts do; where one operand's face in such a plane stands for
// the box's function, its neighbours must share its cuts. Union, intersection, difference and
// a difference whose subtracted boxes' tops make the stack (the face standing as an outside),
// against the full arrangement exactly, with deep and shallow trees.
TEST(Culling, CoplanarStacksDecidedByTheirPlane) {
  const double turns[][2] = {{1, 0}, {0.8, 0.6}, {35.0 / 37, 12.0 / 37}, {12.0 / 13, 5.0 / 13}, {15.0 / 17, 8.0 / 17},
                             {24.0 / 25, 7.0 / 25}, {21.0 / 29, 20.0 / 29}};
  std::vector<TriangleMesh> cubes;
  for (const auto& t : turns) cubes.push_back(turned(box({-1, -1, -1}, {1, 1, 1}), t[0], t[1]));
  const uint32_t n = uint32_t(cubes.size());
  // A plate with two boxes taken out whose tops lie in the plate's top plane, and a third one
  // standing on it (coplanar faces facing each other).
  const std::vector<TriangleMesh> plate = {box({0, 0, 0}, {4, 4, 1}), box({0.5, 0.5, -1}, {2, 2, 1}),
                                           turned(box({1, 1, -1}, {2.5, 2.5, 1}), 0.8, 0.6),
                                           box({0.8, 0.8, 1}, {1.7, 1.7, 2})};
  const F plate_formula(std::vector<F::Node>{{F::Op::kLeaf, 0, 0},
                                             {F::Op::kLeaf, 0, 1},
                                             {F::Op::kLeaf, 0, 2},
                                             {F::Op::kDifference, 3, 0},
                                             {F::Op::kLeaf, 0, 3},
                                             {F::Op::kUnion, 2, 0}});
  const struct {
    const char* what;
    const std::vector<TriangleMesh>& solids;
    F f;
    bool faces_stand;  // some box's function is a face's side (a difference's tops decide boxes empty)
  } cases[] = {{"turned cubes, union", cubes, formula_of(F::Op::kUnion, n), true},
               {"turned cubes, intersection", cubes, formula_of(F::Op::kIntersection, n), true},
               {"turned cubes, difference", cubes, formula_of(F::Op::kDifference, n), false},
               {"plate with holes and a box on it", plate, plate_formula, true}};
  for (const auto& c : cases) {
    size_t plane_leaves = 0;
    for (uint32_t leaf : {2u, 6u, 24u}) {
      const Both b = evaluate_both(c.solids, c.f, leaf);
      EXPECT_TRUE(b.was_culled) << c.what << ", leaves of " << leaf;
      expect_same(b, std::string(c.what) + ", leaves of " + std::to_string(leaf));
      plane_leaves += b.plane_leaves;
    }
    if (c.faces_stand) {
      EXPECT_GT(plane_leaves, 0u) << c.what;
    }
  }
}

// Mirrored parts cross in their planes of symmetry, which are the middles of a symmetric model's
// boxes: the tree splits off the middle (cull_tree.cpp, kOffMiddle), or an intersection segment
// would lie in a box face and culling would give up. A gear of cubes turned both ways about z
// (nasty_gear's): culled, against the full arrangement exactly, and its squarer boxes find the
// union decided inside the gear's envelope (fewer than half the full arrangement's faces).
TEST(Culling, MirroredPartsCrossingInTheBoxMiddles) {
  const double turns[][2] = {{0.8, 0.6},           {12.0 / 13, 5.0 / 13},  {15.0 / 17, 8.0 / 17},
                             {24.0 / 25, 7.0 / 25}, {21.0 / 29, 20.0 / 29}, {35.0 / 37, 12.0 / 37}};
  // Two gears, the second half as wide, standing in the first one's top (nasty_gear_2).
  std::vector<TriangleMesh> cubes = {box({-2, -2, -1}, {2, 2, 1}), box({-1, -1, 0}, {1, 1, 2})};
  for (const auto& t : turns)
    for (double s : {t[1], -t[1]}) {
      cubes.push_back(turned(box({-2, -2, -1}, {2, 2, 1}), t[0], s));
      cubes.push_back(turned(box({-1, -1, 0}, {1, 1, 2}), t[0], s));
    }
  const F f = formula_of(F::Op::kUnion, uint32_t(cubes.size()));
  for (uint32_t leaf : {6u, 24u}) {
    const Both b = evaluate_both(cubes, f, leaf);
    ASSERT_TRUE(b.was_culled) << "leaves of " << leaf;
    expect_same(b, "mirrored turned cubes, leaves of " + std::to_string(leaf));
    EXPECT_LT(2 * b.culled_faces, b.full_faces) << "leaves of " << leaf;
  }
}

// The whole pipeline's output (extraction, coplanar merging, rounding) without culling and with
// forced, deep culling.
struct Outputs {
  TriangleMesh full, culled;
  bool was_culled = false;
};

Outputs outputs_both(const std::vector<TriangleMesh>& solids, const F& f, uint32_t leaf_triangles) {
  Outputs o;
  o.full = evaluate_boolean(solids, inside_of(f));
  EvaluateOptions options;
  options.formula = f;
  options.always_cull = true;
  options.cull.leaf_triangles = leaf_triangles;
  options.cull.work_per_triangle = 1u << 20;
  EvaluateStats stats;
  o.culled = evaluate_boolean(solids, inside_of(f), options, &stats);
  o.was_culled = stats.arrangement.culled;
  return o;
}

void expect_identical(const Outputs& o, const std::string& what) {
  ASSERT_EQ(o.culled.vertices.size(), o.full.vertices.size()) << what;
  EXPECT_EQ(canonical(o.culled.triangles), canonical(o.full.triangles)) << what;
  // Bit for bit (memcmp of no vertices would be given null pointers).
  EXPECT_TRUE(o.full.vertices.empty() ||
              std::memcmp(o.culled.vertices.data(), o.full.vertices.data(), o.full.vertices.size() * sizeof(Vec3)) == 0)
      << what;
}

// The named cases once more through the whole pipeline: the same vertices and the same triangles
// (in another order: the triangulations of merged faces list them by insertion). (Not so in
// general: where an operand is irrelevant, the full arrangement leaves the points where it
// crosses the result's edges on them, which culling never makes, and where coplanar copies
// take turns across a box face the culled one keeps that face's cut: the same solid, checked
// above by exact volume and topology, with other vertices on its edges and faces.)
TEST(Culling, NamedCasesGiveTheUnculledOutputExactly) {
  const std::vector<TriangleMesh> swallowed = {box({0, 0, 0}, {4, 4, 4}), box({1, 1, 1}, {2, 2, 2}),
                                               box({3.5, 1, 1}, {5, 2, 2})};
  const std::vector<TriangleMesh> nested = {box({0, 0, 0}, {8, 8, 8}), box({1, 1, 1}, {7, 7, 9}),
                                            box({2, 2, 2}, {6, 6, 10}), box({3, 3, 3}, {5, 5, 11})};
  const F nested_differences = nested_differences_formula();
  const std::vector<TriangleMesh> far = {sphere({0, 0, 0}, 1, 16, 8), sphere({0.5, 0, 0}, 1, 16, 8),
                                         box({10, 10, 10}, {11, 11, 11})};
  const std::vector<TriangleMesh> touching = {box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 1, 1}),
                                              box({1, 1, 0}, {2, 2, 1}), box({2, 2, 1}, {3, 3, 2}),
                                              box({0.25, 0.25, 1}, {0.75, 0.75, 1.5})};
  const std::vector<TriangleMesh> edge_through = edge_through_a_box_edge();
  // A box inside the first one with faces on the two faces at its straight vertex: the full
  // arrangement cuts every triangle there (coplanar groups); both results drop the vertex.
  const std::vector<TriangleMesh> on_faces = {box_with_a_vertex_on_an_edge(), box({0.5, 0, 3}, {3.5, 1, 4})};
  const std::vector<TriangleMesh> spheres = {sphere({0, 0, 0}, 1, 24, 12), sphere({0.6, 0.1, 0}, 1, 24, 12),
                                             sphere({0.2, 0.5, 0.3}, 0.4, 12, 6)};
  const struct {
    const char* what;
    const std::vector<TriangleMesh>& solids;
    F f;
  } cases[] = {{"swallowed", swallowed, formula_of(F::Op::kUnion, 3)},
               {"nested differences", nested, nested_differences},
               {"far intersection", far, formula_of(F::Op::kIntersection, 3)},
               {"far union", far, formula_of(F::Op::kUnion, 3)},
               {"touching union", touching, formula_of(F::Op::kUnion, 5)},
               {"touching difference", touching, formula_of(F::Op::kDifference, 5)},
               {"touching intersection", touching, formula_of(F::Op::kIntersection, 2)},
               {"spheres union", spheres, formula_of(F::Op::kUnion, 3)},
               {"spheres difference", spheres, formula_of(F::Op::kDifference, 3)},
               {"edge through a box edge", edge_through, formula_of(F::Op::kUnion, 5)},
               {"box on the faces at a straight vertex", on_faces, formula_of(F::Op::kUnion, 2)}};
  for (const auto& c : cases)
    for (uint32_t leaf : {2u, 8u}) {
      const Outputs o = outputs_both(c.solids, c.f, leaf);
      EXPECT_TRUE(o.was_culled) << c.what;
      expect_identical(o, std::string(c.what) + ", leaves of " + std::to_string(leaf));
    }
  const Outputs o = outputs_both(on_faces, formula_of(F::Op::kUnion, 2), 2);
  EXPECT_EQ(o.full.vertices.size(), 8u);
  EXPECT_EQ(o.full.triangles.size(), 12u);
  EXPECT_DOUBLE_EQ(signed_volume(o.full), 64.0);
}

TriangleMesh culled_mesh(const std::vector<TriangleMesh>& ops, const F& f, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  EvaluateOptions options;
  options.formula = f;
  return evaluate_boolean(ops, inside_of(f), options);
}

TEST(Culling, SameOutputForOneAndTwoThreads) {
  std::vector<TriangleMesh> ops;
  for (int i = 0; i < 12; ++i) ops.push_back(sphere({0.7 * i, 0.2 * (i % 3), 0.1 * i}, 1, 24, 12));
  const F f = formula_of(F::Op::kUnion, uint32_t(ops.size()));
  const TriangleMesh one = culled_mesh(ops, f, 1), two = culled_mesh(ops, f, 2);
  ASSERT_FALSE(one.triangles.empty());
  ASSERT_EQ(one.vertices.size(), two.vertices.size());
  ASSERT_EQ(one.triangles, two.triangles);
  EXPECT_EQ(std::memcmp(one.vertices.data(), two.vertices.data(), one.vertices.size() * sizeof(Vec3)), 0);
}

}  // namespace
}  // namespace csgeval::testing

// Culling by whole triangles (triangle_cull.hpp) gives the same exact solid as the full
// arrangement: random configurations (lattice ones: coplanar faces, shared edges and vertices,
// copies, nested shells) under random read-once formulas, and named cases -- a union where an
// operand is swallowed whole, nested differences, an intersection with a far operand, solids
// touching along a face, an edge or a vertex.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <random>

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/triangle_cull.hpp"
#include "engine/evaluate.hpp"
#include "exact_result.hpp"
#include "random_configurations.hpp"
#include "same_solid_checks.hpp"
#include "test_meshes.hpp"

namespace csgeval::testing {
namespace {

using arrangement::BooleanFormula;
using F = BooleanFormula;

struct Both {
  ExactResult full, culled;
  bool by_triangles = false;
  size_t dropped = 0;
};

Both evaluate_both(const std::vector<TriangleMesh>& solids, const F& f) {
  const auto inside = [&f](const arrangement::WindingVector& w) { return f.evaluate(w); };
  Both b;
  arrangement::ArrangementOptions full;
  full.triangle_culling = arrangement::TriangleCulling::kNever;
  b.full = evaluate_exact(arrangement::build_arrangement(solids, full), inside);
  arrangement::ArrangementOptions options;
  options.formula = &f;
  options.always_cull = false;
  options.triangle_culling = arrangement::TriangleCulling::kAlways;
  const arrangement::Arrangement arr = arrangement::build_arrangement(solids, options);
  b.by_triangles = arr.stats.culled_by_triangles;
  b.dropped = arr.stats.culled_triangles;
  b.culled = evaluate_exact(arr, inside);
  return b;
}

void expect_same(const Both& b, const std::string& what) { expect_same_solid(b.culled, b.full, what); }

TEST(TriangleCull, RandomConfigurationsMatchTheFullArrangement) {
  size_t culled = 0, dropped = 0;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    const std::vector<TriangleMesh> solids = random_configuration(seed);
    std::mt19937_64 rng(seed * 11 + 5);
    const F f = random_formula(rng, uint32_t(solids.size()), seed % 2 == 1);
    const Both b = evaluate_both(solids, f);
    culled += b.by_triangles;
    dropped += b.dropped;
    expect_same(b, "seed " + std::to_string(seed));
    if (HasFailure()) return;
  }
  EXPECT_GT(culled, 250u);
  EXPECT_GT(dropped, 1000u);
}

F formula_of(F::Op op, uint32_t n) { return F::flat(op, n); }

struct Named {
  const char* what;
  std::vector<TriangleMesh> solids;
  F f;
  size_t dropped_at_least;  // triangles the culling must drop (only triangles with pairs are)
};

std::vector<Named> named_cases() {
  const std::vector<TriangleMesh> touching = {box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 1, 1}),
                                              box({1, 1, 0}, {2, 2, 1}), box({2, 2, 1}, {3, 3, 2}),
                                              box({0.25, 0.25, 1}, {0.75, 0.75, 1.5})};
  // Inside a big box: one box sharing its corner and edges (on the big box's faces), one
  // touching it along a face from inside, one crossing out; a union drops all but the crossing
  // parts.
  const std::vector<TriangleMesh> corners = {box({0, 0, 0}, {4, 4, 4}), box({0, 0, 0}, {1, 1, 1}),
                                             box({1, 1, 1}, {2, 2, 2}), box({3, 1, 1}, {5, 2, 2})};
  return {
      // Two boxes crossing each other inside a third (their pairs all inside it), and one
      // reaching out of it.
      {"swallowed union",
       {box({0, 0, 0}, {4, 4, 4}), box({1, 1, 1}, {2.5, 2.5, 2.5}), box({2, 1.5, 1.5}, {3, 3, 3}),
        box({3.5, 1, 1}, {5, 2, 2})},
       formula_of(F::Op::kUnion, 4),
       8},
      {"nested differences",
       {box({0, 0, 0}, {8, 8, 8}), box({1, 1, 1}, {7, 7, 9}), box({2, 2, 2}, {6, 6, 10}), box({3, 3, 3}, {5, 5, 11})},
       nested_differences_formula(),
       1},
      {"far intersection",
       {sphere({0, 0, 0}, 1, 16, 8), sphere({0.5, 0, 0}, 1, 16, 8), box({10, 10, 10}, {11, 11, 11})},
       formula_of(F::Op::kIntersection, 3),
       12},
      {"spheres union",
       {sphere({0, 0, 0}, 1, 24, 12), sphere({0.6, 0.1, 0}, 1, 24, 12), sphere({0.2, 0.5, 0.3}, 0.4, 12, 6)},
       formula_of(F::Op::kUnion, 3),
       30},
      {"touching union", touching, formula_of(F::Op::kUnion, 5), 0},
      {"touching difference", touching, formula_of(F::Op::kDifference, 5), 0},
      {"touching intersection", touching, formula_of(F::Op::kIntersection, 5), 1},
      {"shared corners union", corners, formula_of(F::Op::kUnion, 4), 4},
      {"shared corners difference", corners, formula_of(F::Op::kDifference, 4), 0},
  };
}

TEST(TriangleCull, NamedCasesMatchTheFullArrangement) {
  for (const Named& c : named_cases()) {
    const Both b = evaluate_both(c.solids, c.f);
    EXPECT_TRUE(b.by_triangles) << c.what;
    EXPECT_GE(b.dropped, c.dropped_at_least) << c.what;
    expect_same(b, c.what);
  }
}

// The whole pipeline (extraction, coplanar merging, rounding): the same vertices, bit for bit,
// and the same triangles. A dropped triangle is where the function is constant, so no output
// face or edge meets it and no output vertex comes from it.
TEST(TriangleCull, NamedCasesGiveTheUnculledOutputExactly) {
  for (const Named& c : named_cases()) {
    const auto inside = [&c](const arrangement::WindingVector& w) { return c.f.evaluate(w); };
    EvaluateOptions full;
    full.triangle_culling = arrangement::TriangleCulling::kNever;
    const TriangleMesh a = evaluate_boolean(c.solids, inside, full);
    EvaluateOptions culled;
    culled.formula = c.f;
    culled.triangle_culling = arrangement::TriangleCulling::kAlways;
    EvaluateStats stats;
    const TriangleMesh b = evaluate_boolean(c.solids, inside, culled, &stats);
    EXPECT_TRUE(stats.arrangement.culled_by_triangles) << c.what;
    ASSERT_EQ(a.vertices.size(), b.vertices.size()) << c.what;
    EXPECT_TRUE(a.vertices.empty() || std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vec3)) == 0)
        << c.what;
    EXPECT_EQ(canonical(a.triangles), canonical(b.triangles)) << c.what;
  }
}

// Culled by triangles at one thread and at two: the same bytes (the groups' traces, the dead
// triangles and the patches' classification are exact, whichever thread finds them).
TEST(TriangleCull, SameOutputForOneAndTwoThreads) {
  std::vector<TriangleMesh> ops;
  for (int i = 0; i < 12; ++i)
    ops.push_back(sphere({0.35 * (i % 4), 0.3 * (i / 4), 0.1 * (i % 3)}, 0.6 + 0.05 * (i % 5), 20, 10));
  const F f = formula_of(F::Op::kUnion, uint32_t(ops.size()));
  const auto inside = [&f](const arrangement::WindingVector& w) { return f.evaluate(w); };
  const auto run = [&](int threads, bool& culled) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    EvaluateOptions options;
    options.formula = f;
    options.triangle_culling = arrangement::TriangleCulling::kAlways;
    EvaluateStats stats;
    TriangleMesh m = evaluate_boolean(ops, inside, options, &stats);
    culled = stats.arrangement.culled_by_triangles && stats.arrangement.culled_triangles > 0;
    return m;
  };
  bool culled_one = false, culled_two = false;
  const TriangleMesh one = run(1, culled_one), two = run(2, culled_two);
  EXPECT_TRUE(culled_one);
  EXPECT_TRUE(culled_two);
  ASSERT_FALSE(one.triangles.empty());
  ASSERT_EQ(one.vertices.size(), two.vertices.size());
  EXPECT_EQ(one.triangles, two.triangles);
  EXPECT_EQ(std::memcmp(one.vertices.data(), two.vertices.data(), one.vertices.size() * sizeof(Vec3)), 0);
}

}  // namespace
}  // namespace csgeval::testing

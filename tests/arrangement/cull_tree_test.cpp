// The culling tree's two promises, checked against brute force on random configurations: the
// reference point of every box has the winding numbers a ray to infinity through all triangles
// gives, and at points of a box the function restricted to the box (its folded formula) agrees
// with the whole function evaluated on every operand's winding number.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/arrangement/cull_tree.hpp"
#include "engine/arrangement/operand_checks.hpp"
#include "engine/arrangement/segment_trace.hpp"
#include "random_configurations.hpp"

namespace csgeval::arrangement {
namespace {

using F = BooleanFormula;

// A random read-once formula over operands 0..n-1 (each once), in postfix.
void random_formula(std::mt19937_64& rng, std::vector<uint32_t> ops, std::vector<F::Node>& out) {
  if (ops.size() == 1) {
    out.push_back({F::Op::kLeaf, 0, ops[0]});
    return;
  }
  std::uniform_int_distribution<int> kind(0, 3);
  const int k = kind(rng);
  const size_t parts = std::min<size_t>(ops.size(), 2 + rng() % 2);
  std::vector<std::vector<uint32_t>> groups(parts);
  for (size_t i = 0; i < ops.size(); ++i) groups[i < parts ? i : rng() % parts].push_back(ops[i]);
  for (auto& g : groups) random_formula(rng, g, out);
  const F::Op op = k == 0 ? F::Op::kUnion : k == 1 ? F::Op::kIntersection : F::Op::kDifference;
  out.push_back({op, uint32_t(parts), 0});
  if (k == 3) out.push_back({F::Op::kComplement, 1, 0});
}

F random_formula(std::mt19937_64& rng, uint32_t n) {
  std::vector<uint32_t> ops(n);
  for (uint32_t i = 0; i < n; ++i) ops[i] = i;
  std::shuffle(ops.begin(), ops.end(), rng);
  std::vector<F::Node> nodes;
  random_formula(rng, ops, nodes);
  return F(std::move(nodes));
}

WindingVector inside_vector(uint32_t mask, uint32_t n) {
  WindingVector w;
  for (uint32_t i = 0; i < n; ++i)
    if (mask >> i & 1) w.add_entry(i, 1);
  return w;
}

TEST(BooleanFormula, FoldingAgreesWithSubstitution) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const uint32_t n = 1 + uint32_t(rng() % 6);
    const F f = random_formula(rng, n);
    std::vector<int> flag(n);
    for (int& x : flag) x = int(rng() % 3) - 1;
    const F g = f.fold([&](uint32_t op) { return flag[op]; });
    // The folded formula depends on exactly the variables left, and agrees everywhere.
    std::vector<uint32_t> left = g.is_constant() ? std::vector<uint32_t>{} : g.operands();
    for (uint32_t op : left) EXPECT_EQ(flag[op], -1);
    for (uint32_t mask = 0; mask < (1u << n); ++mask) {
      uint32_t substituted = mask;
      for (uint32_t i = 0; i < n; ++i)
        if (flag[i] >= 0) substituted = (substituted & ~(1u << i)) | (uint32_t(flag[i]) << i);
      ASSERT_EQ(f.evaluate(inside_vector(substituted, n)), g.evaluate(inside_vector(mask, n))) << trial;
    }
    // Read-once without constants: each variable left can change the value.
    for (uint32_t op : left) {
      bool changes = false;
      for (uint32_t mask = 0; mask < (1u << n) && !changes; ++mask)
        changes = g.evaluate(inside_vector(mask, n)) != g.evaluate(inside_vector(mask ^ (1u << op), n));
      EXPECT_TRUE(changes) << "variable " << op << " of trial " << trial;
    }
  }
}

// Winding numbers at p by a ray to far away through every triangle (nullopt if degenerate).
std::optional<WindingVector> brute_winding(const Soup& soup, Vec3 p) {
  std::vector<uint32_t> all(soup.triangles.size());
  for (uint32_t t = 0; t < all.size(); ++t) all[t] = t;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const Vec3 far{p.x + 64, p.y + 17.25 + attempt * 3.5, p.z - 9.125 + attempt * 1.75};
    WindingVector change;
    if (trace_segment(soup, all, TracePoint{p}, TracePoint{far}, change) != Trace::Counted) continue;
    WindingVector w;
    w.add(change, -1);
    return w;
  }
  return std::nullopt;
}

TEST(CullTree, ReferenceWindingsAndRestrictedFunctions) {
  size_t checked_leaves = 0, checked_points = 0, dead = 0;
  for (uint64_t seed = 0; seed < 60; ++seed) {
    const std::vector<TriangleMesh> solids = testing::random_configuration(seed);
    const Soup soup = make_soup(solids);
    bool closed = true;
    for (const OperandFacts& f : check_operands(soup)) closed &= f.closed;
    ASSERT_TRUE(closed);
    std::mt19937_64 rng(seed * 31 + 1);
    const F formula = random_formula(rng, uint32_t(solids.size()));
    CullOptions options;
    options.leaf_triangles = 4;
    const CullTree tree = build_cull_tree(soup, formula, options);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const CullTree::Leaf& leaf : tree.leaves) {
      if (leaf.formula.is_constant()) {
        ++dead;
      } else {
        const std::optional<WindingVector> w = brute_winding(soup, leaf.reference);
        ASSERT_TRUE(w);
        for (uint32_t op : leaf.formula.operands()) ASSERT_EQ(leaf.winding[op], (*w)[op]) << "seed " << seed;
        ++checked_leaves;
      }
      for (int s = 0; s < 6; ++s) {
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = leaf.box.lo[k] + (leaf.box.hi[k] - leaf.box.lo[k]) * unit(rng);
        const std::optional<WindingVector> w = brute_winding(soup, p);
        if (!w) continue;
        ASSERT_EQ(formula.evaluate(*w), leaf.formula.evaluate(*w)) << "seed " << seed;
        ++checked_points;
      }
    }
    // Every triangle of an operand the box depends on, overlapping the box, is kept there.
    for (uint32_t l = 0; l < tree.leaves.size(); ++l) {
      const CullTree::Leaf& leaf = tree.leaves[l];
      if (leaf.formula.is_constant()) continue;
      const std::vector<uint32_t> ops = leaf.formula.operands();
      for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
        if (std::find(ops.begin(), ops.end(), soup.triangles[t].operand) == ops.end()) continue;
        bool inside = true;  // every corner inside the box: certainly overlapping
        for (int k = 0; k < 3; ++k)
          for (int c = 0; c < 3; ++c)
            inside &= soup.corner(t, c)[k] >= leaf.box.lo[k] && soup.corner(t, c)[k] <= leaf.box.hi[k];
        if (inside) {
          EXPECT_TRUE(tree.keeps(l, t));
        }
      }
    }
  }
  EXPECT_GT(checked_leaves, 200u);
  EXPECT_GT(checked_points, 1000u);
  EXPECT_GT(dead, 20u);
}

TEST(CullTree, KeptTogetherIsSomeLeafKeepingBoth) {
  size_t together = 0, apart = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const std::vector<TriangleMesh> solids = testing::random_configuration(seed);
    const Soup soup = make_soup(solids);
    std::mt19937_64 rng(seed * 31 + 1);
    CullOptions options;
    options.leaf_triangles = 4;
    const CullTree tree = build_cull_tree(soup, random_formula(rng, uint32_t(solids.size())), options);
    const uint32_t n = uint32_t(std::min<size_t>(soup.triangles.size(), 120));
    for (uint32_t t = 0; t < n; ++t)
      for (uint32_t u = t + 1; u < n; ++u) {
        bool expected = false;
        for (uint32_t l = 0; l < tree.leaves.size() && !expected; ++l) expected = tree.keeps(l, t) && tree.keeps(l, u);
        ASSERT_EQ(tree.kept_together(t, u), expected) << "seed " << seed << " pair " << t << ", " << u;
        ASSERT_EQ(tree.kept_together(u, t), expected);
        (expected ? together : apart) += 1;
      }
  }
  EXPECT_GT(together, 1000u);
  EXPECT_GT(apart, 1000u);
}

// The same tree, node by node and leaf by leaf.
void expect_same_tree(const Soup& soup, const CullTree& a, const CullTree& b, uint64_t seed) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << "seed " << seed;
  ASSERT_EQ(a.leaves.size(), b.leaves.size()) << "seed " << seed;
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    ASSERT_EQ(a.nodes[i].axis, b.nodes[i].axis);
    ASSERT_EQ(a.nodes[i].split, b.nodes[i].split);
    ASSERT_EQ(a.nodes[i].leaf, b.nodes[i].leaf);
    ASSERT_EQ(a.nodes[i].child[0], b.nodes[i].child[0]);
  }
  for (size_t l = 0; l < a.leaves.size(); ++l) {
    ASSERT_EQ(a.leaves[l].triangles, b.leaves[l].triangles) << "seed " << seed << " leaf " << l;
    ASSERT_EQ(a.leaves[l].formula.nodes().size(), b.leaves[l].formula.nodes().size());
    ASSERT_TRUE(a.leaves[l].reference == b.leaves[l].reference);
    ASSERT_TRUE(a.leaves[l].winding == b.leaves[l].winding);
  }
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    ASSERT_EQ(a.dropped_boxes(t).size(), b.dropped_boxes(t).size()) << "seed " << seed << " triangle " << t;
    const auto ka = a.kept_leaves(t), kb = b.kept_leaves(t);
    ASSERT_TRUE(std::equal(ka.begin(), ka.end(), kb.begin(), kb.end()));
  }
}

// A tree shown to its caller at some depth and built on is the tree built at once; what its
// first levels keep together bounds what its leaves do, and a caller that says no stops it.
TEST(CullTree, APreviewChangesNothingAndBoundsTheFinishedTree) {
  size_t previews = 0, bounded = 0, narrowed = 0, declined = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const std::vector<TriangleMesh> solids = testing::random_configuration(seed);
    const Soup soup = make_soup(solids);
    std::mt19937_64 rng(seed * 31 + 1);
    const F formula = random_formula(rng, uint32_t(solids.size()));
    CullOptions options;
    options.leaf_triangles = 4;
    const CullTree whole = build_cull_tree(soup, formula, options);
    const uint32_t n = uint32_t(soup.triangles.size());
    // Plane leaves count as reduced in the preview, and the finished tree may undo a reduction.
    const bool bounds = whole.stats.plane_leaves == 0;
    bounded += bounds;
    for (uint32_t depth : {0u, 2u, 5u}) {
      options.preview_depth = depth;
      bool shown = false;
      const CullTree tree = build_cull_tree(soup, formula, options, [&](const CullPreview& preview) {
        shown = true;
        if (!bounds) return true;
        bool wider = false;
        for (uint32_t t = 0; t < std::min(n, 150u); ++t)
          for (uint32_t u = t + 1; u < std::min(n, 150u); ++u) {
            const bool p = preview.kept_together(t, u), w = whole.kept_together(t, u);
            EXPECT_TRUE(p || !w) << "seed " << seed << " depth " << depth << " pair " << t << ", " << u;
            wider |= p && !w;
          }
        narrowed += wider;
        return true;
      });
      ASSERT_TRUE(shown);
      ++previews;
      expect_same_tree(soup, whole, tree, seed);
    }
    options.preview_depth = 2;
    try {
      build_cull_tree(soup, formula, options, [](const CullPreview&) { return false; });
    } catch (const CullingFailed&) {
      ++declined;
    }
  }
  EXPECT_EQ(previews, 120u);
  EXPECT_GT(bounded, 20u);
  EXPECT_GT(narrowed, 40u);  // the finished trees part pairs that the previews keep together
  EXPECT_EQ(declined, 40u);
}

TEST(OperandChecks, ConvexAndStarShapedSolidsAreProvenClean) {
  const std::vector<TriangleMesh> solids = {testing::cube(1.0), testing::sphere({0, 0, 0}, 1.0, 12, 8),
                                            testing::reversed(testing::octahedron({3, 0, 0}, 1.0))};
  const std::vector<OperandFacts> facts = check_operands(make_soup(solids));
  for (const OperandFacts& f : facts) {
    EXPECT_TRUE(f.closed);
    EXPECT_TRUE(f.clean);
  }
}

TEST(OperandChecks, SelfIntersectingAndOpenMeshesAreNot) {
  // Two overlapping cubes as one operand: closed, but not embedded.
  TriangleMesh two = testing::cube(1.0);
  const TriangleMesh other = testing::cube(1.0, {0.5, 0.5, 0.5});
  const uint32_t base = uint32_t(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (Triangle t : other.triangles) two.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  TriangleMesh open = testing::cube(1.0);
  open.triangles.pop_back();
  const std::vector<OperandFacts> facts = check_operands(make_soup(std::vector<TriangleMesh>{two, open}));
  EXPECT_TRUE(facts[0].closed);
  EXPECT_FALSE(facts[0].clean);
  EXPECT_FALSE(facts[1].closed);
  EXPECT_FALSE(facts[1].clean);
}

}  // namespace
}  // namespace csgeval::arrangement

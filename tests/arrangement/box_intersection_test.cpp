// The broad phase against brute force: every pair of closed boxes that meet (touching faces,
// equal boxes and flat boxes included), none that do not, each once, for every tree size
// around the leaf size and for self pairs and pairs between trees (both reporting orders).
#include "engine/arrangement/box_intersection.hpp"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <random>

namespace csgeval::arrangement {
namespace {

std::vector<Box3> random_boxes(size_t n, std::mt19937& rng) {
  // Coordinates on a coarse grid so that touching and equal boxes are common.
  std::uniform_int_distribution<int> at(0, 12), size(0, 3);
  std::vector<Box3> boxes(n);
  for (Box3& b : boxes)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = at(rng);
      b.hi[k] = b.lo[k] + size(rng);
    }
  return boxes;
}

std::vector<uint32_t> ids_from(uint32_t first, size_t n) {
  std::vector<uint32_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = first + uint32_t(i);
  return ids;
}

PairList sorted(PairList p) {
  std::sort(p.begin(), p.end());
  return p;
}

TEST(BoxTree, SelfPairsAreExactlyTheMeetingPairs) {
  std::mt19937 rng(5);
  for (size_t n : {1, 2, 7, 8, 9, 16, 17, 100, 1000}) {
    std::vector<Box3> boxes = random_boxes(n, rng);
    PairList expected;
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t j = i + 1; j < n; ++j)
        if (boxes_intersect(boxes[i], boxes[j])) expected.push_back({i, j});
    EXPECT_EQ(intersecting_pairs(boxes), expected) << n << " boxes";
    if (n > 20) {
      EXPECT_FALSE(expected.empty());
    }
  }
}

TEST(BoxTree, PairsBetweenTrees) {
  std::mt19937 rng(6);
  for (auto [n, m] : std::vector<std::pair<size_t, size_t>>{{1, 1}, {3, 40}, {9, 8}, {300, 50}, {700, 900}}) {
    std::vector<Box3> a = random_boxes(n, rng), b = random_boxes(m, rng);
    std::vector<uint32_t> ia = ids_from(0, n), ib = ids_from(uint32_t(n), m);
    BoxTree ta(a, ia), tb(b, ib);
    PairList expected;
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t j = 0; j < m; ++j)
        if (boxes_intersect(a[i], b[j])) expected.push_back({ia[i], ib[j]});
    PairList got;
    ta.pairs_with(tb, got);
    EXPECT_EQ(sorted(got), expected) << n << " x " << m;
    // Ordered: (id in the traversing tree, id in the other), here the larger id first.
    PairList ordered, want;
    tb.pairs_with(ta, ordered, /*ordered=*/true);
    for (auto [i, j] : expected) want.push_back({j, i});
    EXPECT_EQ(sorted(ordered), sorted(want)) << m << " x " << n << " ordered";
  }
}

// The side-by-side self traversal (split into node pairs) finds the serial one's pairs, each
// once, at one thread and at two; small trees, a tree whose top is split, and a large sparse one.
TEST(BoxTree, ParallelSelfPairsAreTheSelfPairs) {
  std::mt19937 rng(7);
  for (size_t n : {1, 2, 9, 600, 3000}) {
    const std::vector<Box3> boxes = random_boxes(n, rng);
    const BoxTree tree(boxes, ids_from(0, n));
    PairList serial;
    tree.self_pairs(serial);
    for (size_t threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      EXPECT_EQ(sorted(tree.parallel_self_pairs()), sorted(serial)) << n << " boxes, " << threads << " threads";
    }
    if (n > 100) {
      EXPECT_GT(serial.size(), n);
    }
  }
  // 200 000 small boxes over a wide range (a traversal split many times over, few pairs each).
  std::uniform_real_distribution<double> at(0, 1000), size(0, 4);
  std::vector<Box3> boxes(200000);
  for (Box3& b : boxes)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = at(rng);
      b.hi[k] = b.lo[k] + size(rng);
    }
  const BoxTree tree(boxes, ids_from(0, boxes.size()));
  PairList serial;
  tree.self_pairs(serial);
  EXPECT_GT(serial.size(), 1000u);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  EXPECT_EQ(sorted(tree.parallel_self_pairs()), sorted(serial));
}

TEST(BoxTree, MeetsAnyIsWhetherSomeBoxMeets) {
  std::mt19937 rng(8);
  for (size_t n : {0, 1, 8, 9, 300}) {
    const std::vector<Box3> boxes = random_boxes(n, rng);
    const BoxTree tree(boxes, ids_from(0, n));
    std::vector<Box3> queries = random_boxes(200, rng);
    for (size_t i = 0; i < queries.size(); i += 4)  // a quarter beyond every box's reach in x
      queries[i].lo[0] += 14, queries[i].hi[0] += 14;
    size_t met = 0;
    for (const Box3& q : queries) {
      const bool expected = std::any_of(boxes.begin(), boxes.end(), [&](const Box3& b) { return boxes_intersect(b, q); });
      EXPECT_EQ(tree.meets_any(q), expected) << n << " boxes";
      met += expected;
    }
    if (n == 300) {
      EXPECT_GT(met, 100u);
      EXPECT_LE(met, 150u);
    }
  }
}

}  // namespace
}  // namespace csgeval::arrangement

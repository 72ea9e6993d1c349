// The broad phase against brute force: every pair of closed boxes that meet (touching faces,
// equal boxes and flat boxes included), none that do not, each once, for every tree size
// around the leaf size and for self pairs and pairs between trees (both reporting orders).
#include "engine/arrangement/box_intersection.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace csgeval::arrangement

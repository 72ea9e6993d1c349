// Ranks of flagged items found in blocks side by side, against a serial count: every block
// visited once with the number of flags set before it, across block boundaries, at one thread
// and at two.
#include "engine/mesh/block_scan.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <random>
#include <vector>

namespace csgeval {
namespace {

TEST(BlockScan, RanksAreTheFlagsSetBefore) {
  std::mt19937 rng(12);
  for (size_t n : {size_t(0), size_t(1), kScanBlock - 1, kScanBlock, kScanBlock + 1, 5 * kScanBlock + 77}) {
    std::vector<char> flags(n);
    std::bernoulli_distribution set(0.3);
    for (char& f : flags) f = set(rng);
    std::vector<size_t> expected(n);
    size_t count = 0;
    for (size_t i = 0; i < n; ++i) {
      expected[i] = count;
      count += flags[i];
    }
    for (size_t threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      EXPECT_EQ(FlagRanks(flags).total(), count);
      std::vector<size_t> rank(n, ~size_t(0));
      const size_t total = scan_flags(flags, [&](size_t begin, size_t end, size_t r) {
        for (size_t i = begin; i < end; ++i) {
          rank[i] = r;
          r += flags[i];
        }
      });
      EXPECT_EQ(total, count) << n << " flags";
      EXPECT_EQ(rank, expected) << n << " flags, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace csgeval

// The radix sort against std::stable_sort: records by key, ties in their given order, over
// several of its blocks (counted and scattered side by side), at one thread and at two; keys
// whose low, middle or high digits alone vary (the digits equal everywhere are skipped).
#include "engine/arrangement/radix_sort.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <random>

namespace csgeval::arrangement {
namespace {

using Records = std::vector<std::pair<uint64_t, uint32_t>>;

Records stable_sorted(Records r) {
  std::stable_sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return r;
}

TEST(RadixSort, SameAsAStableSort) {
  std::mt19937_64 rng(11);
  for (size_t n : {0, 1, 2, 1000, 65536, 65537, 300000}) {
    for (int shift : {0, 20, 50}) {
      Records records(n);
      std::uniform_int_distribution<uint64_t> key(0, 5000);  // many ties
      for (size_t i = 0; i < n; ++i) records[i] = {key(rng) << shift, uint32_t(i)};
      const Records expected = stable_sorted(records);
      for (size_t threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        Records sorted = records;
        radix_sort_by_key(sorted);
        EXPECT_EQ(sorted, expected) << n << " records, keys << " << shift << ", " << threads << " threads";
      }
    }
  }
}

}  // namespace
}  // namespace csgeval::arrangement

// Ranks of flagged items, found side by side: the items are cut into fixed blocks, each block's
// flags counted in parallel, the counts summed in order, then each block visited in parallel with
// the number of flagged items before it. The blocks do not depend on the thread count, so
// neither does anything built from the ranks (packed arrays, renumberings).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace csgeval {

inline constexpr size_t kScanBlock = size_t(1) << 14;

// The number of set flags.
inline size_t count_flags(std::span<const char> flags) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, flags.size(), kScanBlock), size_t(0),
      [&](const tbb::blocked_range<size_t>& r, size_t n) {
        return n + size_t(std::count_if(flags.begin() + r.begin(), flags.begin() + r.end(), [](char f) { return f != 0; }));
      },
      [](size_t a, size_t b) { return a + b; });
}

// visit(begin, end, rank) for each block [begin, end) of `flags`, rank being the number of set
// flags before `begin`; returns the number of set flags.
template <class Visit>
size_t scan_flags(std::span<const char> flags, Visit visit) {
  const size_t n = flags.size(), blocks = (n + kScanBlock - 1) / kScanBlock;
  std::vector<size_t> rank(blocks + 1, 0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    const size_t begin = b * kScanBlock, end = std::min(n, begin + kScanBlock);
    rank[b + 1] = size_t(std::count_if(flags.begin() + begin, flags.begin() + end, [](char f) { return f != 0; }));
  });
  for (size_t b = 0; b < blocks; ++b) rank[b + 1] += rank[b];
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    const size_t begin = b * kScanBlock;
    visit(begin, std::min(n, begin + kScanBlock), rank[b]);
  });
  return rank[blocks];
}

// make(i) for each set flag i, in index order (counted, then placed side by side).
template <class Make>
auto pack_flagged(std::span<const char> flags, Make make) {
  std::vector<decltype(make(size_t(0)))> out(count_flags(flags));
  scan_flags(flags, [&](size_t begin, size_t end, size_t rank) {
    for (size_t i = begin; i < end; ++i)
      if (flags[i]) out[rank++] = make(i);
  });
  return out;
}

}  // namespace csgeval

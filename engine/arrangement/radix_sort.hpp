// LSD radix sort of (64-bit key, id) records by key, stable: records given in id order come
// out ordered by (key, id), as std::sort would order the pairs, in linear time. Digits that
// are equal in every key are skipped (Morton codes of a small range share their high bits).
// Millions of records are counted and scattered side by side in fixed blocks (each block's
// digits go after the same digits of the blocks before it): a stable sort has one result, so
// the thread count changes nothing but the time.
#pragma once

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/mesh/fresh_pages.hpp"

namespace csgeval::arrangement {

inline void radix_sort_by_key(std::vector<std::pair<uint64_t, uint32_t>>& items) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  constexpr size_t kBlock = size_t(1) << 16;
  const size_t n = items.size();
  if (n < 2) return;
  const size_t blocks = (n + kBlock - 1) / kBlock;
  const auto block_begin = [&](size_t b) { return items.begin() + b * kBlock; };
  const auto block_end = [&](size_t b) { return items.begin() + std::min(n, (b + 1) * kBlock); };
  using Bits = std::pair<uint64_t, uint64_t>;  // (or, and) of the keys
  const Bits all = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, blocks, 1), Bits{0, ~0ull},
      [&](const tbb::blocked_range<size_t>& r, Bits acc) {
        for (size_t b = r.begin(); b < r.end(); ++b)
          for (auto it = block_begin(b); it != block_end(b); ++it) {
            acc.first |= it->first;
            acc.second &= it->first;
          }
        return acc;
      },
      [](Bits a, Bits b) { return Bits{a.first | b.first, a.second & b.second}; });
  const uint64_t varying = all.first ^ all.second;
  std::vector<std::pair<uint64_t, uint32_t>> buffer;
  resize_with_fresh_pages(buffer, n);
  std::vector<uint32_t> count(blocks * kBuckets);  // block b's digit d: count[b * kBuckets + d]
  for (int shift = 0; shift < 64; shift += kBits) {
    if (((varying >> shift) & (kBuckets - 1)) == 0) continue;
    const auto digit = [shift](uint64_t key) { return (key >> shift) & (kBuckets - 1); };
    tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
      uint32_t* c = count.data() + b * kBuckets;
      std::fill(c, c + kBuckets, 0u);
      for (auto it = block_begin(b); it != block_end(b); ++it) ++c[digit(it->first)];
    });
    uint32_t sum = 0;  // where each (digit, block) starts: digit-major, then block order
    for (size_t d = 0; d < kBuckets; ++d)
      for (size_t b = 0; b < blocks; ++b) {
        const uint32_t c = count[b * kBuckets + d];
        count[b * kBuckets + d] = sum;
        sum += c;
      }
    tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
      uint32_t* next = count.data() + b * kBuckets;
      for (auto it = block_begin(b); it != block_end(b); ++it) buffer[next[digit(it->first)]++] = *it;
    });
    items.swap(buffer);
  }
}

}  // namespace csgeval::arrangement

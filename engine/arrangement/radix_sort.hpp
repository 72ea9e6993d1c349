// LSD radix sort of (64-bit key, id) records by key, stable: records given in id order come
// out ordered by (key, id), as std::sort would order the pairs, in linear time. Digits that
// are equal in every key are skipped (Morton codes of a small range share their high bits).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/mesh/fresh_pages.hpp"

namespace csgeval::arrangement {

inline void radix_sort_by_key(std::vector<std::pair<uint64_t, uint32_t>>& items) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  if (items.size() < 2) return;
  uint64_t all_or = 0, all_and = ~0ull;
  for (const auto& x : items) {
    all_or |= x.first;
    all_and &= x.first;
  }
  uint64_t varying = all_or ^ all_and;
  std::vector<std::pair<uint64_t, uint32_t>> buffer;
  resize_with_fresh_pages(buffer, items.size());
  std::vector<uint32_t> count(kBuckets);
  for (int shift = 0; shift < 64; shift += kBits) {
    if (((varying >> shift) & (kBuckets - 1)) == 0) continue;
    std::fill(count.begin(), count.end(), 0u);
    for (const auto& x : items) ++count[(x.first >> shift) & (kBuckets - 1)];
    uint32_t sum = 0;
    for (uint32_t& c : count) {
      uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (const auto& x : items) buffer[count[(x.first >> shift) & (kBuckets - 1)]++] = x;
    items.swap(buffer);
  }
}

}  // namespace csgeval::arrangement

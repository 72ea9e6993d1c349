// The broad phase: every pair of closed axis-aligned boxes that intersect (touching counts),
// through an implicit balanced bounding-box tree over a spatial median ordering (Lévy 2.1.1).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace csgeval::arrangement {

struct Box3 {
  double lo[3], hi[3];
};

inline bool boxes_intersect(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

// Pairs (i, j), i < j, sorted.
std::vector<std::pair<uint32_t, uint32_t>> intersecting_pairs(std::span<const Box3> boxes);

}  // namespace csgeval::arrangement

// A soup triangle's bounding box: what the broad phases (the full co-refinement's and the
// culling tree's) sort and intersect.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

inline Box3 triangle_box(const Soup& soup, uint32_t t) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    const double x = soup.corner(t, 0)[k], y = soup.corner(t, 1)[k], z = soup.corner(t, 2)[k];
    b.lo[k] = std::min({x, y, z});
    b.hi[k] = std::max({x, y, z});
  }
  return b;
}

inline std::vector<Box3> triangle_boxes(const Soup& soup) {
  std::vector<Box3> boxes(soup.triangles.size());
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, uint32_t(boxes.size()), 4096), [&](const tbb::blocked_range<uint32_t>& r) {
    for (uint32_t t = r.begin(); t < r.end(); ++t) boxes[t] = triangle_box(soup, t);
  });
  return boxes;
}

}  // namespace csgeval::arrangement

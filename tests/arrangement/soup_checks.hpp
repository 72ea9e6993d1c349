// Exact facts about soup triangles that arrangement tests compare against.
#pragma once

#include <cstdint>

#include "engine/arrangement/soup.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::testing {

// Every corner of u lies in t's plane, exactly.
inline bool coplanar_triangles(const arrangement::Soup& soup, uint32_t t, uint32_t u) {
  for (int k = 0; k < 3; ++k)
    if (kernel::orient3d(soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2), soup.corner(u, k)) != kernel::Sign::Zero)
      return false;
  return true;
}

}  // namespace csgeval::testing

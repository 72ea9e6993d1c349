// An interval point's enclosure as a box of the broad phase (box_intersection.hpp): points
// whose boxes do not meet are distinct.
#pragma once

#include "engine/arrangement/box_intersection.hpp"
#include "kernel/exact_point.hpp"

namespace csgeval::arrangement {

inline Box3 box_of(const kernel::IntervalPoint3& p) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = p.c[k].lo;
    b.hi[k] = p.c[k].hi;
  }
  return b;
}

}  // namespace csgeval::arrangement

// Winding numbers of one component's faces at a point outside them (Zhou 5.5): count the
// signed crossings of an exact ray to infinity, choosing another direction whenever the ray
// meets an edge, a vertex, or runs in a face's plane (so no perturbation changes a result).
#pragma once

#include <vector>

#include "engine/arrangement/arrangement.hpp"

namespace csgeval::arrangement {

// A point to locate: a box around it and its exact coordinates.
struct LocatedPoint {
  kernel::IntervalPoint3 box;
  kernel::ExactPoint3 exact;
};

// The winding numbers at `origin` of the faces `faces` (none of which contains it).
WindingVector winding_at(const Arrangement& arr, const LocatedPoint& origin, const std::vector<uint32_t>& faces);

}  // namespace csgeval::arrangement

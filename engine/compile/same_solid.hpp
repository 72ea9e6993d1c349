// Leaves that are the same solid: the same points (bit for bit) and the same boundary in every
// planar region of their triangles, whatever the order of the triangles, their first corners or
// the diagonals that split their planar faces (same_solid.cpp says why that is exact). A union
// or an intersection of a solid with itself is that solid, and subtracting it twice is
// subtracting it once, so such siblings are one operand (expression.hpp): a model that places copies of a part
// at positions that coincide (a ring of squares turned by multiples of 180/k degrees, a mirror of
// a symmetric part) co-refines one copy instead of every copy against every other.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/compile/compiled.hpp"

namespace csgeval::compile {

// For each leaf, the first leaf that is the same solid with the same color (itself when there is
// none). Empty leaves, and nested results that carry a provenance per triangle, are each their
// own.
std::vector<uint32_t> same_solid_leaves(const Compiled& compiled);

}  // namespace csgeval::compile

// Identical co-refined faces (from duplicated or overlapping coplanar input) become one face
// whose winding jump sums theirs, signed by orientation (Lévy 2.2.3, Zhou 5.1). Faces whose
// jumps cancel bound nothing and are dropped.
#pragma once

#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/corefine.hpp"

namespace csgeval::arrangement {

std::vector<ArrangementFace> merge_faces(const std::vector<CorefinedFace>& faces, uint32_t vertex_count);

}  // namespace csgeval::arrangement

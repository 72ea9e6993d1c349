// Merging coplanar facets (Lévy 2.2.4): output triangles that lie in one plane and are joined
// by edges form a region; a region with interior vertices is re-triangulated from its
// boundary alone (a CDT of its boundary vertices and edges), which removes the "scars" of
// co-refinement. Boundary vertices all stay, so the result stays watertight.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/arrangement/arrangement.hpp"

namespace csgeval::extract {

// `faces[i]` is the arrangement face of triangles[i] (extract_boundary gives both).
std::vector<std::array<uint32_t, 3>> merge_coplanar(const arrangement::Arrangement& arr,
                                                    const std::vector<std::array<uint32_t, 3>>& triangles,
                                                    const std::vector<uint32_t>& faces);

}  // namespace csgeval::extract

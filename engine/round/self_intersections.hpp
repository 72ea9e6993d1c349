// Exact self-intersection test of a double-precision mesh: pairs of triangles that meet other
// than in a shared vertex or a shared edge (equal coordinates are the same vertex).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::round {

// Pairs (i, j), i < j, of triangle indices of `mesh`; degenerate triangles are ignored. With
// `moved` (one flag per vertex), only pairs where a triangle has a moved vertex are tested:
// the others are as they were in a mesh known to be free of self-intersections.
std::vector<std::pair<uint32_t, uint32_t>> find_self_intersections(const TriangleMesh& mesh,
                                                                   const std::vector<char>* moved = nullptr);

}  // namespace csgeval::round

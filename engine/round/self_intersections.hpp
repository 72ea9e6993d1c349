// Exact self-intersection test of a double-precision mesh: pairs of triangles that meet other
// than in a shared vertex or a shared edge (equal coordinates are the same vertex).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::round {

// Pairs (i, j), i < j, of triangle indices of `mesh`; degenerate triangles are ignored.
std::vector<std::pair<uint32_t, uint32_t>> find_self_intersections(const TriangleMesh& mesh);

}  // namespace csgeval::round

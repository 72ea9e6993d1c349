// An oracle for the self-intersection test, independent of the engine's triangle-triangle test:
// CGAL's exact intersection of every pair of triangles (Epeck: rational constructions), kept when
// it is more than the corners the two share (one shared corner, or their shared edge).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::round::test {

// Pairs (i < j) of non-degenerate triangles of `mesh` that meet other than in shared corners
// (corners with equal coordinates are shared, whatever their indices), sorted.
std::vector<std::pair<uint32_t, uint32_t>> rational_self_intersections(const TriangleMesh& mesh);

}  // namespace csgeval::round::test

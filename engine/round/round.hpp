// Exact solid -> double-precision mesh (Zhou 6.1). Every vertex goes to its nearest double;
// vertices that meet are merged, triangles that became flat are flipped away; when rounding
// made triangles cross, the mesh is re-resolved by an exact self-union, with the vertices of
// the crossing triangles first rounded to float, until the written mesh is closed, without
// degenerate triangles and without self-intersections.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::round {

struct RoundStats {
  size_t merged_vertices = 0;
  size_t flips = 0;
  size_t repair_passes = 0;
};

// Thrown when the heuristic cannot find a valid double mesh.
class RoundingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

TriangleMesh round_solid(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles,
                         RoundStats* stats = nullptr);

// The rounding of the exact triangles alone: nearest doubles, merged vertices, flat triangles
// flipped away. Closed, but may self-intersect.
TriangleMesh round_vertices(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles,
                            RoundStats* stats = nullptr);

}  // namespace csgeval::round

// An indexed triangle mesh in world coordinates: what geometry produces for a leaf of the
// boolean expression, what the arrangement consumes, and what the writers write.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/mesh/vec.hpp"

namespace csgeval {

using Triangle = std::array<uint32_t, 3>;  // counter-clockwise seen from outside

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;

  bool empty() const { return triangles.empty(); }
};

}  // namespace csgeval

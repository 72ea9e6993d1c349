// Small meshes for the tests: the arrangement tests' boxes, and meshes side by side in one mesh.
#pragma once

#include "engine/mesh/triangle_mesh.hpp"
#include "tests/arrangement/test_meshes.hpp"

namespace csgeval::e2e {

using testing::box;  // the box [lo, hi], outward oriented, 12 triangles

// Both meshes in one (their vertices are not merged).
inline TriangleMesh append(TriangleMesh a, const TriangleMesh& b) {
  const uint32_t base = uint32_t(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Triangle t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

}  // namespace csgeval::e2e

// The arrangement's input: every operand's triangles in one soup over one table of distinct
// vertices (exact double coordinates), each triangle labelled with its operand. Degenerate
// triangles (repeated or collinear vertices) are dropped: they bound no volume, and
// co-refinement restores the T-junctions their removal leaves (Lévy 2.1).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::arrangement {

struct SoupTriangle {
  std::array<uint32_t, 3> v;  // counter-clockwise seen from outside its operand
  uint32_t operand;
  uint32_t source;            // index of the triangle in its operand's mesh
};

struct Soup {
  std::vector<Vec3> vertices;  // distinct, sorted lexicographically
  std::vector<SoupTriangle> triangles;
  uint32_t operand_count = 0;

  Vec3 point(uint32_t v) const { return vertices[v]; }
  // Corner k of triangle t.
  Vec3 corner(uint32_t t, int k) const { return vertices[triangles[t].v[k]]; }
};

// Precondition: every coordinate is finite.
Soup make_soup(std::span<const TriangleMesh> operands);

}  // namespace csgeval::arrangement

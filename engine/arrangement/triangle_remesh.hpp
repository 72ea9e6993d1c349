// Re-triangulates one input triangle so that every intersection point and segment found in
// it becomes vertices and edges (Lévy 2.1.3): a constrained Delaunay triangulation in the
// triangle's dominant projection, with crossing constraints creating their crossing points.
#pragma once

#include <array>
#include <vector>

#include "engine/arrangement/point_key.hpp"
#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

// The line a constraint lies on, within the triangle's plane: where it meets another
// triangle's plane, or an edge line of the triangle or of a coplanar one.
struct Support {
  enum class Kind : uint8_t { Plane, Line } kind;
  uint32_t a = 0, b = 0;  // Plane: a = triangle; Line: vertices a, b
};

struct ConstraintSegment {
  PointKey from, to;
  Support support;
};

struct RemeshInput {
  uint32_t triangle = 0;
  std::vector<PointKey> points;              // may repeat; may include the corners
  std::vector<ConstraintSegment> segments;
};

struct RemeshOutput {
  std::vector<PointKey> vertices;                   // of the triangulation
  std::vector<std::array<uint32_t, 3>> triangles;   // into vertices; same orientation as the input
};

RemeshOutput remesh_triangle(const Soup& soup, const RemeshInput& input);

}  // namespace csgeval::arrangement

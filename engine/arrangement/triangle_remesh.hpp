// Re-triangulates input triangles so that every intersection point and segment found in them
// becomes vertices and edges (Lévy 2.1.3): a constrained Delaunay triangulation in the plane's
// dominant projection, with crossing constraints creating their crossing points. A group of
// coplanar triangles that overlap is triangulated once, as a whole: each resulting triangle
// carries the winding jump of the input triangles that cover it (so k overlapping triangles
// cost one triangulation, not k).
#pragma once

#include <array>
#include <vector>

#include "engine/arrangement/cull_tree.hpp"
#include "engine/arrangement/plane_classes.hpp"
#include "engine/arrangement/point_key.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"

namespace csgeval::arrangement {

// The line a constraint lies on, within the plane: where it meets another triangle's plane,
// or an edge line of a triangle of the plane.
struct Support {
  enum class Kind : uint8_t { Plane, Line } kind;
  uint32_t a = 0, b = 0;  // Plane: a = triangle; Line: vertices a, b
};

struct ConstraintSegment {
  PointKey from, to;
  Support support;
};

struct RemeshInput {
  std::vector<uint32_t> triangles;           // one triangle, or a group of overlapping coplanar ones
  std::vector<PointKey> points;              // may repeat; may include corners
  std::vector<ConstraintSegment> segments;
  // Culling: only triangles in the leaves that keep an input triangle covering them are made,
  // and a group's member edges (with their vertices) come as segments, over the members' kept
  // regions only.
  const CullTree* culling = nullptr;
  bool group_edges_given = false;
  // Member edges that are not constraints (vertex pairs, smaller first, sorted): each is shared
  // by exactly two members of one operand, on opposite sides of it, and by no other triangle, so
  // the operand's face continues across it and the same jump lies on both sides. A face's
  // triangulation then costs its outline, not its diagonals (which crossed every other face's
  // edges in a coplanar stack). Of the two members, the first in `triangles` covers the edge.
  std::vector<std::pair<uint32_t, uint32_t>> open_edges;
};

struct RemeshOutput {
  std::vector<PointKey> vertices;                   // of the triangulation
  std::vector<std::array<uint32_t, 3>> triangles;   // into vertices; oriented like `parent`
  std::vector<WindingVector> jumps;                 // per triangle: w(back) - w(front)
  uint32_t parent = 0;                              // the input triangle whose plane they lie in
};

// The points' and crossings' keys are renamed after `classes` (the same points).
RemeshOutput remesh(const Soup& soup, const RemeshInput& input, const PlaneClasses& classes = {});

// Every input re-triangulated, side by side, each output in its input's slot; keys renamed
// after the classes of the triangles the inputs name.
std::vector<RemeshOutput> remesh_all(const Soup& soup, const std::vector<RemeshInput>& inputs);

}  // namespace csgeval::arrangement

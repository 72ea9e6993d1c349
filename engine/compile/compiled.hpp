// What engine/compile produces from a .csg tree: the leaf meshes of the boolean expression, in
// world coordinates, each with its provenance, and the expression over them (DESIGN.md, compile).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/compile/expression.hpp"
#include "engine/geometry/geometry.hpp"
#include "engine/mesh/triangle_mesh.hpp"
#include "parser/ast.hpp"

namespace csgeval::compile {

using Rgba = std::array<float, 4>;

// Where a leaf comes from: the node that made its geometry and the color() it is under.
struct Provenance {
  std::string node;                 // "cube", "polyhedron", "hull", ... (a barrier node)
  parser::SourceLocation location;  // of that node in the .csg file
  std::optional<Rgba> color;        // the innermost color() above it (what OpenSCAD shows)
};

struct Compiled {
  geometry::Dimension dimension = geometry::Dimension::kNone;  // kNone: nothing to render
  // The leaves: meshes in world coordinates, counter-clockwise seen from outside, and where each
  // comes from (parallel arrays, so that the meshes go to the engine as one span).
  std::vector<TriangleMesh> meshes;
  std::vector<Provenance> provenance;
  // For a leaf that is a nested boolean's result: the provenance of each of its triangles (empty
  // for the other leaves).
  std::vector<std::vector<Provenance>> triangle_provenance;
  Expression expression;  // over leaf indices
  // False when the result is one mesh that no boolean touches: OpenSCAD exports it as it is
  // (not snapped, not through CGAL). csgeval still evaluates it (a self-union of the unsnapped
  // mesh) so that the output is a valid solid.
  bool through_cgal = true;
  geometry::Polygon2d polygon;  // the result when dimension == k2
};

}  // namespace csgeval::compile

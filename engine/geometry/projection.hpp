// projection(cut = false | true).
#pragma once

#include "engine/geometry/context.hpp"
#include "engine/geometry/polyset.hpp"

namespace csgeval::geometry {

// The section of a closed mesh with the plane z = 0 (OpenSCAD: Nef intersection with the plane,
// exact, vertices converted to double by truncation). Points of the plane count as just above it;
// when nothing lies above, as just below (a solid whose top face is at z = 0). Vertices where the
// section boundary runs straight (triangulation diagonals) are dropped exactly, as a Nef has none.
Polygon2d section_at_z0(const TriangleMesh& mesh);

Polygon2d projection_node(const parser::Node& node, const Context& ctx);

}  // namespace csgeval::geometry

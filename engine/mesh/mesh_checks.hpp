// Exact structural checks of a triangle mesh, the parts of "a valid solid" (which
// engine/round/valid_solid.hpp defines, with the self-intersection test), and the topology
// figures results are compared by.
#pragma once

#include <cstddef>
#include <span>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval {

// The triangles with three distinct vertex indices (a file may keep collapsed ones).
TriangleMesh without_collapsed_triangles(const TriangleMesh& mesh);
// Every edge is used as often in one direction as in the other (vertices compared by index).
bool is_closed(const TriangleMesh& mesh);
bool edges_cancel(std::span<const Triangle> triangles);
// Triangles with repeated vertex indices or exactly collinear corners.
size_t count_degenerate_triangles(const TriangleMesh& mesh);
// Connected components through shared vertices (equal coordinates count as shared).
size_t count_components(const TriangleMesh& mesh);
// V - E + F after merging vertices with equal coordinates.
long euler_characteristic(const TriangleMesh& mesh);
// Signed volume and area in double precision.
double signed_volume(const TriangleMesh& mesh);
double surface_area(const TriangleMesh& mesh);

}  // namespace csgeval

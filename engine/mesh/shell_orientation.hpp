// A closed mesh without self-intersections is a valid solid only if its shells nest correctly
// (the winding number is 0 or 1 everywhere). A shell nested in the solid with the solid's own
// orientation (winding 2 inside it) passes the closedness and self-intersection tests but is not
// the boundary of a solid.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval {

// The shells (triangles connected through edges) that do not nest as a solid's boundary must:
// at a point of the shell (its largest triangle's centroid) the other shells' winding number is
// 0 when the shell bounds a positive volume (a separate solid) and 1 when it bounds a negative
// one (a cavity). Exact predicates; the winding number from the signed crossings of a segment to
// far away (a degenerate crossing picks another direction; a point on another shell is skipped).
size_t misoriented_shells(const TriangleMesh& mesh);

// The shell of every triangle (triangles connected through edges, vertices compared by index): a
// representative triangle index per triangle (the shell's smallest).
std::vector<size_t> triangle_shells(const TriangleMesh& mesh);

}  // namespace csgeval

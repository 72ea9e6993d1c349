// What "a valid solid" means, for csgeval's output and for any mesh it checks (the file a writer
// rounds to its precision, meshdiff's figures): every edge cancels (closed), no degenerate
// triangle, no two triangles crossing, and the shells nest as a solid's boundary (winding number
// 0 or 1 everywhere). docs/ARCHITECTURE.md, "Valid solid". All tests are exact.
#pragma once

#include <cstddef>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::round {

struct Validity {
  bool closed = false;             // on the triangles with three distinct vertices
  size_t degenerate_triangles = 0;  // repeated vertex indices or exactly collinear corners
  size_t self_intersections = 0;    // pairs of triangles (0 when not tested)
  size_t misoriented_shells = 0;    // engine/mesh/shell_orientation.hpp (tested when closed and not crossing)
  bool valid() const { return closed && degenerate_triangles == 0 && self_intersections == 0 && misoriented_shells == 0; }
};

// Triangles whose vertex indices repeat (a file may keep collapsed ones) count as degenerate and
// take no part in the other tests. Without `test_crossings` neither self-intersections nor shell
// nesting are tested (both 0).
Validity check_validity(const TriangleMesh& mesh, bool test_crossings = true);

}  // namespace csgeval::round

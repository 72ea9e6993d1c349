// The exact oracle: CGAL's Nef_polyhedron_3 over Gmpq (as OpenSCAD's CGAL backend), with the
// exact volume of its result. Kept in one translation unit: CGAL Nef headers are heavy.
#pragma once

#include <gmpxx.h>

#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::testing {

enum class NefOperation { Union, Intersection, Difference };  // Difference: first minus the rest

// Each solid must be a closed, non-self-intersecting, outward-oriented mesh.
mpq_class nef_volume(const std::vector<TriangleMesh>& solids, NefOperation op);

}  // namespace csgeval::testing

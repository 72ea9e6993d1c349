// A PolySet's mesh as a leaf of the boolean expression.
#pragma once

#include <optional>

#include "engine/compile/compiled.hpp"
#include "engine/geometry/context.hpp"

namespace csgeval::compile {

// The operand OpenSCAD's CGAL path sees for `ps` where it enters a boolean
// (geometry::to_boolean_operand: snapped, tessellated or convex-hulled). A boolean result
// (ps.from_boolean: a Nef polyhedron in OpenSCAD) is taken as it is. Where CGAL 2021 refuses the
// operand and OpenSCAD silently drops it ("The given mesh is not closed!", a non-manifold vertex,
// faces the polyhedron builder leaves out), csgeval keeps the snapped mesh with all its faces when
// that is closed in the PWN sense (every edge cancels), with a warning; otherwise the operand is
// dropped as OpenSCAD does, with a warning naming the node. nullopt = no volume (empty/dropped).
std::optional<TriangleMesh> operand_mesh(const geometry::PolySet& ps, const Provenance& from,
                                         const geometry::Context& ctx);

// Every polygon of `ps` triangulated, vertices as they are, indexed by position (the mesh
// OpenSCAD exports for a top level that is not a boolean).
TriangleMesh triangulate_polyset(const geometry::PolySet& ps);

}  // namespace csgeval::compile

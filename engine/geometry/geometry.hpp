// csgeval::geometry — OpenSCAD 2021.01-faithful meshing of every node of the .csg format.
//
// The tree walker (engine/compile) turns 3D set operations (group, union, difference,
// intersection, multmatrix, color, render over 3D children) into one boolean expression; every
// other node's geometry comes from here:
//   * evaluate_polyset(): a 3D leaf or barrier node (cube, sphere, cylinder, polyhedron,
//     import of STL/OFF/AMF/3MF, surface, linear_extrude, rotate_extrude, hull, minkowski,
//     resize) -> PolySet in the node's local coordinates, polygons as OpenSCAD builds them.
//   * evaluate_2d(): any 2D subtree -> Polygon2d (Clipper-sanitized as OpenSCAD's).
//   * transform(): a multmatrix on a PolySet with OpenSCAD's (Eigen's) arithmetic.
//   * to_boolean_operand(): the snapped, tessellated (or convex-hulled) TriangleMesh that
//     OpenSCAD 2021's CGAL path would see; the boolean engine consumes it.
// Errors are csgeval::Error "file:line:col: node(): message"; warnings go to Context::warnings.
#pragma once

#include "engine/geometry/context.hpp"
#include "engine/geometry/operations.hpp"
#include "engine/geometry/polyset.hpp"
#include "engine/geometry/primitives.hpp"

namespace csgeval::geometry {

enum class Dimension : uint8_t { kNone = 0, k2 = 2, k3 = 3 };

// The dimension of a subtree without evaluating it: leaves by name (import by file extension),
// operations by their first child that has one. kNone for empty groups and unknown names.
Dimension dimension_of(const parser::Node& node);

// True for the nodes whose 3D result is geometry made here (not a set operation of the engine).
bool is_geometry_node(const parser::Node& node);

// The PolySet of a 3D geometry node (is_geometry_node), in its local coordinates. Throws Error
// for nodes it cannot mesh (naming node and argument). For a set-operation node (group,
// multmatrix, ...) it returns OpenSCAD's result when that is still a PolySet (one non-empty
// child, transformed); when the result is a boolean it calls Context::evaluate_3d and returns
// the mesh as a PolySet with from_boolean = true.
PolySet evaluate_polyset(const parser::Node& node, const Context& ctx);

// The Polygon2d of a 2D subtree (square, circle, polygon, import of DXF/SVG, offset, projection,
// hull, minkowski, resize, text, group/union/difference/intersection/multmatrix/color/render).
// text() lays out glyphs with fontconfig, HarfBuzz and FreeType as OpenSCAD 2021.01 (text.hpp).
Polygon2d evaluate_2d(const parser::Node& node, const Context& ctx);

// The multmatrix() argument `m` as a 4x4 matrix (rows of 4 numbers; missing rows/columns from
// the identity, as OpenSCAD). Throws Error on a malformed matrix.
Matrix4 multmatrix_of(const parser::Node& node, const Context& ctx);

// A TriangleMesh as a PolySet of triangles (for boolean results coming back from the engine).
PolySet polyset_from_mesh(const TriangleMesh& mesh);

}  // namespace csgeval::geometry

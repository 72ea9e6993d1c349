// Ast -> Compiled: the tree walk of DESIGN.md (compile), following OpenSCAD 2021.01's
// GeometryEvaluator node by node so that every leaf is the mesh OpenSCAD's CGAL path sees:
//  * group / union / color / render / multmatrix: the union of the 3D children that are not
//    empty; one such child passes through unchanged (it is no boolean in OpenSCAD, so a mesh
//    stays a PolySet: later transforms act on its vertices in doubles, and it is snapped only
//    where it finally enters a boolean);
//  * difference: the first child minus the others; intersection: all children; with two or more
//    children (empty ones count, as in applyOperator3D) the node is a boolean;
//  * multmatrix on a PolySet: geometry::transform (OpenSCAD's own arithmetic, innermost first);
//    on a boolean result: OpenSCAD transforms its exact Nef polyhedron. Translations and signed
//    axis permutations are composed into the leaves exactly (exact_transform.hpp); under any
//    other matrix the boolean is first evaluated on its own (BooleanEvaluator), in its frame
//    where its operands' faces meet exactly, and its result becomes one leaf;
//  * `%` and `*` children drop out, `!` selects the root, `#` renders normally;
//  * 2D subtrees in a 3D operation are ignored with OpenSCAD's warning;
//  * every other 3D node (primitives, imports, extrusions, hull, minkowski, resize) is a barrier:
//    geometry::evaluate_polyset makes its mesh, and the engine evaluates the 3D booleans below it
//    through Context::evaluate_3d.
// Unknown node names are errors ("unsupported node"), with their location.
#pragma once

#include <functional>

#include "engine/compile/compiled.hpp"
#include "engine/geometry/context.hpp"
#include "parser/ast.hpp"

namespace csgeval::compile {

// The boolean engine for a nested boolean (evaluate_model's), with the list its messages go to.
// Without one, every boolean is composed into the single expression (transforms composed exactly
// into its leaves). It may be called from several threads at once (nested_jobs.hpp).
using BooleanEvaluator = std::function<TriangleMesh(const Compiled&, Warnings&)>;

// What a nested boolean's result remembers of where its faces come from: only that it is the
// result of its multmatrix() (kLeaf), or, for colors and sources, each of its triangles' leaf
// node and color (kTriangles: an AABB search per face of every nested result).
enum class FaceProvenance { kLeaf, kTriangles };

// The whole file: the first `!` node (pre-order, outside `*` subtrees) if there is one, else the
// implicit union of the top-level statements. A 2D top level is evaluated to `polygon`.
Compiled compile(const parser::Ast& ast, const geometry::Context& ctx, const BooleanEvaluator& nest = {},
                 FaceProvenance provenance = FaceProvenance::kTriangles);

// One 3D subtree (the seam Context::evaluate_3d needs), in its parent's coordinates.
Compiled compile_subtree(const parser::Node& node, const geometry::Context& ctx, const BooleanEvaluator& nest = {},
                         FaceProvenance provenance = FaceProvenance::kTriangles);

// The node `!` selects, or nullptr.
const parser::Node* find_root_modifier(const std::vector<parser::Node>& roots);

}  // namespace csgeval::compile

// The self-union repair: a closed mesh evaluated again as the union of itself, through the whole
// engine (one arrangement, extraction by the inside rule, rounding). Where rounding to doubles
// left a sliver shell nested inside the solid with the solid's orientation (winding 2 there), or
// rounding to a file's float precision made triangles cross, the result is the solid the mesh
// bounds, valid again. docs/ARCHITECTURE.md, "Valid solid".
#pragma once

#include "engine/evaluate.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::round {

// Throws what evaluate_boolean throws.
TriangleMesh self_union(TriangleMesh mesh, const EvaluateOptions& options = {}, EvaluateStats* stats = nullptr);

}  // namespace csgeval::round

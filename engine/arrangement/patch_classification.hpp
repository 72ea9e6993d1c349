// The sides of a culled arrangement's patches, classified one point each (in place of cells:
// culled surfaces are open, so cells bounded by them do not exist). The function's value on a
// side of a patch is constant: no kept surface crosses it, and a culled surface crossing it
// does so where the function does not depend on that surface's operand. One interior point q
// of one face is located in a leaf of the culling tree; the winding numbers of the operands
// the leaf's function depends on are traced from the leaf's reference point to q through the
// leaf's kept triangles (all of those operands' triangles there), exactly; the face's jump
// gives the other side.
#pragma once

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/cull_tree.hpp"

namespace csgeval::arrangement {

// Sets every patch's front_inside and back_inside. Throws CullingFailed when no point of a
// patch can be traced (never seen; the caller then builds the arrangement without culling).
void classify_patches(Arrangement& arr, const CullTree& tree);

}  // namespace csgeval::arrangement

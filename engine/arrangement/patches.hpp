// Patches (Zhou 5.2): maximal sets of faces joined across manifold edges (exactly two faces),
// consistently oriented. Every face of a patch has the same winding jump, and a patch touches
// other patches only along non-manifold edges.
#pragma once

#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/edge_fans.hpp"

namespace csgeval::arrangement {

// Sets faces[f].patch and faces[f].flipped. `open`: the faces of a culled arrangement, whose
// surfaces may end in an edge; two faces there join only when their jumps cancel.
std::vector<Patch> build_patches(std::vector<ArrangementFace>& faces, const EdgeFans& fans, bool open = false);

}  // namespace csgeval::arrangement

// Co-refinement of what survives culling (cull_tree.hpp): each triangle is re-triangulated only
// over the leaves that keep it. Within them it is cut by every kept partner, as in the full
// co-refinement, but each intersection segment only where both triangles are kept; where a
// triangle's kept region ends inside it, the box face there cuts it (a constraint on a wall
// plane), and the parts beyond are dropped. Segment pieces from neighbouring leaves join into
// one where both triangles are kept in every leaf around the joint, so a kept face is not cut
// by a box face it crosses within the kept region.
//
// Faces of two kept triangles meet only in shared vertices and edges: within a leaf they are
// co-refined as usual; at a box face both pieces of an intersection segment end on the same
// constructed point, and a triangle's kept region ends there in both of them or in neither.
// A segment lying in a wall plane would break this; it is reported (CullingFailed) and the
// caller co-refines without culling.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "engine/arrangement/corefine.hpp"
#include "engine/arrangement/cull_tree.hpp"

namespace csgeval::arrangement {

struct CulledCorefineStats {
  size_t leaf_pairs = 0;  // (pair, leaf) incidences
  size_t wall_segments = 0;
};

// `soup` gains the wall planes (triangles after the input ones); `tree` was built on it. Once
// the candidate pairs are known, `worth_it(their count)` may decline: nullopt.
std::optional<Corefinement> corefine_culled(Soup& soup, const CullTree& tree, const std::vector<bool>& clean_operands,
                                            const std::function<bool(size_t)>& worth_it,
                                            CulledCorefineStats* stats = nullptr);

}  // namespace csgeval::arrangement

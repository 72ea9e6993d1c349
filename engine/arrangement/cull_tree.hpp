// Output-sensitive culling before co-refinement (after Trettner et al., EMBER, 4.1-4.5): an
// adaptive kd-tree of closed boxes over the soup. In a box, an operand whose triangles do not
// enter it has a constant winding number there; substituting the constant inside flags into
// the boolean formula and folding leaves the operands the function depends on in the box. A box
// where the formula becomes constant holds nothing of the result; elsewhere only the triangles
// of the operands it still depends on are kept (the others cannot be on the result's boundary
// there). Every box carries a reference point with the exact winding numbers of those operands,
// traced from its parent's reference point through the triangles of the parent (which hold every
// triangle the segment can meet), so no classification depends on geometry that was dropped.
// Coplanar stacks -- many operands' faces in one axis plane -- are decided by their plane where
// it crosses a box (cull_plane.hpp): the box keeps one operand's faces there, or nothing.
//
// Split planes lie at coordinates no soup vertex has: no triangle lies in a box's face, and no
// vertex on one.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"
#include "kernel/exact_point.hpp"

namespace csgeval::arrangement {

struct CullOptions {
  // Culling pays when it leaves fewer candidate pairs than this share of the full arrangement's
  // (its boxes, cuts and classification cost more per pair). Measured one thread each, culled
  // against full arrangement time: gear (0.11 of the pairs) 4.4x faster, pirateship (0.12) 2.6x;
  // motorcycle (0.51) 1.5x slower, fibo_bunny_union_lowres (0.48) 1.5x, fibo_sphere_100 (0.46)
  // 2.5x slower and 1.4x the memory.
  double gain = 0.3;
  uint32_t leaf_triangles = 24;  // a box with at most this many kept triangles is not split
  uint32_t max_depth = 48;
  static CullOptions from_environment();  // (experiments) CSGEVAL_CULL_LEAF, _BUDGET, _WORK, _GAIN
  uint32_t nodes_per_triangle = 512;  // the tree's size limit
  uint32_t work_per_triangle = 100;   // (box, triangle) visits before culling is given up
  size_t work_bonus = 0;              // and this many more (the full arrangement's candidate pairs)
  uint32_t preview_depth = 12;        // where build_cull_tree shows its caller a CullPreview
};

// Thrown when no reference point can be found for a box (the caller builds the arrangement
// without culling).
class CullingFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CullStats {
  size_t nodes = 0, leaves = 0, dead_leaves = 0;  // dead: the function is constant there
  size_t kept_incidences = 0;                      // (leaf, kept triangle) pairs
  size_t dropped_triangles = 0;                    // kept in no leaf at all
  size_t plane_leaves = 0;                         // whose function a plane decides (cull_plane.hpp)
};

// Whether two ascending lists share an element.
inline bool sorted_lists_meet(std::span<const uint32_t> a, std::span<const uint32_t> b) {
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] == b[j]) return true;
    if (a[i] < b[j]) ++i;
    else ++j;
  }
  return false;
}

// The tree's first levels (down to CullOptions::preview_depth) before the rest is built, for the
// caller to give culling up early. A box's refinement only narrows what it keeps, so the pairs
// kept together here bound the finished tree's from above -- but for plane leaves
// (cull_plane.hpp), counted as reduced, whose reduction the finished tree may undo.
class CullPreview {
 public:
  bool kept_together(uint32_t t, uint32_t u) const {
    return sorted_lists_meet({kept_.data() + kept_start_[t], kept_start_[t + 1] - kept_start_[t]},
                             {kept_.data() + kept_start_[u], kept_start_[u + 1] - kept_start_[u]});
  }

 private:
  friend class CullPreviewMaker;
  std::vector<uint32_t> kept_start_, kept_;  // per triangle, the boxes keeping it (ascending)
};

// Whether to go on building the tree, given its preview.
using CullPreviewCheck = std::function<bool(const CullPreview&)>;

class CullTree {
 public:
  static constexpr uint32_t kNone = UINT32_MAX;
  struct Node {
    Box3 box;
    int axis = -1;  // -1: a leaf
    double split = 0;
    uint32_t child[2] = {kNone, kNone};
    uint32_t leaf = kNone;
  };
  struct Leaf {
    Box3 box;
    std::vector<uint32_t> triangles;  // kept here, ascending
    BooleanFormula formula;           // the function restricted to the box
    Vec3 reference{};                 // inside the box, on none of its kept triangles
    WindingVector winding;            // there, for the formula's operands
  };

  std::vector<Node> nodes;  // nodes[0] is the root
  std::vector<Leaf> leaves;
  CullStats stats;

  // The leaves that keep soup triangle t (ascending) and the boxes where it was dropped.
  std::span<const uint32_t> kept_leaves(uint32_t t) const {
    return {kept_.data() + kept_start_[t], kept_start_[t + 1] - kept_start_[t]};
  }
  std::span<const Box3> dropped_boxes(uint32_t t) const {
    return {dropped_.data() + dropped_start_[t], dropped_start_[t + 1] - dropped_start_[t]};
  }
  bool keeps(uint32_t leaf, uint32_t t) const;
  // Some leaf keeps both t and u: only then can their pair survive culling.
  bool kept_together(uint32_t t, uint32_t u) const { return sorted_lists_meet(kept_leaves(t), kept_leaves(u)); }
  // The leaf holding a point (on a split plane: the lower side), given its box and, for when
  // the box cannot decide, its exact coordinates.
  uint32_t locate(const kernel::IntervalPoint3& box, const kernel::ExactPoint3* exact) const;
  // The same, computing the exact coordinates only when the box cannot decide.
  uint32_t locate(const kernel::IntervalPoint3& box, const std::function<const kernel::ExactPoint3&()>& exact) const;
  // Every leaf whose closed box contains the point.
  void leaves_containing(const kernel::IntervalPoint3& box, const kernel::ExactPoint3& exact,
                         std::vector<uint32_t>& out) const;

 private:
  friend CullTree build_cull_tree(const Soup&, const BooleanFormula&, const CullOptions&, const CullPreviewCheck&);
  std::vector<uint32_t> kept_start_, kept_;
  std::vector<uint32_t> dropped_start_;
  std::vector<Box3> dropped_;
};

// Precondition: every operand of the soup is closed (operand_checks.hpp). With `go_on`, the
// tree's first levels are shown to it, and when it says no, CullingFailed is thrown; the tree
// built on is the same as without it.
CullTree build_cull_tree(const Soup& soup, const BooleanFormula& formula, const CullOptions& options = {},
                         const CullPreviewCheck& go_on = {});

// The attempt-th point of a low-discrepancy sequence (the plastic number's R3 sequence) strictly
// inside `b`, off its middle planes; nullopt where doubles cannot place it strictly inside. The
// tree's reference points and the patches' classification points both come from it.
std::optional<Vec3> point_in_box(const Box3& b, int attempt);

}  // namespace csgeval::arrangement

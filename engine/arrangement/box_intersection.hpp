// The broad phase: pairs of closed axis-aligned boxes that intersect (touching counts), through
// implicit balanced bounding-box trees over a spatial ordering (Lévy 2.1.1).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace csgeval::arrangement {

struct Box3 {
  double lo[3], hi[3];
};

inline bool boxes_intersect(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

// Whether box `inner` lies within box `outer` (closed).
inline bool box_contains(const Box3& outer, const Box3& inner) {
  for (int k = 0; k < 3; ++k)
    if (inner.lo[k] < outer.lo[k] || inner.hi[k] > outer.hi[k]) return false;
  return true;
}

// The smallest box holding both.
inline Box3 box_union(const Box3& a, const Box3& b) {
  Box3 r;
  for (int k = 0; k < 3; ++k) {
    r.lo[k] = std::min(a.lo[k], b.lo[k]);
    r.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return r;
}

using PairList = std::vector<std::pair<uint32_t, uint32_t>>;

// A bounding-box tree over some boxes; pairs are reported with the ids given for the boxes.
class BoxTree {
 public:
  BoxTree(std::span<const Box3> boxes, std::span<const uint32_t> ids);
  bool empty() const { return order_.empty(); }
  const Box3& bounds() const { return nodes_[1]; }
  // Every intersecting pair of this tree's boxes, as (smaller id, larger id).
  void self_pairs(PairList& out) const;
  // The same pairs, found side by side (the traversal's top split into node pairs), in no set
  // order.
  PairList parallel_self_pairs() const;
  // Every intersecting pair (box of this tree, box of `other`), as (smaller id, larger id),
  // or with `ordered` as (id in this tree, id in `other`).
  void pairs_with(const BoxTree& other, PairList& out, bool ordered = false) const;
  // The same pairs, found side by side (this tree's top split into subtrees), in no set order.
  PairList parallel_pairs_with(const BoxTree& other, bool ordered = false) const;
  // Whether any of this tree's boxes meets `box`.
  bool meets_any(const Box3& box) const { return !empty() && meets_any(box, 1, 0, boxes_.size()); }
  // Appends the ids of this tree's boxes that meet `box`, in the tree's order.
  void ids_meeting(const Box3& box, std::vector<uint32_t>& out) const;

 private:
  static constexpr size_t kLeaf = 8;  // slots per leaf: fewer nodes, brute force inside
  static constexpr size_t kSplitSlots = size_t(1) << 14;  // building: work split in ranges of this many
  static bool is_leaf(size_t b, size_t e) { return e - b <= kLeaf; }
  void build(size_t n, size_t b, size_t e);
  void ids_meeting(const Box3& box, size_t n, size_t b, size_t e, std::vector<uint32_t>& out) const;
  bool meets_any(const Box3& box, size_t n, size_t b, size_t e) const;
  void traverse_self(size_t n1, size_t b1, size_t e1, size_t n2, size_t b2, size_t e2, PairList& out) const;
  void traverse_other(const BoxTree& o, size_t n1, size_t b1, size_t e1, size_t n2, size_t b2, size_t e2,
                      PairList& out, bool ordered) const;
  std::vector<Box3> boxes_;     // by leaf slot
  std::vector<uint32_t> order_;  // leaf slot -> id
  std::vector<Box3> nodes_;     // node n covers slots [b, e); children 2n, 2n+1
};

// Pairs (i, j), i < j, sorted, of intersecting boxes.
PairList intersecting_pairs(std::span<const Box3> boxes);

}  // namespace csgeval::arrangement

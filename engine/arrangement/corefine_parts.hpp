// The steps of co-refinement that the full and the culled co-refinement share (Lévy 2.1):
// the exact intersections of candidate pairs, the plan of re-triangulations (coplanar
// overlapping triangles grouped, each intersection's points and segments added to the
// triangles it cuts), and the assembly of their results over one table of distinct vertices.
#pragma once

#include <functional>
#include <set>
#include <vector>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/corefine.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "engine/arrangement/triangle_remesh.hpp"
#include "engine/mesh/union_find.hpp"

namespace csgeval::arrangement::detail {

// The exact intersection of every pair, in parallel.
std::vector<TriangleIntersection> intersect_pairs(const Soup& soup, const PairList& pairs);

// The construction of an intersection point of triangles t and u.
PointKey key_of(const Soup& soup, uint32_t t, uint32_t u, const IntersectionPoint& ip, bool coplanar);

// The vertices of edge simplex e of t.
std::array<uint32_t, 2> edge_vertices(const SoupTriangle& t, uint8_t e);

// Which triangles are re-triangulated, and with what.
class RemeshPlan {
 public:
  // Groups the triangles of the coplanar pairs that overlap (more than in shared corners), and
  // with `identical`, copies of one triangle too (the full arrangement merges their equal
  // faces; culled, a copy may be cut where the other is not).
  // With `open_edges`, the groups' open edges are found (RemeshInput::open_edges); culled
  // co-refinement has none (a member's edges are constraints only over the regions kept).
  RemeshPlan(const Soup& soup, uint32_t triangle_count, const PairList& pairs,
             const std::vector<TriangleIntersection>& hits, bool identical = false, bool open_edges = true);

  int slot(uint32_t t) const { return slot_[t]; }
  const std::vector<int>& slots() const { return slot_; }
  bool same_group(uint32_t t, uint32_t u) const { return slot_[t] >= 0 && slot_[t] == slot_[u]; }
  // The input re-triangulating t (its group's, created on first use).
  RemeshInput& input_for(uint32_t t);
  // A non-coplanar partner meets group member `self` along one of its own edges that lies in
  // the group's plane and is an edge of the group: the group's triangulation has that whole
  // edge as a constraint already, with every crossing on it.
  bool along_group_edge(uint32_t self, uint32_t other, const TriangleIntersection& r) const;
  // What the intersection `r` of (t, u), with point keys `keys`, puts into each of t and u
  // (unless along a group edge), found without changing the plan (side by side for many pairs),
  // then added to their inputs; add returns false when it adds nothing.
  struct Contribution {
    RemeshInput t, u;  // (points and segments only)
  };
  void contribution(uint32_t t, uint32_t u, const TriangleIntersection& r, const std::vector<PointKey>& keys,
                    Contribution& out) const;
  bool add(uint32_t t, uint32_t u, const Contribution& c);
  // Both at once.
  bool add_pair(uint32_t t, uint32_t u, const TriangleIntersection& r, const std::vector<PointKey>& keys);
  std::vector<RemeshInput>& inputs() { return inputs_; }
  const std::vector<RemeshInput>& inputs() const { return inputs_; }

 private:
  // Each group's open edges (RemeshInput::open_edges).
  void find_open_edges();
  // Whether `simplex` of triangle `self` is an open edge of its group.
  bool on_open_edge(uint32_t self, uint8_t simplex) const;
  // The points of `r` on open edges of `self` (`mine`: a point's simplex in self), into `in`.
  template <class Mine>
  void add_open_edge_points(uint32_t self, const TriangleIntersection& r, const std::vector<PointKey>& keys, Mine mine,
                            RemeshInput& in) const;

  const Soup& soup_;
  UnionFind groups_;
  std::vector<int> slot_, group_slot_;
  std::vector<RemeshInput> inputs_;
  size_t group_count_ = 0;                                   // the first inputs are the groups'
  std::vector<std::set<std::pair<uint32_t, uint32_t>>> group_edges_;  // by slot, for groups
  Contribution scratch_;
};

// The corefinement from re-triangulated inputs: one global table of distinct points in
// lexicographic order, and the faces. Triangles without an input (slot < 0) among the first
// `triangle_count` are kept whole when `whole(t)`.
Corefinement assemble(const Soup& soup, uint32_t triangle_count, const RemeshPlan& plan,
                      const std::vector<RemeshOutput>& outputs, const std::function<bool(uint32_t)>& whole);

}  // namespace csgeval::arrangement::detail

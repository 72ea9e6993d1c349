// Culling by whole triangles, before co-refinement: a triangle whose neighbourhood the boolean
// function does not depend on is dropped, with every candidate pair it is in.
//
// A triangle t of operand A meets operand B's surface only where t has a candidate pair with a
// triangle of B (the broad phase keeps every pair that meets in more than corners they share,
// pair_filter.hpp). Where it has none, t (but for shared corners) lies wholly inside or wholly
// outside B, and so do the triangles joined to it across edges that meet no triangle of B either:
// their B winding number is one number: 0 when the triangle or its group reaches out of B's box,
// else found once per group by tracing a segment from outside B's box through B's triangles
// (segment_trace.hpp). In a small neighbourhood of t the winding numbers of the
// operands t does not meet are then constant; substituted into the boolean formula, they may
// leave it constant whatever the others (A and the operands t meets) are: then nothing near t is
// on the result's boundary and t is dropped.
//
// A kept triangle is cut only by kept partners. Across the curve where a dropped triangle u
// crosses it, the function's value is the constant of u's neighbourhood on both sides, so every
// face of the culled co-refinement has one value on each side. Faces are classified one point
// each (classify_culled_patches): the winding numbers of the operands their triangle does not
// meet are the groups', the others are traced through the operands' full triangle sets, so no
// classification depends on what was dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/boolean_formula.hpp"
#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"

namespace csgeval::arrangement {

struct TriangleCull {
  std::vector<char> dead;  // by soup triangle: dropped
  // By soup triangle (CSR): the other operands whose surfaces it may meet (ascending), and the
  // winding numbers, where not zero, of the operands it does not meet.
  std::vector<uint32_t> meets_start, meets;
  std::vector<uint32_t> windings_start;
  std::vector<WindingVector::Entry> windings;
  std::vector<uint32_t> operand_first;  // soup triangles of operand i: [first[i], first[i + 1])
  std::vector<Box3> operand_box;        // (empty operands: unset)
  // Triangles whose windings are recorded (those with candidate pairs; the others are kept).
  std::vector<char> known;
  // The box tree of operand b's triangles, built when first asked for (from any thread).
  const BoxTree& tree(const Soup& soup, uint32_t b) const;
  struct LazyTree {
    std::once_flag once;
    std::optional<BoxTree> tree;
  };
  std::vector<std::unique_ptr<LazyTree>> trees;
  size_t dead_count = 0;

  std::span<const uint32_t> met_by(uint32_t t) const {
    return {meets.data() + meets_start[t], meets_start[t + 1] - meets_start[t]};
  }
  std::span<const WindingVector::Entry> winding_of(uint32_t t) const {
    return {windings.data() + windings_start[t], windings_start[t + 1] - windings_start[t]};
  }
};

// The culling of `soup` for `formula`, given its candidate pairs; nullopt when a group's winding
// number cannot be traced (never seen) or the tracing would cost more than `trace_budget`
// (triangle visits).
std::optional<TriangleCull> cull_triangles(const Soup& soup, const BooleanFormula& formula, const PairList& pairs,
                                           size_t trace_budget);

// The pairs with no dropped triangle, in their order.
PairList kept_pairs(const PairList& pairs, const TriangleCull& cull);

// Sets every patch's front_inside and back_inside (arr.soup is the culled soup). Throws
// CullingFailed when no point of a patch can be traced (the caller then builds the arrangement
// without culling).
void classify_culled_patches(Arrangement& arr, const TriangleCull& cull, const BooleanFormula& formula);

}  // namespace csgeval::arrangement

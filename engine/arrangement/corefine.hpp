// Co-refinement of a soup (Lévy 2.1): candidate pairs, exact triangle intersections, a CDT of
// every intersected triangle, and one global table of distinct vertices, so that faces meet
// only in shared vertices and edges. Vertices are numbered in lexicographic order.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/arrangement/lazy_point.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"

namespace csgeval::arrangement {

struct CorefinedFace {
  std::array<uint32_t, 3> v;  // global vertices, oriented like the parent
  uint32_t parent;            // a soup triangle whose plane it lies in
  WindingVector jump;         // w(back) - w(front): the operands whose boundary it is part of
};

struct CorefineStats {
  size_t candidate_pairs = 0;
  size_t intersecting_pairs = 0;
  size_t remeshed_triangles = 0;
  size_t coplanar_groups = 0;  // groups of overlapping coplanar triangles, each remeshed once
};

struct Corefinement {
  std::vector<LazyPoint> vertices;  // distinct, lexicographically increasing
  std::vector<CorefinedFace> faces;
  CorefineStats stats;
};

// Candidate pairs: triangles whose boxes meet, except pairs within an operand flagged in
// `clean_operands`.
std::vector<std::pair<uint32_t, uint32_t>> candidate_pairs(const Soup& soup, const std::vector<bool>& clean_operands);

// Pairs of triangles of one operand flagged in `clean_operands` are not intersected. `pairs`:
// the candidate pairs when already found. `dropped`: triangles culled (triangle_cull.hpp), which
// make no faces (the pairs then name none of them).
Corefinement corefine(const Soup& soup, const std::vector<bool>& clean_operands = {},
                      const std::vector<std::pair<uint32_t, uint32_t>>* pairs = nullptr,
                      const std::vector<char>* dropped = nullptr);

}  // namespace csgeval::arrangement

// The provenance of the result's faces: every output triangle lies on a triangle of one leaf
// (co-refinement only splits faces, extraction keeps some, rounding moves vertices by an ulp), so
// its leaf -- and through the leaf its node and color() -- is the leaf triangle nearest to it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/compile/compiled.hpp"

namespace csgeval::compile {

inline constexpr uint32_t kNoLeaf = UINT32_MAX;

// The leaf of each triangle of `result` (kNoLeaf where no leaf triangle is within 1e-9 of the
// bounding box's diagonal), and in `leaf_triangle` (when given) the leaf's triangle it lies on.
std::vector<uint32_t> face_leaves(const TriangleMesh& result, const Compiled& compiled,
                                  std::vector<uint32_t>* leaf_triangle = nullptr);

// The provenance of each triangle (nullptr where none is found); the triangles of a nested
// boolean's leaf keep the provenance of the leaves inside it.
std::vector<const Provenance*> face_provenance(const TriangleMesh& result, const Compiled& compiled);

// The color of each triangle (its provenance's), nullopt where it has none.
std::vector<std::optional<Rgba>> face_colors(const TriangleMesh& result, const Compiled& compiled);

}  // namespace csgeval::compile

// Test helper: evaluates a boolean function of the operands and keeps both the exact result
// (its rational volume, computed from exact vertices before rounding) and the rounded mesh
// with its validity figures.
#pragma once

#include <gmpxx.h>

#include <span>
#include <string>
#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/extract/extract.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::testing {

struct ExactResult {
  mpq_class volume;               // exact, before rounding
  TriangleMesh mesh;              // rounded
  size_t exact_triangles = 0;
  bool merge_keeps_volume = false;  // coplanar merging left the exact volume unchanged
  // Validity of the rounded mesh.
  bool closed = false;
  size_t degenerate = 0;
  size_t self_intersections = 0;
  size_t components = 0;
  long euler = 0;
  bool valid() const { return closed && degenerate == 0 && self_intersections == 0 && merge_keeps_volume; }
  std::string describe() const;
};

// Exact volume of triangles over the arrangement's vertices.
mpq_class exact_volume(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles);
// Exact volume of a double mesh.
mpq_class exact_volume(const TriangleMesh& mesh);

ExactResult evaluate_exact(const arrangement::Arrangement& arr, const extract::InsideFunction& inside);
ExactResult evaluate_exact(std::span<const TriangleMesh> operands, const extract::InsideFunction& inside);

}  // namespace csgeval::testing

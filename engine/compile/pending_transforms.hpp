// The multmatrix() nodes above booleans, waiting to be applied to the leaves they cover. OpenSCAD
// transforms a boolean's exact result; here each leaf gets the exact product of the matrices
// above it, innermost first, applied once (exact_transform.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/geometry/operations.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::compile {

class PendingTransforms {
 public:
  // `m` applies to leaves [first, end) (ranges nest: an inner node's range lies in its parent's).
  void add(uint32_t first, uint32_t end, const geometry::Matrix4& m) { pending_.push_back({first, end, m}); }
  // Applies to meshes[first, end) the transforms whose ranges lie within, and forgets those.
  void apply(uint32_t first, uint32_t end, std::vector<TriangleMesh>& meshes);
  // Removes the transforms whose ranges lie within [first, end) and returns them, their ranges
  // made relative to `first` (for the leaves of a nested boolean, applied where it is evaluated).
  PendingTransforms take(uint32_t first, uint32_t end);

 private:
  struct Pending {
    uint32_t first, end;
    geometry::Matrix4 m;
  };
  std::vector<Pending> pending_;
};

// Transformations under which doubles stay exact and faces that meet keep meeting: translations
// (they move equal coordinates equally, so shared vertices and axis-aligned contacts stay), and
// axis permutations with signs and power-of-two scales.
bool keeps_contacts(const geometry::Matrix4& m);

}  // namespace csgeval::compile

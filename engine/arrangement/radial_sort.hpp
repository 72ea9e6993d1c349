// Sorting the faces around a non-manifold edge (Zhou 5.3, Lévy 2.2.2). A face's half-plane
// around edge a->b is u = n x d, with n the normal of (a, b, c) and d the edge direction; so
// angles compare through sign(det(n1, n2, d)) and sign(n1 . n2). Both n (a parent triangle's
// normal) and d (the cross product of two non-parallel parent normals, pointing from the
// lexicographically smaller vertex to the larger) come from input points only: cheap, exact.
// Interval filters decide nearly always; exact integers are computed only when they cannot.
#pragma once

#include <gmpxx.h>

#include <array>
#include <deque>
#include <optional>
#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/edge_fans.hpp"
#include "kernel/interval.hpp"

namespace csgeval::arrangement {

// Soup triangles' normals (b - a) x (c - a), as intervals and as exact integer vectors of the
// same direction, computed once each and on demand. Only the parents of faces around
// non-manifold edges need them: a slot per triangle, values stored densely. Not thread-safe.
class PlaneNormals {
 public:
  explicit PlaneNormals(const Soup& soup)
      : soup_(soup), interval_slot_(soup.triangles.size(), kNone), exact_slot_(soup.triangles.size(), kNone) {}
  const std::array<kernel::Interval, 3>& interval(uint32_t t);
  const std::array<mpz_class, 3>& exact(uint32_t t);

 private:
  static constexpr uint32_t kNone = ~0u;
  const Soup& soup_;
  std::vector<uint32_t> interval_slot_, exact_slot_;
  std::deque<std::array<kernel::Interval, 3>> interval_;  // (deques: references stay valid as they grow)
  std::deque<std::array<mpz_class, 3>> exact_;
};

// The fan's entries in counter-clockwise order around a -> b (right-hand rule).
std::vector<FanEntry> radial_sort(PlaneNormals& normals, const std::vector<LazyPoint>& vertices,
                                  const std::vector<ArrangementFace>& faces, const EdgeFans& fans, const EdgeFan& fan);

}  // namespace csgeval::arrangement

// Sorting the faces around a non-manifold edge (Zhou 5.3, Lévy 2.2.2). A face's half-plane
// around edge a->b is u = n x d, with n the normal of (a, b, c) and d the edge direction; so
// angles compare through sign(det(n1, n2, d)) and sign(n1 . n2). Both n (a parent triangle's
// normal) and d (the cross product of two non-parallel parent normals, pointing from the
// lexicographically smaller vertex to the larger) come from input points only: cheap, exact.
#pragma once

#include <vector>

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/edge_fans.hpp"

namespace csgeval::arrangement {

// The fan's entries in counter-clockwise order around a -> b (right-hand rule).
std::vector<FanEntry> radial_sort(const Soup& soup, const std::vector<ArrangementFace>& faces,
                                  const EdgeFans& fans, const EdgeFan& fan);

}  // namespace csgeval::arrangement

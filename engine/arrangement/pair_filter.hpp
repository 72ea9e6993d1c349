// The broad phase's second sieve: of the pairs whose boxes meet, most never touch (the long
// triangles of a rotated cylinder have boxes that meet half the model's). A pair is dropped when
// the corners of one triangle that the other does not share lie strictly on one side of the
// other's plane: then the two meet at most in their shared corners, which add nothing to
// either triangle's co-refinement (nor are they a self-intersection). Decided in doubles with
// kernel::PlaneSide's certified error bound; a pair it cannot certify is kept and
// intersect_triangles decides it exactly. Neighbours across an edge are also dropped when they
// are not coplanar or lie on either side of it (exact predicates). So dropping changes nothing
// but the cost: no pair stored, sorted, and tested again.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

// True when triangles (a, ia) and (b, ib) certainly meet in nothing but their shared corners
// (corners with equal ids; corners of equal position have equal ids).
bool certainly_apart(const Vec3 (&a)[3], const uint32_t (&ia)[3], const Vec3 (&b)[3], const uint32_t (&ib)[3]);

// The same for triangles t and u of the soup.
bool certainly_apart(const Soup& soup, uint32_t t, uint32_t u);

// `pairs` without those certainly apart, in their order (long lists sieved side by side).
std::vector<std::pair<uint32_t, uint32_t>> sieve_pairs(const Soup& soup, std::vector<std::pair<uint32_t, uint32_t>> pairs);

}  // namespace csgeval::arrangement

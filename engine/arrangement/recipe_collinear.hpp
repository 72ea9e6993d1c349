// Collinearity that the points' recipes prove without arithmetic: a repeated point; points
// constructed on one input edge, or on the planes of two triangles that are not coplanar. Most
// of the orientation tests a triangle's re-triangulation cannot decide with intervals are
// such exact zeros (a crossing point on the triangle's own edge, three points of one
// intersection segment); knowing them spares the GMP evaluation. A `false` proves nothing.
#pragma once

#include <cstdint>

#include "engine/arrangement/point_key.hpp"
#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

// p, q, r all lie in the plane of soup triangle `plane`.
bool recipes_prove_collinear(const Soup& soup, uint32_t plane, const PointKey& p, const PointKey& q, const PointKey& r);

}  // namespace csgeval::arrangement

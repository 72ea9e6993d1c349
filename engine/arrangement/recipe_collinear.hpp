// Collinearity that the points' recipes prove without constructing them: a repeated point;
// points constructed on one input edge, or on two planes that are not one -- the triangle's own
// and a triangle's from a recipe, or one through a recipe's input edge and another's input
// vertex (exact orientations of input doubles say which points lie in it). Most of the
// orientation tests a triangle's re-triangulation cannot decide with intervals are such exact
// zeros (a crossing point on the triangle's own edge, three points of one intersection segment,
// crossings of edges of another operand's face split in two); knowing them spares the GMP
// evaluation. A `false` proves nothing.
#pragma once

#include <cstdint>

#include "engine/arrangement/point_key.hpp"
#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

// p, q, r all lie in the plane of soup triangle `plane`.
bool recipes_prove_collinear(const Soup& soup, uint32_t plane, const PointKey& p, const PointKey& q, const PointKey& r);

}  // namespace csgeval::arrangement

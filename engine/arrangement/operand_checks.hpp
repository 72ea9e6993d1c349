// What can be proven about each operand of a soup before co-refinement, exactly and in time
// linear in its size:
// - closed: its triangles' edges cancel as a chain (every edge is used as often in each
//   direction), so its winding number is defined everywhere off its surface (PWN);
// - clean: moreover free of self-intersections and T-junctions, proven when the operand is
//   star-shaped from a point c -- every triangle faces away from c (c strictly behind its plane)
//   and a ray from c crosses the surface once. The radial projection from c is then a covering
//   of the sphere of degree one by orientation-preserving pieces, hence one-to-one: the surface
//   is embedded. Convex primitives, spheres, cylinders, cones and the hulls OpenSCAD substitutes
//   for convex operands pass, also after snapping to the grid.
#pragma once

#include <vector>

#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

struct OperandFacts {
  bool closed = false;
  bool clean = false;
};

std::vector<OperandFacts> check_operands(const Soup& soup);

}  // namespace csgeval::arrangement

// The convex hull of distinct points spanning space, by quickhull with exact predicates
// (quickhull_3d.cpp): a closed triangulated surface, counter-clockwise seen from outside, whose
// vertices are exactly the extreme points.
#pragma once

#include <span>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::geometry {

// Starts from the tetrahedron of points a, b, c, d (orient3d(a, b, c, d) < 0); `points` has no
// repeats.
TriangleMesh quickhull_3d(std::span<const Vec3> points, uint32_t a, uint32_t b, uint32_t c, uint32_t d);

}  // namespace csgeval::geometry

// The exact convex hull of a 3D point set, shaped as CGAL 5.5's convex_hull_3 into a Polyhedron_3
// gives it to OpenSCAD 2021.01 (applyHull, createNefPolyhedronFromPolySet's convex operands):
//  - fewer than three distinct points, or all collinear: no facets (CGAL keeps one or two
//    isolated vertices, which createPolySetFromPolyhedron does not write);
//  - all coplanar: CGAL's one-sided polygon (coplanar_hull.cpp), exactly its triangles;
//  - otherwise a closed triangulated surface, counter-clockwise seen from outside, whose vertices
//    are exactly the extreme points (a point inside a face or an edge of the hull, or repeated,
//    is no vertex; so it is with CGAL's quickhull, which treats a point on a facet's plane as
//    seeing it). Its triangles are CGAL's wherever the surface is strictly convex (there the
//    extreme points fix the triangulation); a flat part with more than three vertices is
//    triangulated otherwise (in both, by the order points are added). The surface, hence the
//    solid, is the same. A hull() written as is (a top level without booleans) therefore differs
//    from OpenSCAD's file only in how such flat parts are split; in a boolean, CGAL's Nef
//    polyhedron merges them anyway.
// Every decision is an exact predicate on the input doubles (kernel::orient3d and its plane
// filter); nothing is rounded or perturbed.
#pragma once

#include <span>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::geometry {

struct Hull3 {
  int dimension = 0;           // of the points' affine span: 3 = a closed solid, 2 = a flat polygon
  size_t distinct_points = 0;  // in the input
  TriangleMesh mesh;           // the facets; vertices are input points, each once, in no particular order
};
// Non-finite coordinates give no facets (CGAL's convex_hull_3 dies of a floating-point exception).
Hull3 exact_hull_3d(std::span<const Vec3> points);

// The hull of points that are all coplanar (and not all collinear), as CGAL's coplanar_3_hull
// builds it: the strict 2D convex hull in the xy projection (yz when the plane is vertical, xz
// when it is a plane y = constant), counter-clockwise there from its lexicographically smallest
// vertex, split into a fan as Euler::split_face does (coplanar_hull.cpp). a, b, c: three
// non-collinear points of the set.
TriangleMesh coplanar_hull(std::span<const Vec3> points, Vec3 a, Vec3 b, Vec3 c);

}  // namespace csgeval::geometry

// Exact constructions of intersection points from input (double) points, each in two forms:
// an interval enclosure of its Cartesian coordinates (cheap, tried first by predicates) and
// exact homogeneous coordinates (GMP). Every point of an arrangement is one of these, so the
// degree of every coordinate stays bounded (Lévy 2.1.3).
#pragma once

#include "kernel/exact_point.hpp"
#include "kernel/vec.hpp"

namespace csgeval::kernel {

// The line through p, q meets the plane through a, b, c. Precondition: not parallel.
IntervalPoint3 segment_plane_interval(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c);
ExactPoint3 segment_plane_exact(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c);

// The common point of three planes, each through three points. Precondition: independent.
IntervalPoint3 three_planes_interval(const Vec3 (&plane1)[3], const Vec3 (&plane2)[3], const Vec3 (&plane3)[3]);
ExactPoint3 three_planes_exact(const Vec3 (&plane1)[3], const Vec3 (&plane2)[3], const Vec3 (&plane3)[3]);

// The coplanar lines through p, q and r, s meet; computed in the projection that drops `axis`
// (where they must not be parallel) and lifted to 3D along p, q.
IntervalPoint3 coplanar_lines_interval(Vec3 p, Vec3 q, Vec3 r, Vec3 s, int axis);
ExactPoint3 coplanar_lines_exact(Vec3 p, Vec3 q, Vec3 r, Vec3 s, int axis);

}  // namespace csgeval::kernel

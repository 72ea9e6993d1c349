// Exact geometric predicates. Conventions (every predicate, every point type):
//   orient2d(a, b, c)      > 0 when a, b, c turn counter-clockwise.
//   orient3d(a, b, c, d)   > 0 when d lies on the side the normal (b-a) x (c-a) points to.
//   incircle(a, b, c, d)   > 0 when d lies inside the circle through a, b, c (a, b, c CCW);
//                          not perturbed here (the CDT adds Simulation of Simplicity).
// "Projected" predicates drop coordinate `axis` and use the two others in cyclic order
// ((axis+1)%3, (axis+2)%3), so a triangle whose normal points along +axis is CCW.
//
// On input points (doubles) every predicate is exact: a static error-bound filter, then
// expansion arithmetic. On exact homogeneous points the exact versions use GMP; callers try
// the interval versions first, which answer Zero when they cannot decide.
#pragma once

#include <optional>

#include "kernel/exact_point.hpp"
#include "kernel/sign.hpp"
#include "kernel/vec.hpp"

namespace csgeval::kernel {

// --- input points (double coordinates), exact ---
Sign orient2d(Vec2 a, Vec2 b, Vec2 c);
Sign orient2d(Vec3 a, Vec3 b, Vec3 c, int axis);
Sign orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// --- interval filters: Zero means undecided ---
Sign orient2d(const IntervalPoint3& a, const IntervalPoint3& b, const IntervalPoint3& c, int axis);
Sign orient3d(const IntervalPoint3& a, const IntervalPoint3& b, const IntervalPoint3& c,
              const IntervalPoint3& d);
Sign incircle(const IntervalPoint3& a, const IntervalPoint3& b, const IntervalPoint3& c,
              const IntervalPoint3& d, int axis);
// Decided order of coordinate k, or nullopt; certain equality only for exact (point) intervals.
std::optional<Sign> compare_coordinate(const IntervalPoint3& a, const IntervalPoint3& b, int k);

// --- exact homogeneous points ---
Sign orient2d(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, int axis);
Sign orient3d(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, const ExactPoint3& d);
Sign incircle(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, const ExactPoint3& d,
              int axis);
// sign(a_k - b_k) of the Cartesian coordinate k.
Sign compare_coordinate(const ExactPoint3& a, const ExactPoint3& b, int k);
// Lexicographic order on (x, y, z).
Sign lexicographic_compare(const ExactPoint3& a, const ExactPoint3& b);

}  // namespace csgeval::kernel

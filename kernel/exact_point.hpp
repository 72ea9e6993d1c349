// Points of the kernel. Input points are plain doubles (Vec3). Constructed points are exact
// homogeneous (x, y, z, w) with w > 0, together with a Cartesian interval enclosure that
// predicates try first.
#pragma once

#include <array>

#include "kernel/big_float.hpp"
#include "kernel/interval.hpp"
#include "kernel/vec.hpp"

namespace csgeval::kernel {

// Cartesian enclosure: the point lies in the box c[0] x c[1] x c[2].
struct IntervalPoint3 {
  std::array<Interval, 3> c;
};

// Homogeneous exact coordinates: the point is (x[0]/w, x[1]/w, x[2]/w), w > 0.
struct ExactPoint3 {
  std::array<BigFloat, 3> x;
  BigFloat w;
};

inline IntervalPoint3 interval_point(Vec3 p) { return {{Interval(p.x), Interval(p.y), Interval(p.z)}}; }
ExactPoint3 exact_point(Vec3 p);
// The tightest enclosure of an exact point.
IntervalPoint3 interval_point(const ExactPoint3& p);
// Each coordinate rounded to the nearest double (ties to even), exactly.
Vec3 nearest_double(const ExactPoint3& p);
// Make w > 0 by negating all four coordinates when needed; precondition w != 0.
void normalize_sign(ExactPoint3& p);

// Two boxes that may hold the same point.
inline bool may_coincide(const IntervalPoint3& a, const IntervalPoint3& b) {
  return overlap(a.c[0], b.c[0]) && overlap(a.c[1], b.c[1]) && overlap(a.c[2], b.c[2]);
}

}  // namespace csgeval::kernel

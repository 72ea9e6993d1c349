// Points of the kernel. Input points are plain doubles (Vec3). Constructed points are exact
// homogeneous coordinates (x, y, z, w), all integers, w > 0: a point scales freely by a
// positive factor, so a construction's dyadic results are shifted to integers once, and every
// predicate after that is integer arithmetic without allocation. A Cartesian interval
// enclosure of each point is what predicates try first.
#pragma once

#include <gmpxx.h>

#include <array>

#include "kernel/big_float.hpp"
#include "kernel/interval.hpp"
#include "kernel/vec.hpp"

namespace csgeval::kernel {

// Cartesian enclosure: the point lies in the box c[0] x c[1] x c[2].
struct IntervalPoint3 {
  std::array<Interval, 3> c;
};

// The point (x[0]/w, x[1]/w, x[2]/w); integers, w > 0.
struct ExactPoint3 {
  std::array<mpz_class, 3> x;
  mpz_class w;
};

inline IntervalPoint3 interval_point(Vec3 p) { return {{Interval(p.x), Interval(p.y), Interval(p.z)}}; }
ExactPoint3 exact_point(Vec3 p);
// The point of dyadic homogeneous coordinates h (h[3] != 0).
ExactPoint3 from_homogeneous(const std::array<BigFloat, 4>& h);
// The point of integer homogeneous coordinates h (h[3] != 0): common powers of two removed,
// w made positive.
ExactPoint3 from_integers(std::array<mpz_class, 4> h);
// A vector of dyadic numbers scaled by a positive power of two to integers (same direction).
std::array<mpz_class, 3> integer_vector(const std::array<BigFloat, 3>& v);
// p + d, exactly.
ExactPoint3 translated(const ExactPoint3& p, Vec3 d);
// (a + b + c) / 3, exactly.
ExactPoint3 centroid(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c);
// (ka a + kb b + kc c) / (ka + kb + kc) for positive integer weights, exactly.
ExactPoint3 weighted_point(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, unsigned ka, unsigned kb,
                           unsigned kc);
// Cartesian coordinate k as a rational.
mpq_class coordinate(const ExactPoint3& p, int k);
// The tightest enclosure of an exact point.
IntervalPoint3 interval_point(const ExactPoint3& p);
// Each coordinate rounded to the nearest double (ties to even), exactly.
Vec3 nearest_double(const ExactPoint3& p);

// Two boxes that may hold the same point.
inline bool may_coincide(const IntervalPoint3& a, const IntervalPoint3& b) {
  return overlap(a.c[0], b.c[0]) && overlap(a.c[1], b.c[1]) && overlap(a.c[2], b.c[2]);
}

}  // namespace csgeval::kernel

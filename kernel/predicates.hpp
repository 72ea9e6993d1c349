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

#include <cmath>
#include <optional>

#include "kernel/exact_point.hpp"
#include "kernel/sign.hpp"
#include "kernel/vec.hpp"

namespace csgeval::kernel {

// --- input points (double coordinates), exact ---
// det[a-d; b-d; c-d] (the opposite sign of orient3d) as an exact expansion of at most 192
// components, largest last. Precondition: every coordinate expansion-safe.
int orient3d_determinant(Vec3 a, Vec3 b, Vec3 c, Vec3 d, double* det);

// The in-circle determinant of a, b, c, d projected along `axis`, exactly: the same sign as the
// interval and homogeneous versions below. Expansions (no allocation) when every coordinate is
// zero or within [2^-150, 2^150] (its products have degree four), else BigFloat.
Sign incircle_exact(Vec3 a, Vec3 b, Vec3 c, Vec3 d, int axis);

namespace detail {
// The exact paths (expansions, or GMP outside the expansions' safe range).
Sign orient2d_exact(Vec2 a, Vec2 b, Vec2 c);
Sign orient3d_exact(Vec3 a, Vec3 b, Vec3 c, Vec3 d);
constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1
// Static error bounds of the double evaluations (Shewchuk 1997, "error bound A"), plus an
// absolute term for products that underflow (differences and sums that land in the subnormal
// range are exact; a product's underflow error is at most 2^-1075, then scaled once).
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
}  // namespace detail

// Inline filters; non-finite intermediate results (overflow) fall through to the exact path.
inline Sign orient2d(Vec2 a, Vec2 b, Vec2 c) {
  const double acx = a.x - c.x, acy = a.y - c.y, bcx = b.x - c.x, bcy = b.y - c.y;
  double l = acx * bcy;
  double r = acy * bcx;
  double det = l - r;
  double bound = detail::kOrient2dBound * (std::fabs(l) + std::fabs(r)) + 0x1p-1073;
  if (std::fabs(det) > bound) [[likely]]
    return det > 0 ? Sign::Positive : Sign::Negative;
  // A row or column of exactly zero differences (x - y is zero only when x == y): points on one
  // axis-parallel line, or a repeated point. The determinant is zero; the filter cannot say so.
  if ((acx == 0 && bcx == 0) || (acy == 0 && bcy == 0) || (acx == 0 && acy == 0) || (bcx == 0 && bcy == 0))
    return Sign::Zero;
  return detail::orient2d_exact(a, b, c);
}

inline Sign orient2d(Vec3 a, Vec3 b, Vec3 c, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return orient2d(Vec2{a[u], a[v]}, Vec2{b[u], b[v]}, Vec2{c[u], c[v]});
}

// Exactly collinear (or repeated): zero orientation in all three coordinate projections.
inline bool collinear(Vec3 a, Vec3 b, Vec3 c) {
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d(a, b, c, axis) != Sign::Zero) return false;
  return true;
}

inline Sign orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  double adx = a.x - d.x, ady = a.y - d.y, adz = a.z - d.z;
  double bdx = b.x - d.x, bdy = b.y - d.y, bdz = b.z - d.z;
  double cdx = c.x - d.x, cdy = c.y - d.y, cdz = c.z - d.z;
  double bc = bdy * cdz, cb = bdz * cdy, ca = cdy * adz, ac = cdz * ady, ab = ady * bdz, ba = adz * bdy;
  double det = adx * (bc - cb) + bdx * (ca - ac) + cdx * (ab - ba);
  double fx = std::fabs(adx), fy = std::fabs(bdx), fz = std::fabs(cdx);
  double permanent = (std::fabs(bc) + std::fabs(cb)) * fx + (std::fabs(ca) + std::fabs(ac)) * fy +
                     (std::fabs(ab) + std::fabs(ba)) * fz;
  double bound = detail::kOrient3dBound * permanent + (fx + fy + fz + 2.0) * 0x1p-1072;
  // det is Shewchuk's det[a-d; b-d; c-d], the opposite of our orient3d.
  if (std::fabs(det) > bound) [[likely]]
    return det > 0 ? Sign::Negative : Sign::Positive;
  // Four points in one axis plane (a 2.5D model's caps), or a repeated point: a column or row of
  // differences is exactly zero (x - y is zero only when x == y), and so is the determinant.
  if ((adx == 0 && bdx == 0 && cdx == 0) || (ady == 0 && bdy == 0 && cdy == 0) || (adz == 0 && bdz == 0 && cdz == 0) ||
      (adx == 0 && ady == 0 && adz == 0) || (bdx == 0 && bdy == 0 && bdz == 0) || (cdx == 0 && cdy == 0 && cdz == 0))
    return Sign::Zero;
  return detail::orient3d_exact(a, b, c, d);
}

// --- approximate points: Zero means undecided ---
// The in-circle sign of points whose projected coordinates lie within r of the doubles m (per
// coordinate; r = 0 for exact doubles), from one double evaluation at m: Shewchuk's error
// bound for the evaluation plus a first-principles bound for moving the points by up to r
// (see predicates.cpp). Several times cheaper than the interval version; undecided outside
// the range where neither bound can underflow or overflow.
Sign incircle_near(const Vec3& ma, double ra, const Vec3& mb, double rb, const Vec3& mc, double rc, const Vec3& md,
                   double rd, int axis);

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

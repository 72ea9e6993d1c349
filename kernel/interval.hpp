// Interval arithmetic in round-to-nearest: every result is widened outward by one ulp or more,
// so the enclosure is certain without switching the FPU rounding mode (thread- and
// compiler-safe). It is the filter in front of every exact predicate.
#pragma once

#include <algorithm>
#include <cmath>

#include "kernel/sign.hpp"

namespace csgeval::kernel {

// fl(x + s) >= x + ulp(x) when s >= ulp(x); |x| * 2^-52 >= ulp(x) for normal x, and 2^-1074
// is the ulp of subnormals. So these bound the exact result of the operation that gave x.
inline double widen_up(double x) { return x + (std::fabs(x) * 0x1p-52 + 0x1p-1074); }
inline double widen_down(double x) { return x - (std::fabs(x) * 0x1p-52 + 0x1p-1074); }

struct Interval {
  double lo = 0, hi = 0;

  Interval() = default;
  // An exact double.
  Interval(double v) : lo(v), hi(v) {}  // NOLINT(google-explicit-constructor)
  Interval(double l, double h) : lo(l), hi(h) {}

  // Positive/Negative when certain; Zero means "cannot decide" (the exact path runs).
  // A NaN bound (from inf - inf) never decides.
  Sign certain_sign() const {
    if (lo > 0) return Sign::Positive;
    if (hi < 0) return Sign::Negative;
    return Sign::Zero;
  }
  bool decided() const { return lo > 0 || hi < 0; }
  double mid() const { return 0.5 * (lo + hi); }
};

inline Interval operator-(Interval a) { return {-a.hi, -a.lo}; }
inline Interval operator+(Interval a, Interval b) {
  return {widen_down(a.lo + b.lo), widen_up(a.hi + b.hi)};
}
inline Interval operator-(Interval a, Interval b) {
  return {widen_down(a.lo - b.hi), widen_up(a.hi - b.lo)};
}
inline Interval operator*(Interval a, Interval b) {
  double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  return {widen_down(std::min(std::min(p1, p2), std::min(p3, p4))),
          widen_up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
inline Interval square(Interval a) {
  double l = a.lo * a.lo, h = a.hi * a.hi;
  if (a.lo >= 0) return {widen_down(l), widen_up(h)};
  if (a.hi <= 0) return {widen_down(h), widen_up(l)};
  return {0.0, widen_up(std::max(l, h))};
}
// Division by an interval that does not contain 0 (otherwise the whole line).
inline Interval operator/(Interval a, Interval b) {
  if (!(b.lo > 0 || b.hi < 0)) return {-INFINITY, INFINITY};
  double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
  return {widen_down(std::min(std::min(p1, p2), std::min(p3, p4))),
          widen_up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
inline Interval& operator+=(Interval& a, Interval b) { return a = a + b; }
inline Interval& operator-=(Interval& a, Interval b) { return a = a - b; }

// Two intervals that may hold the same number.
inline bool overlap(Interval a, Interval b) { return !(a.hi < b.lo || b.hi < a.lo); }

}  // namespace csgeval::kernel

// Exact arithmetic on floating-point expansions (Shewchuk 1997): a number is an unevaluated sum
// of doubles, non-overlapping and sorted by increasing magnitude, so its sign is the sign of its
// largest component. Used for the exact path of predicates on input (double) points: no
// allocation, a few hundred flops. Valid while no product under- or overflows; callers check
// the magnitude range (see `expansion_safe`).
#pragma once

#include <cmath>

#include "kernel/sign.hpp"

namespace csgeval::kernel {

// a + b = s + e exactly.
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  double bv = s - a;
  double av = s - bv;
  e = (a - av) + (b - bv);
}
// a - b = s + e exactly.
inline void two_diff(double a, double b, double& s, double& e) {
  s = a - b;
  double bv = a - s;
  double av = s + bv;
  e = (a - av) + (bv - b);
}
// Precondition |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  e = b - (s - a);
}
// Veltkamp split: a = hi + lo with hi, lo of at most 26 significant bits.
inline void split(double a, double& hi, double& lo) {
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  double c = splitter * a;
  double big = c - a;
  hi = c - big;
  lo = a - hi;
}
// a * b = p + e exactly (Dekker).
inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  double err1 = p - ahi * bhi;
  double err2 = err1 - alo * bhi;
  double err3 = err2 - ahi * blo;
  e = alo * blo - err3;
}

// True when v is zero or |v| lies in [2^-250, 2^250]: then differences of such numbers and
// products of up to three of them (and of their expansion components) stay normal: no
// overflow, no underflow. Both the static filters and the expansions rely on this.
inline bool expansion_safe(double v) {
  double a = std::fabs(v);
  return a == 0.0 || (a >= 0x1p-250 && a <= 0x1p250);
}

// Buffer-based expansion operations: `e` has `en` components; the result goes to `h` (which
// must not alias the inputs) and its length is returned. Zero components are dropped.

// e + f (Shewchuk's FAST-EXPANSION-SUM, with two_sum at every step). h needs en + fn slots.
inline int expansion_sum(const double* e, int en, const double* f, int fn, double* h) {
  if (en == 0 || fn == 0) {
    const double* src = en == 0 ? f : e;
    int n = en == 0 ? fn : en;
    for (int i = 0; i < n; ++i) h[i] = src[i];
    return n;
  }
  int i = 0, j = 0, hn = 0;
  // Merge by increasing magnitude on the fly.
  auto next = [&]() { return (j >= fn || (i < en && std::fabs(e[i]) < std::fabs(f[j]))) ? e[i++] : f[j++]; };
  double q = next();
  while (i < en || j < fn) {
    double g = next(), s, err;
    two_sum(q, g, s, err);
    if (err != 0) h[hn++] = err;
    q = s;
  }
  if (q != 0) h[hn++] = q;
  return hn;
}

// e * b (Shewchuk's SCALE-EXPANSION). h needs 2 * en slots.
inline int scale_expansion(const double* e, int en, double b, double* h) {
  if (en == 0 || b == 0) return 0;
  int hn = 0;
  double q, err;
  two_product(e[0], b, q, err);
  if (err != 0) h[hn++] = err;
  for (int i = 1; i < en; ++i) {
    double t_hi, t_lo, sum;
    two_product(e[i], b, t_hi, t_lo);
    two_sum(q, t_lo, sum, err);
    if (err != 0) h[hn++] = err;
    fast_two_sum(t_hi, sum, q, err);
    if (err != 0) h[hn++] = err;
  }
  if (q != 0) h[hn++] = q;
  return hn;
}

// e * f. h needs 2 * en * fn slots; scratch needs the same.
inline int expansion_product(const double* e, int en, const double* f, int fn, double* h,
                             double* scratch) {
  int hn = 0;
  for (int j = 0; j < fn; ++j) {
    double term[64];  // callers keep en <= 32
    int tn = scale_expansion(e, en, f[j], term);
    int n = expansion_sum(h, hn, term, tn, scratch);
    for (int k = 0; k < n; ++k) h[k] = scratch[k];
    hn = n;
  }
  return hn;
}

// The same value in fewer components, still non-overlapping and increasing (Shewchuk's
// COMPRESS): long products shrink to the few doubles their value needs. h needs en slots
// and must not alias e.
inline int compress(const double* e, int en, double* h) {
  if (en == 0) return 0;
  int bottom = en - 1;
  double q = e[bottom];
  for (int i = en - 2; i >= 0; --i) {
    double s, err;
    fast_two_sum(q, e[i], s, err);
    if (err != 0) {
      h[bottom--] = s;
      q = err;
    } else {
      q = s;
    }
  }
  int top = 0;
  for (int i = bottom + 1; i < en; ++i) {
    double s, err;
    fast_two_sum(h[i], q, s, err);
    if (err != 0) h[top++] = err;
    q = s;
  }
  h[top++] = q;
  return top;
}

// A double near the value (the components summed, smallest first).
inline double estimate(const double* e, int en) {
  double s = 0;
  for (int i = 0; i < en; ++i) s += e[i];
  return s;
}

inline void negate(double* e, int en) {
  for (int i = 0; i < en; ++i) e[i] = -e[i];
}
inline Sign expansion_sign(const double* e, int en) { return en == 0 ? Sign::Zero : sign_of(e[en - 1]); }

// a - b as an expansion of at most 2 components.
inline int difference(double a, double b, double* h) {
  double s, r;
  two_diff(a, b, s, r);
  int n = 0;
  if (r != 0) h[n++] = r;
  if (s != 0) h[n++] = s;
  return n;
}

}  // namespace csgeval::kernel

// Brute-force rational (mpq) versions of the kernel's predicates and constructions: the
// reference every exact path is tested against.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cmath>

#include "kernel/exact_point.hpp"
#include "kernel/interval.hpp"
#include "kernel/sign.hpp"
#include "kernel/vec.hpp"

namespace csgeval::kernel::reference {

using Q3 = std::array<mpq_class, 3>;

inline mpq_class q(double v) {
  mpq_class r;
  r = v;  // exact
  return r;
}
// lo <= v <= hi, with infinite bounds allowed.
inline bool encloses(Interval iv, const mpq_class& v) {
  bool lo_ok = iv.lo == -INFINITY || (std::isfinite(iv.lo) && q(iv.lo) <= v);
  bool hi_ok = iv.hi == INFINITY || (std::isfinite(iv.hi) && q(iv.hi) >= v);
  return lo_ok && hi_ok;
}
inline Q3 q(Vec3 p) { return {q(p.x), q(p.y), q(p.z)}; }
inline Q3 q(const ExactPoint3& p) {
  return {coordinate(p, 0), coordinate(p, 1), coordinate(p, 2)};
}
inline Q3 sub(const Q3& a, const Q3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline mpq_class dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Sign sign_q(const mpq_class& v) { return Sign(mpq_sgn(v.get_mpq_t())); }

inline Sign orient2d(const Q3& a, const Q3& b, const Q3& c, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  mpq_class det = (b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]);
  return sign_q(det);
}
inline Sign orient3d(const Q3& a, const Q3& b, const Q3& c, const Q3& d) {
  return sign_q(dot(cross(sub(b, a), sub(c, a)), sub(d, a)));
}
inline Sign incircle(const Q3& a, const Q3& b, const Q3& c, const Q3& d, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  mpq_class adx = a[u] - d[u], ady = a[v] - d[v], bdx = b[u] - d[u], bdy = b[v] - d[v];
  mpq_class cdx = c[u] - d[u], cdy = c[v] - d[v];
  mpq_class al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return sign_q(al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) + cl * (adx * bdy - bdx * ady));
}

inline Q3 segment_plane(Vec3 p, Vec3 qq, Vec3 a, Vec3 b, Vec3 c) {
  Q3 P = q(p), D = sub(q(qq), q(p)), A = q(a);
  Q3 n = cross(sub(q(b), A), sub(q(c), A));
  mpq_class t = dot(n, sub(A, P)) / dot(n, D);
  return {P[0] + t * D[0], P[1] + t * D[1], P[2] + t * D[2]};
}
inline Q3 three_planes(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3]) {
  auto normal = [](const Vec3 (&p)[3]) { return cross(sub(q(p[1]), q(p[0])), sub(q(p[2]), q(p[0]))); };
  Q3 n1 = normal(p1), n2 = normal(p2), n3 = normal(p3);
  mpq_class d1 = dot(n1, q(p1[0])), d2 = dot(n2, q(p2[0])), d3 = dot(n3, q(p3[0]));
  Q3 c23 = cross(n2, n3), c31 = cross(n3, n1), c12 = cross(n1, n2);
  mpq_class w = dot(n1, c23);
  Q3 r;
  for (int k = 0; k < 3; ++k) r[k] = (d1 * c23[k] + d2 * c31[k] + d3 * c12[k]) / w;
  return r;
}
inline Q3 coplanar_lines(Vec3 p, Vec3 qq, Vec3 r, Vec3 s, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Q3 P = q(p), PQ = sub(q(qq), P), RS = sub(q(s), q(r)), PR = sub(q(r), P);
  mpq_class t = (PR[u] * RS[v] - PR[v] * RS[u]) / (PQ[u] * RS[v] - PQ[v] * RS[u]);
  return {P[0] + t * PQ[0], P[1] + t * PQ[1], P[2] + t * PQ[2]};
}

}  // namespace csgeval::kernel::reference

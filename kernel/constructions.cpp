#include "kernel/constructions.hpp"

#include <array>

namespace csgeval::kernel {

namespace {

// The same formulas serve both number types: T is Interval or BigFloat, built from doubles.
template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
V3<T> make(Vec3 p) {
  return {T(p.x), T(p.y), T(p.z)};
}
template <class T>
V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
T at(const V3<T>& a, int k) {
  return k == 0 ? a.x : k == 1 ? a.y : a.z;
}

// Homogeneous result (X, W) of p + t (q - p) with t = num / den: X = p den + (q - p) num.
template <class T>
std::array<T, 4> mix(const V3<T>& p, const V3<T>& d, const T& num, const T& den) {
  return {at(p, 0) * den + at(d, 0) * num, at(p, 1) * den + at(d, 1) * num,
          at(p, 2) * den + at(d, 2) * num, den};
}

template <class T>
std::array<T, 4> segment_plane(Vec3 p_, Vec3 q_, Vec3 a_, Vec3 b_, Vec3 c_) {
  V3<T> p = make<T>(p_), q = make<T>(q_), a = make<T>(a_);
  V3<T> n = cross(make<T>(b_) - a, make<T>(c_) - a);
  V3<T> d = q - p;
  return mix(p, d, dot(n, a - p), dot(n, d));
}

// Planes through o + (points - o): translating by o keeps intervals tight; the exact value
// is translated back.
template <class T>
std::array<T, 4> three_planes(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3]) {
  V3<T> o = make<T>(p1[0]);
  auto plane = [&](const Vec3 (&p)[3], V3<T>& n, T& d) {
    V3<T> a = make<T>(p[0]) - o;
    n = cross(make<T>(p[1]) - make<T>(p[0]), make<T>(p[2]) - make<T>(p[0]));
    d = dot(n, a);
  };
  V3<T> n1, n2, n3;
  T d1, d2, d3;
  plane(p1, n1, d1);
  plane(p2, n2, d2);
  plane(p3, n3, d3);
  V3<T> c23 = cross(n2, n3), c31 = cross(n3, n1), c12 = cross(n1, n2);
  T w = dot(n1, c23);
  std::array<T, 4> r;
  for (int k = 0; k < 3; ++k) r[k] = d1 * at(c23, k) + d2 * at(c31, k) + d3 * at(c12, k) + at(o, k) * w;
  r[3] = w;
  return r;
}

template <class T>
std::array<T, 4> coplanar_lines(Vec3 p_, Vec3 q_, Vec3 r_, Vec3 s_, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  V3<T> p = make<T>(p_), q = make<T>(q_), r = make<T>(r_), s = make<T>(s_);
  V3<T> pq = q - p, rs = s - r, pr = r - p;
  auto cross2 = [&](const V3<T>& a, const V3<T>& b) { return at(a, u) * at(b, v) - at(a, v) * at(b, u); };
  return mix(p, pq, cross2(pr, rs), cross2(pq, rs));
}

IntervalPoint3 to_cartesian(const std::array<Interval, 4>& h) {
  return {{h[0] / h[3], h[1] / h[3], h[2] / h[3]}};
}

ExactPoint3 to_exact(std::array<BigFloat, 4> h) {
  ExactPoint3 p{{std::move(h[0]), std::move(h[1]), std::move(h[2])}, std::move(h[3])};
  normalize_sign(p);
  return p;
}

}  // namespace

IntervalPoint3 segment_plane_interval(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  return to_cartesian(segment_plane<Interval>(p, q, a, b, c));
}
ExactPoint3 segment_plane_exact(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  return to_exact(segment_plane<BigFloat>(p, q, a, b, c));
}

IntervalPoint3 three_planes_interval(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3]) {
  return to_cartesian(three_planes<Interval>(p1, p2, p3));
}
ExactPoint3 three_planes_exact(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3]) {
  return to_exact(three_planes<BigFloat>(p1, p2, p3));
}

IntervalPoint3 coplanar_lines_interval(Vec3 p, Vec3 q, Vec3 r, Vec3 s, int axis) {
  return to_cartesian(coplanar_lines<Interval>(p, q, r, s, axis));
}
ExactPoint3 coplanar_lines_exact(Vec3 p, Vec3 q, Vec3 r, Vec3 s, int axis) {
  return to_exact(coplanar_lines<BigFloat>(p, q, r, s, axis));
}

}  // namespace csgeval::kernel

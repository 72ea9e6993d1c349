#include "kernel/constructions.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace csgeval::kernel {

namespace {

// The same formulas serve both number types: T is Interval or an integer (mpz_class).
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
const T& at(const V3<T>& a, int k) {
  return k == 0 ? a.x : k == 1 ? a.y : a.z;
}

// Homogeneous result (X, W) of p + t (q - p) with t = num / den: X = p den + (q - p) num.
template <class T>
std::array<T, 4> mix(const V3<T>& p, const V3<T>& d, const T& num, const T& den) {
  return {at(p, 0) * den + at(d, 0) * num, at(p, 1) * den + at(d, 1) * num,
          at(p, 2) * den + at(d, 2) * num, den};
}

template <class T, class Make>
std::array<T, 4> segment_plane(Vec3 p_, Vec3 q_, Vec3 a_, Vec3 b_, Vec3 c_, Make make) {
  V3<T> p = make(p_), q = make(q_), a = make(a_);
  V3<T> n = cross(make(b_) - a, make(c_) - a);
  V3<T> d = q - p;
  return mix(p, d, dot(n, a - p), dot(n, d));
}

// Planes through o + (points - o): translating by o keeps intervals tight; the exact value
// is translated back.
template <class T, class Make>
std::array<T, 4> three_planes(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3], Make make) {
  V3<T> o = make(p1[0]);
  auto plane = [&](const Vec3 (&p)[3], V3<T>& n, T& d) {
    V3<T> p0 = make(p[0]);
    V3<T> a = p0 - o;
    n = cross(make(p[1]) - p0, make(p[2]) - p0);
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

template <class T, class Make>
std::array<T, 4> coplanar_lines(Vec3 p_, Vec3 q_, Vec3 r_, Vec3 s_, int axis, Make make) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  V3<T> p = make(p_), q = make(q_), r = make(r_), s = make(s_);
  V3<T> pq = q - p, rs = s - r, pr = r - p;
  auto cross2 = [&](const V3<T>& a, const V3<T>& b) -> T { return at(a, u) * at(b, v) - at(a, v) * at(b, u); };
  return mix(p, pq, cross2(pr, rs), cross2(pq, rs));
}

IntervalPoint3 to_cartesian(const std::array<Interval, 4>& h) {
  return {{h[0] / h[3], h[1] / h[3], h[2] / h[3]}};
}

V3<Interval> make_interval(Vec3 p) { return make<Interval>(p); }

// Exact constructions in integers: every input coordinate is scaled by 2^s (the smallest s
// that makes them all integers). Each construction's X has degree one more than its W, so the
// unscaled point is X' / (W' 2^s).
class Scaled {
 public:
  template <size_t N>
  explicit Scaled(const Vec3 (&points)[N]) {
    int64_t low = 0;
    for (const Vec3& p : points)
      for (int k = 0; k < 3; ++k)
        if (p[k] != 0) low = std::min(low, lowest_bit(p[k]));
    shift_ = -low;
  }
  V3<mpz_class> operator()(Vec3 p) const { return {to_int(p.x), to_int(p.y), to_int(p.z)}; }
  ExactPoint3 point(std::array<mpz_class, 4> h) const {
    mpz_mul_2exp(h[3].get_mpz_t(), h[3].get_mpz_t(), mp_bitcnt_t(shift_));
    return from_integers(std::move(h));
  }

 private:
  // The exponent of the lowest set bit of v (nonzero, finite).
  static int64_t lowest_bit(double v) {
    int k;
    double f = std::frexp(v, &k);
    uint64_t m = uint64_t(std::fabs(std::ldexp(f, 53)));
    return int64_t(k) - 53 + __builtin_ctzll(m);
  }
  mpz_class to_int(double v) const {
    mpz_class r;
    if (v == 0) return r;
    int k;
    double f = std::frexp(v, &k);
    r = std::ldexp(f, 53);  // exact integer
    int64_t e = int64_t(k) - 53 + shift_;
    if (e >= 0)
      mpz_mul_2exp(r.get_mpz_t(), r.get_mpz_t(), mp_bitcnt_t(e));
    else
      mpz_tdiv_q_2exp(r.get_mpz_t(), r.get_mpz_t(), mp_bitcnt_t(-e));  // only trailing zeros go
    return r;
  }
  int64_t shift_ = 0;
};

}  // namespace

IntervalPoint3 segment_plane_interval(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  return to_cartesian(segment_plane<Interval>(p, q, a, b, c, make_interval));
}
ExactPoint3 segment_plane_exact(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 all[5] = {p, q, a, b, c};
  Scaled z(all);
  return z.point(segment_plane<mpz_class>(p, q, a, b, c, z));
}

IntervalPoint3 three_planes_interval(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3]) {
  return to_cartesian(three_planes<Interval>(p1, p2, p3, make_interval));
}
ExactPoint3 three_planes_exact(const Vec3 (&p1)[3], const Vec3 (&p2)[3], const Vec3 (&p3)[3]) {
  Vec3 all[9] = {p1[0], p1[1], p1[2], p2[0], p2[1], p2[2], p3[0], p3[1], p3[2]};
  Scaled z(all);
  return z.point(three_planes<mpz_class>(p1, p2, p3, z));
}

IntervalPoint3 coplanar_lines_interval(Vec3 p, Vec3 q, Vec3 r, Vec3 s, int axis) {
  return to_cartesian(coplanar_lines<Interval>(p, q, r, s, axis, make_interval));
}
ExactPoint3 coplanar_lines_exact(Vec3 p, Vec3 q, Vec3 r, Vec3 s, int axis) {
  Vec3 all[4] = {p, q, r, s};
  Scaled z(all);
  return z.point(coplanar_lines<mpz_class>(p, q, r, s, axis, z));
}

}  // namespace csgeval::kernel

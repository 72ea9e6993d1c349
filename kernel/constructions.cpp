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
  // The scaled integer of v, in place.
  void set(mpz_ptr out, double v) const {
    if (v == 0) {
      mpz_set_ui(out, 0);
      return;
    }
    int k;
    double f = std::frexp(v, &k);
    mpz_set_d(out, std::ldexp(f, 53));  // exact integer
    int64_t e = int64_t(k) - 53 + shift_;
    if (e >= 0)
      mpz_mul_2exp(out, out, mp_bitcnt_t(e));
    else
      mpz_tdiv_q_2exp(out, out, mp_bitcnt_t(-e));  // only trailing zeros go
  }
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
    set(r.get_mpz_t(), v);
    return r;
  }
  int64_t shift_ = 0;
};

}  // namespace

IntervalPoint3 segment_plane_interval(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  return to_cartesian(segment_plane<Interval>(p, q, a, b, c, make_interval));
}
// The same formula as segment_plane<mpz_class>, in place on per-thread scratch integers: every
// exact constructed point of an arrangement comes through here, and the generic version's
// temporaries cost an allocation each.
ExactPoint3 segment_plane_exact(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 all[5] = {p, q, a, b, c};
  Scaled z(all);
  thread_local struct Ints {
    mpz_t P[3], D[3], A[3], U[3], V[3], N[3], num, den;
    Ints() {
      for (mpz_t* g : {P, D, A, U, V, N})
        for (int k = 0; k < 3; ++k) mpz_init2(g[k], 256);
      mpz_init2(num, 512);
      mpz_init2(den, 512);
    }
    ~Ints() {
      for (mpz_t* g : {P, D, A, U, V, N})
        for (int k = 0; k < 3; ++k) mpz_clear(g[k]);
      mpz_clear(num);
      mpz_clear(den);
    }
  } s;
  for (int k = 0; k < 3; ++k) {
    z.set(s.P[k], p[k]);
    z.set(s.D[k], q[k]);
    mpz_sub(s.D[k], s.D[k], s.P[k]);  // d = q - p
    z.set(s.A[k], a[k]);
    z.set(s.U[k], b[k]);
    mpz_sub(s.U[k], s.U[k], s.A[k]);  // u = b - a
    z.set(s.V[k], c[k]);
    mpz_sub(s.V[k], s.V[k], s.A[k]);  // v = c - a
    mpz_sub(s.A[k], s.A[k], s.P[k]);  // a - p
  }
  for (int k = 0; k < 3; ++k) {  // n = u x v
    int i = (k + 1) % 3, j = (k + 2) % 3;
    mpz_mul(s.N[k], s.U[i], s.V[j]);
    mpz_submul(s.N[k], s.U[j], s.V[i]);
  }
  mpz_mul(s.num, s.N[0], s.A[0]);  // num = n . (a - p), den = n . d
  mpz_mul(s.den, s.N[0], s.D[0]);
  for (int k = 1; k < 3; ++k) {
    mpz_addmul(s.num, s.N[k], s.A[k]);
    mpz_addmul(s.den, s.N[k], s.D[k]);
  }
  std::array<mpz_class, 4> h;  // X = p den + d num, W = den
  for (int k = 0; k < 3; ++k) {
    mpz_mul(h[k].get_mpz_t(), s.P[k], s.den);
    mpz_addmul(h[k].get_mpz_t(), s.D[k], s.num);
  }
  mpz_set(h[3].get_mpz_t(), s.den);
  return z.point(std::move(h));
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

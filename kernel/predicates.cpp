#include "kernel/predicates.hpp"

#include <cmath>

#include "kernel/expansion.hpp"

namespace csgeval::kernel {

namespace {


// --- exact evaluation with BigFloat: always valid, slower ---

BigFloat det2(const BigFloat& a, const BigFloat& b, const BigFloat& c, const BigFloat& d) {
  return a * d - b * c;
}

// det of rows (r0, r1, r2), each a 3-vector.
BigFloat det3(const BigFloat* r0, const BigFloat* r1, const BigFloat* r2) {
  return r0[0] * det2(r1[1], r1[2], r2[1], r2[2]) - r0[1] * det2(r1[0], r1[2], r2[0], r2[2]) +
         r0[2] * det2(r1[0], r1[1], r2[0], r2[1]);
}

Sign orient2d_bigfloat(Vec2 a, Vec2 b, Vec2 c) {
  BigFloat acx = BigFloat(a.x) - BigFloat(c.x), acy = BigFloat(a.y) - BigFloat(c.y);
  BigFloat bcx = BigFloat(b.x) - BigFloat(c.x), bcy = BigFloat(b.y) - BigFloat(c.y);
  return (acx * bcy - acy * bcx).sign();
}

Sign orient3d_bigfloat(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  BigFloat r[3][3];
  const Vec3* p[3] = {&b, &c, &d};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i][k] = BigFloat((*p[i])[k]) - BigFloat(a[k]);
  return det3(r[0], r[1], r[2]).sign();
}

// --- exact evaluation with expansions: valid in the expansion_safe range ---

Sign orient2d_expansion(Vec2 a, Vec2 b, Vec2 c) {
  double acx[2], acy[2], bcx[2], bcy[2];
  int nacx = difference(a.x, c.x, acx), nacy = difference(a.y, c.y, acy);
  int nbcx = difference(b.x, c.x, bcx), nbcy = difference(b.y, c.y, bcy);
  double p1[8], p2[8], scratch[8], det[16];
  int n1 = expansion_product(acx, nacx, bcy, nbcy, p1, scratch);
  int n2 = expansion_product(acy, nacy, bcx, nbcx, p2, scratch);
  negate(p2, n2);
  int n = expansion_sum(p1, n1, p2, n2, det);
  return expansion_sign(det, n);
}

Sign incircle_bigfloat(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  BigFloat adx = BigFloat(a.x) - BigFloat(d.x), ady = BigFloat(a.y) - BigFloat(d.y);
  BigFloat bdx = BigFloat(b.x) - BigFloat(d.x), bdy = BigFloat(b.y) - BigFloat(d.y);
  BigFloat cdx = BigFloat(c.x) - BigFloat(d.x), cdy = BigFloat(c.y) - BigFloat(d.y);
  BigFloat alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
  return (alift * det2(bdx, bdy, cdx, cdy) + blift * det2(cdx, cdy, adx, ady) + clift * det2(adx, ady, bdx, bdy)).sign();
}

// Within [2^-150, 2^150] (or zero) every component of the degree-four products below is a
// multiple of 2^-808 and below 2^610: no product under- or overflows.
bool incircle_safe(double v) {
  double a = std::fabs(v);
  return a == 0.0 || (a >= 0x1p-150 && a <= 0x1p150);
}

Sign incircle_expansion(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  double dx[3][2], dy[3][2];
  int ndx[3], ndy[3];
  const Vec2* p[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    ndx[i] = difference(p[i]->x, d.x, dx[i]);
    ndy[i] = difference(p[i]->y, d.y, dy[i]);
  }
  double scratch[512];
  // lift_i = dx_i^2 + dy_i^2 and minor_i = dx_j dy_k - dx_k dy_j (i, j, k cyclic), compressed.
  double lift[3][16], minor[3][16];
  int nlift[3], nminor[3];
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3, k = (i + 2) % 3;
    double s1[8], s2[8], sum[16];
    int n1 = expansion_product(dx[i], ndx[i], dx[i], ndx[i], s1, scratch);
    int n2 = expansion_product(dy[i], ndy[i], dy[i], ndy[i], s2, scratch);
    nlift[i] = compress(sum, expansion_sum(s1, n1, s2, n2, sum), lift[i]);
    n1 = expansion_product(dx[j], ndx[j], dy[k], ndy[k], s1, scratch);
    n2 = expansion_product(dx[k], ndx[k], dy[j], ndy[j], s2, scratch);
    negate(s2, n2);
    nminor[i] = compress(sum, expansion_sum(s1, n1, s2, n2, sum), minor[i]);
  }
  double term[3][512], partial[1024], det[1536];
  int nterm[3];
  for (int i = 0; i < 3; ++i) nterm[i] = expansion_product(lift[i], nlift[i], minor[i], nminor[i], term[i], scratch);
  int np = expansion_sum(term[0], nterm[0], term[1], nterm[1], partial);
  return expansion_sign(det, expansion_sum(partial, np, term[2], nterm[2], det));
}

}  // namespace

Sign incircle_exact(Vec3 a, Vec3 b, Vec3 c, Vec3 d, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const Vec2 pa{a[u], a[v]}, pb{b[u], b[v]}, pc{c[u], c[v]}, pd{d[u], d[v]};
  for (const Vec2* p : {&pa, &pb, &pc, &pd})
    if (!incircle_safe(p->x) || !incircle_safe(p->y)) return incircle_bigfloat(pa, pb, pc, pd);
  return incircle_expansion(pa, pb, pc, pd);
}

int orient3d_determinant(Vec3 a, Vec3 b, Vec3 c, Vec3 d, double* det) {
  double ad[3][2], bd[3][2], cd[3][2];
  int nad[3], nbd[3], ncd[3];
  for (int k = 0; k < 3; ++k) {
    nad[k] = difference(a[k], d[k], ad[k]);
    nbd[k] = difference(b[k], d[k], bd[k]);
    ncd[k] = difference(c[k], d[k], cd[k]);
  }
  // minor(u, v) = u_y v_z - u_z v_y for the cofactor of row w's x, etc.
  auto term = [](const double (*u)[2], const int* nu, const double (*v)[2], const int* nv,
                 const double* w, int nw, double* out) {
    double p1[8], p2[8], scratch[64], m[16];
    int n1 = expansion_product(u[1], nu[1], v[2], nv[2], p1, scratch);
    int n2 = expansion_product(u[2], nu[2], v[1], nv[1], p2, scratch);
    negate(p2, n2);
    int nm = expansion_sum(p1, n1, p2, n2, m);
    return expansion_product(m, nm, w, nw, out, scratch);
  };
  double t1[64], t2[64], t3[64], s12[128];
  s12[0] = 0;  // (GCC cannot see that an empty sum is never read)
  int n1 = term(bd, nbd, cd, ncd, ad[0], nad[0], t1);
  int n2 = term(cd, ncd, ad, nad, bd[0], nbd[0], t2);
  int n3 = term(ad, nad, bd, nbd, cd[0], ncd[0], t3);
  int n12 = expansion_sum(t1, n1, t2, n2, s12);
  return expansion_sum(s12, n12, t3, n3, det);
}

namespace {

// Shewchuk's form det[a-d; b-d; c-d], whose sign is the opposite of our orient3d.
Sign orient3d_expansion(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  double det[192];
  return -expansion_sign(det, orient3d_determinant(a, b, c, d, det));
}

bool all_safe(std::initializer_list<double> values) {
  for (double v : values)
    if (!expansion_safe(v)) return false;
  return true;
}



// --- exact evaluation in 128-bit integers: OpenSCAD's 2^-20 grid within +-2^20 ---

// v * 2^20 as an integer, when it is one of magnitude below 2^40.
bool grid_integer(double v, int64_t& out) {
  double s = v * 0x1p20;  // exact: a power of two
  if (!(std::fabs(s) < 0x1p40) || s != std::trunc(s)) return false;
  out = int64_t(s);
  return true;
}

// Differences below 2^41, products of two below 2^82, determinants below 2^126: no overflow.
Sign orient2d_grid(const int64_t (&p)[6]) {
  __int128 acx = p[0] - p[4], acy = p[1] - p[5], bcx = p[2] - p[4], bcy = p[3] - p[5];
  __int128 det = acx * bcy - acy * bcx;
  return det > 0 ? Sign::Positive : det < 0 ? Sign::Negative : Sign::Zero;
}

Sign orient3d_grid(const int64_t (&p)[12]) {
  __int128 ad[3], bd[3], cd[3];
  for (int k = 0; k < 3; ++k) {
    ad[k] = p[k] - p[9 + k];
    bd[k] = p[3 + k] - p[9 + k];
    cd[k] = p[6 + k] - p[9 + k];
  }
  __int128 det = ad[0] * (bd[1] * cd[2] - bd[2] * cd[1]) + bd[0] * (cd[1] * ad[2] - cd[2] * ad[1]) +
                 cd[0] * (ad[1] * bd[2] - ad[2] * bd[1]);
  return det > 0 ? Sign::Negative : det < 0 ? Sign::Positive : Sign::Zero;  // det[a-d; b-d; c-d]
}

}  // namespace

namespace detail {

Sign orient2d_exact(Vec2 a, Vec2 b, Vec2 c) {
  int64_t g[6];
  const double v[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  bool grid = true;
  for (int i = 0; i < 6 && grid; ++i) grid = grid_integer(v[i], g[i]);
  if (grid) return orient2d_grid(g);
  if (all_safe({a.x, a.y, b.x, b.y, c.x, c.y})) return orient2d_expansion(a, b, c);
  return orient2d_bigfloat(a, b, c);
}

Sign orient3d_exact(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  int64_t g[12];
  const Vec3* p[4] = {&a, &b, &c, &d};
  bool grid = true;
  for (int i = 0; i < 12 && grid; ++i) grid = grid_integer((*p[i / 3])[i % 3], g[i]);
  if (grid) return orient3d_grid(g);
  if (all_safe({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z})) return orient3d_expansion(a, b, c, d);
  return orient3d_bigfloat(a, b, c, d);
}

}  // namespace detail

// --- approximate points ---

Sign incircle_near(const Vec3& ma, double ra, const Vec3& mb, double rb, const Vec3& mc, double rc, const Vec3& md,
                   double rd, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double adx = ma[u] - md[u], ady = ma[v] - md[v];
  const double bdx = mb[u] - md[u], bdy = mb[v] - md[v];
  const double cdx = mc[u] - md[u], cdy = mc[v] - md[v];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy, cdxady = cdx * ady;
  const double adxcdy = adx * cdy, adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  // D~ against D(m), the exact value at the doubles m (Shewchuk 1997, incircle bound A).
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  constexpr double kEps = detail::kEpsilon;
  double bound = (10.0 + 96.0 * kEps) * kEps * permanent;
  // No operation here under- or overflows when every difference is zero or within
  // [2^-200, 2^100] and the largest within [2^-100, 2^100] (products of two stay normal, their
  // differences are multiples of a normal ulp, and so on): Shewchuk's analysis holds.
  double big = 0;
  for (double x : {adx, ady, bdx, bdy, cdx, cdy}) {
    const double f = std::fabs(x);
    if (!(f == 0 || (f >= 0x1p-200 && f <= 0x1p100))) return Sign::Zero;  // (and NaN, infinities)
    big = std::max(big, f);
  }
  if (!(big >= 0x1p-100)) return Sign::Zero;
  // D(m) against D(p) for points p within r of m: with M >= every exact difference of the
  // m's and each difference moved by at most d = 2 max r, every lift and every 2x2 minor
  // moves by at most e = 2 d (2 M + d) while staying below 2 M^2 at m, so each of the three
  // products moves by at most e (4 M^2 + e).
  const double r = std::max({ra, rb, rc, rd});
  if (r > 0) {
    // (d raised to 2^-400 at least: the bound only grows, and its products stay normal.)
    const double m = big * (1.0 + 4 * kEps), d = std::max(2.0 * r, 0x1p-400);
    const double e = 2.0 * d * (2.0 * m + d);
    bound += 3.0 * e * (4.0 * m * m + e);
  }
  bound *= 1.0 + 64 * kEps;  // the rounding of the bound's own few operations (all terms >= 0)
  if (det > bound) return Sign::Positive;
  if (det < -bound) return Sign::Negative;
  return Sign::Zero;
}

// --- interval filters ---

Sign orient2d(const IntervalPoint3& a, const IntervalPoint3& b, const IntervalPoint3& c, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Interval det = (b.c[u] - a.c[u]) * (c.c[v] - a.c[v]) - (b.c[v] - a.c[v]) * (c.c[u] - a.c[u]);
  return det.certain_sign();
}

Sign orient3d(const IntervalPoint3& a, const IntervalPoint3& b, const IntervalPoint3& c,
              const IntervalPoint3& d) {
  Interval r[3][3];
  const IntervalPoint3* p[3] = {&b, &c, &d};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i][k] = p[i]->c[k] - a.c[k];
  Interval det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                 r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                 r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  return det.certain_sign();
}

Sign incircle(const IntervalPoint3& a, const IntervalPoint3& b, const IntervalPoint3& c,
              const IntervalPoint3& d, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Interval adx = a.c[u] - d.c[u], ady = a.c[v] - d.c[v];
  Interval bdx = b.c[u] - d.c[u], bdy = b.c[v] - d.c[v];
  Interval cdx = c.c[u] - d.c[u], cdy = c.c[v] - d.c[v];
  Interval alift = square(adx) + square(ady);
  Interval blift = square(bdx) + square(bdy);
  Interval clift = square(cdx) + square(cdy);
  Interval det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                 clift * (adx * bdy - bdx * ady);
  return det.certain_sign();
}

std::optional<Sign> compare_coordinate(const IntervalPoint3& a, const IntervalPoint3& b, int k) {
  const Interval &x = a.c[k], &y = b.c[k];
  if (x.hi < y.lo) return Sign::Negative;
  if (x.lo > y.hi) return Sign::Positive;
  if (x.lo == x.hi && y.lo == y.hi && x.lo == y.lo) return Sign::Zero;
  return std::nullopt;
}

// --- exact homogeneous points: integers, w > 0 everywhere (no sign corrections) ---
// In-place GMP arithmetic on per-thread scratch integers: after warm-up, no allocation.

namespace {

struct Scratch {
  static constexpr int kCount = 40;
  mpz_t t[kCount];
  Scratch() {
    for (mpz_t& v : t) mpz_init2(v, 512);
  }
  ~Scratch() {
    for (mpz_t& v : t) mpz_clear(v);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

Sign sign_z(const mpz_t v) { return Sign(mpz_sgn(v)); }

// out = det of rows (r0, r1, r2) of 3 entries each.
void det3_z(mpz_t out, mpz_srcptr const* r0, mpz_srcptr const* r1, mpz_srcptr const* r2, mpz_t tmp) {
  mpz_mul(tmp, r1[1], r2[2]);
  mpz_submul(tmp, r1[2], r2[1]);
  mpz_mul(out, r0[0], tmp);
  mpz_mul(tmp, r1[0], r2[2]);
  mpz_submul(tmp, r1[2], r2[0]);
  mpz_submul(out, r0[1], tmp);
  mpz_mul(tmp, r1[0], r2[1]);
  mpz_submul(tmp, r1[1], r2[0]);
  mpz_addmul(out, r0[2], tmp);
}

// out = det of rows a, b, c, d of 4 entries each (Laplace on the first two rows); uses
// scratch slots [first, first + 13).
void det4_z(mpz_t out, mpz_srcptr const* a, mpz_srcptr const* b, mpz_srcptr const* c, mpz_srcptr const* d,
            Scratch& s, int first) {
  static constexpr int J[6] = {0, 0, 0, 1, 1, 2}, K[6] = {1, 2, 3, 2, 3, 3};
  mpz_t* top = s.t + first;       // 6 minors of rows a, b
  mpz_t* bottom = s.t + first + 6;  // 6 minors of rows c, d
  for (int i = 0; i < 6; ++i) {
    mpz_mul(top[i], a[J[i]], b[K[i]]);
    mpz_submul(top[i], a[K[i]], b[J[i]]);
    mpz_mul(bottom[i], c[J[i]], d[K[i]]);
    mpz_submul(bottom[i], c[K[i]], d[J[i]]);
  }
  // det = t01 b23 - t02 b13 + t03 b12 + t12 b03 - t13 b02 + t23 b01
  mpz_mul(out, top[0], bottom[5]);
  mpz_submul(out, top[1], bottom[4]);
  mpz_addmul(out, top[2], bottom[3]);
  mpz_addmul(out, top[3], bottom[2]);
  mpz_submul(out, top[4], bottom[1]);
  mpz_addmul(out, top[5], bottom[0]);
}

}  // namespace

Sign orient2d(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Scratch& s = scratch();
  mpz_srcptr r0[3] = {a.x[u].get_mpz_t(), a.x[v].get_mpz_t(), a.w.get_mpz_t()};
  mpz_srcptr r1[3] = {b.x[u].get_mpz_t(), b.x[v].get_mpz_t(), b.w.get_mpz_t()};
  mpz_srcptr r2[3] = {c.x[u].get_mpz_t(), c.x[v].get_mpz_t(), c.w.get_mpz_t()};
  det3_z(s.t[0], r0, r1, r2, s.t[1]);
  return sign_z(s.t[0]);
}

Sign orient3d(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, const ExactPoint3& d) {
  Scratch& s = scratch();
  const ExactPoint3* p[4] = {&a, &b, &c, &d};
  mpz_srcptr rows[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) rows[i][k] = p[i]->x[k].get_mpz_t();
    rows[i][3] = p[i]->w.get_mpz_t();
  }
  // det[[p, 1]] over rows a, b, c, d equals det[a-d; b-d; c-d]: the opposite of orient3d.
  det4_z(s.t[0], rows[0], rows[1], rows[2], rows[3], s, 1);
  return -sign_z(s.t[0]);
}

Sign incircle(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, const ExactPoint3& d,
              int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Scratch& s = scratch();
  // Rows (x w, y w, x^2 + y^2, w^2): each Cartesian row (x, y, x^2+y^2, 1) scaled by w^2 > 0.
  const ExactPoint3* p[4] = {&a, &b, &c, &d};
  mpz_srcptr rows[4][4];
  for (int i = 0; i < 4; ++i) {
    mpz_t* e = s.t + 20 + 4 * i;
    const mpz_class &x = p[i]->x[u], &y = p[i]->x[v], &w = p[i]->w;
    mpz_mul(e[0], x.get_mpz_t(), w.get_mpz_t());
    mpz_mul(e[1], y.get_mpz_t(), w.get_mpz_t());
    mpz_mul(e[2], x.get_mpz_t(), x.get_mpz_t());
    mpz_addmul(e[2], y.get_mpz_t(), y.get_mpz_t());
    mpz_mul(e[3], w.get_mpz_t(), w.get_mpz_t());
    for (int k = 0; k < 4; ++k) rows[i][k] = e[k];
  }
  det4_z(s.t[0], rows[0], rows[1], rows[2], rows[3], s, 1);
  return sign_z(s.t[0]);
}

Sign compare_coordinate(const ExactPoint3& a, const ExactPoint3& b, int k) {
  Scratch& s = scratch();
  mpz_mul(s.t[0], a.x[k].get_mpz_t(), b.w.get_mpz_t());
  mpz_submul(s.t[0], b.x[k].get_mpz_t(), a.w.get_mpz_t());
  return sign_z(s.t[0]);
}

Sign lexicographic_compare(const ExactPoint3& a, const ExactPoint3& b) {
  for (int k = 0; k < 3; ++k) {
    Sign s = compare_coordinate(a, b, k);
    if (s != Sign::Zero) return s;
  }
  return Sign::Zero;
}

}  // namespace csgeval::kernel

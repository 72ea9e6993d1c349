#include "kernel/predicates.hpp"

#include <cmath>

#include "kernel/expansion.hpp"

namespace csgeval::kernel {

namespace {

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1
// Static error bounds of the double evaluations below (Shewchuk 1997, "error bound A").
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;

// --- exact evaluation with BigFloat: always valid, slower ---

BigFloat det2(const BigFloat& a, const BigFloat& b, const BigFloat& c, const BigFloat& d) {
  return a * d - b * c;
}

// det of rows (r0, r1, r2), each a 3-vector.
BigFloat det3(const BigFloat* r0, const BigFloat* r1, const BigFloat* r2) {
  return r0[0] * det2(r1[1], r1[2], r2[1], r2[2]) - r0[1] * det2(r1[0], r1[2], r2[0], r2[2]) +
         r0[2] * det2(r1[0], r1[1], r2[0], r2[1]);
}

// det of rows (a, b, c, d), each a 4-vector, by Laplace expansion on the first two rows.
BigFloat det4(const BigFloat* a, const BigFloat* b, const BigFloat* c, const BigFloat* d) {
  auto top = [&](int j, int k) { return a[j] * b[k] - a[k] * b[j]; };
  auto bottom = [&](int j, int k) { return c[j] * d[k] - c[k] * d[j]; };
  return top(0, 1) * bottom(2, 3) - top(0, 2) * bottom(1, 3) + top(0, 3) * bottom(1, 2) +
         top(1, 2) * bottom(0, 3) - top(1, 3) * bottom(0, 2) + top(2, 3) * bottom(0, 1);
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

// Shewchuk's form det[a-d; b-d; c-d], whose sign is the opposite of our orient3d.
Sign orient3d_expansion(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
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
  double t1[64], t2[64], t3[64], s12[128], det[192];
  int n1 = term(bd, nbd, cd, ncd, ad[0], nad[0], t1);
  int n2 = term(cd, ncd, ad, nad, bd[0], nbd[0], t2);
  int n3 = term(ad, nad, bd, nbd, cd[0], ncd[0], t3);
  int n12 = expansion_sum(t1, n1, t2, n2, s12);
  int n = expansion_sum(s12, n12, t3, n3, det);
  return -expansion_sign(det, n);
}

bool all_safe(std::initializer_list<double> values) {
  for (double v : values)
    if (!expansion_safe(v)) return false;
  return true;
}

Vec2 project(Vec3 p, int axis) { return {p[(axis + 1) % 3], p[(axis + 2) % 3]}; }

}  // namespace

Sign orient2d(Vec2 a, Vec2 b, Vec2 c) {
  if (!all_safe({a.x, a.y, b.x, b.y, c.x, c.y})) return orient2d_bigfloat(a, b, c);
  double l = (a.x - c.x) * (b.y - c.y);
  double r = (a.y - c.y) * (b.x - c.x);
  double det = l - r;
  double bound = kOrient2dBound * (std::fabs(l) + std::fabs(r));
  if (det > bound) return Sign::Positive;
  if (-det > bound) return Sign::Negative;
  return orient2d_expansion(a, b, c);
}

Sign orient2d(Vec3 a, Vec3 b, Vec3 c, int axis) {
  return orient2d(project(a, axis), project(b, axis), project(c, axis));
}

Sign orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  if (!all_safe({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z}))
    return orient3d_bigfloat(a, b, c, d);
  double adx = a.x - d.x, ady = a.y - d.y, adz = a.z - d.z;
  double bdx = b.x - d.x, bdy = b.y - d.y, bdz = b.z - d.z;
  double cdx = c.x - d.x, cdy = c.y - d.y, cdz = c.z - d.z;
  double bc = bdy * cdz, cb = bdz * cdy, ca = cdy * adz, ac = cdz * ady, ab = ady * bdz, ba = adz * bdy;
  double det = adx * (bc - cb) + bdx * (ca - ac) + cdx * (ab - ba);
  double permanent = (std::fabs(bc) + std::fabs(cb)) * std::fabs(adx) +
                     (std::fabs(ca) + std::fabs(ac)) * std::fabs(bdx) +
                     (std::fabs(ab) + std::fabs(ba)) * std::fabs(cdx);
  double bound = kOrient3dBound * permanent;
  if (det > bound) return Sign::Negative;
  if (-det > bound) return Sign::Positive;
  return orient3d_expansion(a, b, c, d);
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

// --- exact homogeneous points (w > 0 everywhere, so no sign corrections) ---

Sign orient2d(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  BigFloat r0[3] = {a.x[u], a.x[v], a.w};
  BigFloat r1[3] = {b.x[u], b.x[v], b.w};
  BigFloat r2[3] = {c.x[u], c.x[v], c.w};
  return det3(r0, r1, r2).sign();
}

Sign orient3d(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, const ExactPoint3& d) {
  BigFloat r[4][4];
  const ExactPoint3* p[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) r[i][k] = p[i]->x[k];
    r[i][3] = p[i]->w;
  }
  // det[[p, 1]] over rows a, b, c, d equals det[a-d; b-d; c-d]: the opposite of orient3d.
  return -det4(r[0], r[1], r[2], r[3]).sign();
}

Sign incircle(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, const ExactPoint3& d,
              int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  // Rows (x w, y w, x^2 + y^2, w^2): each Cartesian row (x, y, x^2+y^2, 1) scaled by w^2 > 0.
  BigFloat r[4][4];
  const ExactPoint3* p[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i) {
    const BigFloat &x = p[i]->x[u], &y = p[i]->x[v], &w = p[i]->w;
    r[i][0] = x * w;
    r[i][1] = y * w;
    r[i][2] = x * x + y * y;
    r[i][3] = w * w;
  }
  return det4(r[0], r[1], r[2], r[3]).sign();
}

Sign compare_coordinate(const ExactPoint3& a, const ExactPoint3& b, int k) {
  return compare(a.x[k] * b.w, b.x[k] * a.w);
}

Sign lexicographic_compare(const ExactPoint3& a, const ExactPoint3& b) {
  for (int k = 0; k < 3; ++k) {
    Sign s = compare_coordinate(a, b, k);
    if (s != Sign::Zero) return s;
  }
  return Sign::Zero;
}

}  // namespace csgeval::kernel

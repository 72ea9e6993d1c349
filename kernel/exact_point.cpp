#include "kernel/exact_point.hpp"

#include <mpfr.h>

#include <algorithm>
#include <limits>

namespace csgeval::kernel {

ExactPoint3 exact_point(Vec3 p) { return from_homogeneous({BigFloat(p.x), BigFloat(p.y), BigFloat(p.z), BigFloat(1.0)}); }

ExactPoint3 from_homogeneous(const std::array<BigFloat, 4>& h) {
  // Common exponent: the smallest among the nonzero values; shift the others up to it.
  int64_t e = std::numeric_limits<int64_t>::max();
  for (const BigFloat& v : h)
    if (!v.is_zero()) e = std::min(e, v.exponent());
  std::array<mpz_class, 4> z;
  for (int i = 0; i < 4; ++i)
    if (!h[i].is_zero()) mpz_mul_2exp(z[i].get_mpz_t(), h[i].mantissa().get_mpz_t(), mp_bitcnt_t(h[i].exponent() - e));
  return from_integers(std::move(z));
}

ExactPoint3 from_integers(std::array<mpz_class, 4> h) {
  ExactPoint3 p{{std::move(h[0]), std::move(h[1]), std::move(h[2])}, std::move(h[3])};
  mpz_class* out[4] = {&p.x[0], &p.x[1], &p.x[2], &p.w};
  // Remove common factors of two (keeps numbers short), and make w positive.
  mp_bitcnt_t tz = ~mp_bitcnt_t(0);
  for (mpz_class* v : out)
    if (mpz_sgn(v->get_mpz_t()) != 0) tz = std::min(tz, mpz_scan1(v->get_mpz_t(), 0));
  if (tz != ~mp_bitcnt_t(0) && tz > 0)
    for (mpz_class* v : out) mpz_fdiv_q_2exp(v->get_mpz_t(), v->get_mpz_t(), tz);
  if (mpz_sgn(p.w.get_mpz_t()) < 0)
    for (mpz_class* v : out) mpz_neg(v->get_mpz_t(), v->get_mpz_t());
  return p;
}

std::array<mpz_class, 3> integer_vector(const std::array<BigFloat, 3>& v) {
  int64_t e = std::numeric_limits<int64_t>::max();
  for (const BigFloat& c : v)
    if (!c.is_zero()) e = std::min(e, c.exponent());
  std::array<mpz_class, 3> out;
  for (int k = 0; k < 3; ++k)
    if (!v[k].is_zero()) mpz_mul_2exp(out[k].get_mpz_t(), v[k].mantissa().get_mpz_t(), mp_bitcnt_t(v[k].exponent() - e));
  return out;
}

ExactPoint3 translated(const ExactPoint3& p, Vec3 d) {
  // (x + d w) / w with d dyadic: rationals over powers of two, then one common denominator.
  // Rare (point location only), so plain rationals are fine.
  std::array<mpq_class, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = mpq_class(p.x[k]) + mpq_class(d[k]) * mpq_class(p.w);
  mpz_class den = 1;
  for (const mpq_class& v : c) den = lcm(den, mpz_class(v.get_den()));
  ExactPoint3 out;
  for (int k = 0; k < 3; ++k) out.x[k] = c[k].get_num() * (den / c[k].get_den());
  out.w = p.w * den;
  return out;
}

ExactPoint3 centroid(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c) {
  // (a/wa + b/wb + c/wc) / 3 = (a wb wc + b wa wc + c wa wb) / (3 wa wb wc)
  ExactPoint3 m;
  mpz_class bc = b.w * c.w, ac = a.w * c.w, ab = a.w * b.w;
  for (int k = 0; k < 3; ++k) m.x[k] = a.x[k] * bc + b.x[k] * ac + c.x[k] * ab;
  m.w = 3 * a.w * bc;
  return m;
}

ExactPoint3 weighted_point(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& c, unsigned ka, unsigned kb,
                           unsigned kc) {
  ExactPoint3 m;
  const mpz_class bc = b.w * c.w, ac = a.w * c.w, ab = a.w * b.w;
  for (int k = 0; k < 3; ++k) m.x[k] = ka * (a.x[k] * bc) + kb * (b.x[k] * ac) + kc * (c.x[k] * ab);
  m.w = (ka + kb + kc) * (a.w * bc);
  return m;
}

mpq_class coordinate(const ExactPoint3& p, int k) {
  mpq_class q(p.x[k], p.w);
  q.canonicalize();
  return q;
}

IntervalPoint3 interval_point(const ExactPoint3& p) {
  Interval w = to_interval(p.w);
  IntervalPoint3 r;
  for (int k = 0; k < 3; ++k) r.c[k] = to_interval(p.x[k]) / w;
  return r;
}

Vec3 nearest_double(const ExactPoint3& p) {
  auto init = [](mpfr_t v, const mpz_class& z) {
    mpfr_prec_t bits = mpfr_prec_t(mpz_sizeinbase(z.get_mpz_t(), 2));
    mpfr_init2(v, std::max<mpfr_prec_t>(bits, MPFR_PREC_MIN));
    mpfr_set_z(v, z.get_mpz_t(), MPFR_RNDN);  // exact at that precision
  };
  mpfr_t w, x, q;
  init(w, p.w);
  mpfr_init2(q, 53);
  double out[3];
  for (int k = 0; k < 3; ++k) {
    init(x, p.x[k]);
    mpfr_div(q, x, w, MPFR_RNDN);  // one correctly rounded division
    out[k] = mpfr_get_d(q, MPFR_RNDN);
    mpfr_clear(x);
  }
  mpfr_clear(q);
  mpfr_clear(w);
  return {out[0], out[1], out[2]};
}

}  // namespace csgeval::kernel

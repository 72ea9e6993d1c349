#include "kernel/exact_point.hpp"

#include <mpfr.h>

namespace csgeval::kernel {

ExactPoint3 exact_point(Vec3 p) {
  return {{BigFloat(p.x), BigFloat(p.y), BigFloat(p.z)}, BigFloat(1.0)};
}

IntervalPoint3 interval_point(const ExactPoint3& p) {
  Interval w = p.w.to_interval();
  IntervalPoint3 r;
  for (int k = 0; k < 3; ++k) r.c[k] = p.x[k].to_interval() / w;
  return r;
}

void normalize_sign(ExactPoint3& p) {
  if (p.w.sign() == Sign::Negative) {
    for (auto& v : p.x) v = -v;
    p.w = -p.w;
  }
}

namespace {
// An exact copy of a BigFloat in MPFR (precision = the mantissa's bit length).
struct MpfrExact {
  mpfr_t v;
  explicit MpfrExact(const BigFloat& b) {
    mpfr_prec_t bits = mpfr_prec_t(mpz_sizeinbase(b.mantissa().get_mpz_t(), 2));
    mpfr_init2(v, std::max<mpfr_prec_t>(bits, MPFR_PREC_MIN));
    mpfr_set_z_2exp(v, b.mantissa().get_mpz_t(), mpfr_exp_t(b.exponent()), MPFR_RNDN);  // exact
  }
  ~MpfrExact() { mpfr_clear(v); }
  MpfrExact(const MpfrExact&) = delete;
  MpfrExact& operator=(const MpfrExact&) = delete;
};
}  // namespace

Vec3 nearest_double(const ExactPoint3& p) {
  MpfrExact w(p.w);
  mpfr_t q;
  mpfr_init2(q, 53);
  double out[3];
  for (int k = 0; k < 3; ++k) {
    MpfrExact x(p.x[k]);
    // One correctly rounded division; subnormal results need mpfr_subnormalize, but
    // coordinates that small are far below any geometry we meet: round the 53-bit value.
    mpfr_div(q, x.v, w.v, MPFR_RNDN);
    out[k] = mpfr_get_d(q, MPFR_RNDN);
  }
  mpfr_clear(q);
  return {out[0], out[1], out[2]};
}

}  // namespace csgeval::kernel

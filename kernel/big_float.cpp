#include "kernel/big_float.hpp"

#include <cmath>
#include <limits>

namespace csgeval::kernel {

BigFloat::BigFloat(double d) {
  if (d == 0) return;
  int k;
  double f = std::frexp(d, &k);               // d = f * 2^k, 0.5 <= |f| < 1
  double scaled = std::ldexp(f, 53);          // an integer of at most 53 bits
  m_ = scaled;                                // exact: mpz from an integral double
  e_ = int64_t(k) - 53;
  // Drop trailing zero bits so that short values (grid coordinates) stay short.
  mp_bitcnt_t tz = mpz_scan1(m_.get_mpz_t(), 0);
  if (tz > 0) {
    mpz_fdiv_q_2exp(m_.get_mpz_t(), m_.get_mpz_t(), tz);
    e_ += int64_t(tz);
  }
}

// Align both mantissas to the smaller exponent.
static void aligned(const mpz_class& am, int64_t ae, const mpz_class& bm, int64_t be, mpz_class& a_out,
                    mpz_class& b_out, int64_t& e) {
  e = std::min(ae, be);
  mpz_mul_2exp(a_out.get_mpz_t(), am.get_mpz_t(), mp_bitcnt_t(ae - e));
  mpz_mul_2exp(b_out.get_mpz_t(), bm.get_mpz_t(), mp_bitcnt_t(be - e));
}

BigFloat operator+(const BigFloat& a, const BigFloat& b) {
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  if (a.e_ == b.e_) return BigFloat(a.m_ + b.m_, a.e_);
  mpz_class x, y;
  int64_t e;
  aligned(a.m_, a.e_, b.m_, b.e_, x, y, e);
  return BigFloat(x + y, e);
}

BigFloat operator-(const BigFloat& a, const BigFloat& b) {
  if (b.is_zero()) return a;
  if (a.is_zero()) return -b;
  if (a.e_ == b.e_) return BigFloat(a.m_ - b.m_, a.e_);
  mpz_class x, y;
  int64_t e;
  aligned(a.m_, a.e_, b.m_, b.e_, x, y, e);
  return BigFloat(x - y, e);
}

BigFloat operator*(const BigFloat& a, const BigFloat& b) {
  if (a.is_zero() || b.is_zero()) return BigFloat();
  return BigFloat(a.m_ * b.m_, a.e_ + b.e_);
}

BigFloat BigFloat::operator-() const { return BigFloat(-m_, e_); }

Interval BigFloat::to_interval() const { return dyadic_interval(m_, e_); }

Interval dyadic_interval(const mpz_class& m, int64_t e) {
  if (mpz_sgn(m.get_mpz_t()) == 0) return Interval(0.0);
  long exp2;
  // |d| in [0.5, 1), truncated toward zero: |value| in [|d|, |d| + 2^-53] * 2^(exp2 + e).
  double d = mpz_get_d_2exp(&exp2, m.get_mpz_t());
  double mag = std::fabs(d);
  int64_t total = int64_t(exp2) + e;
  constexpr int64_t kLimit = 1 << 20;  // far outside double's range; keeps ldexp's int safe
  total = std::max(-kLimit, std::min(kLimit, total));
  double lo = std::ldexp(mag, int(total));
  double hi = std::ldexp(mag + 0x1p-53, int(total));
  // ldexp rounds when the result is subnormal: widen by the subnormal ulp.
  if (lo < std::numeric_limits<double>::min()) lo = std::max(0.0, lo - 0x1p-1074);
  if (hi < std::numeric_limits<double>::min()) hi = hi + 0x1p-1074;
  // Beyond the largest double the lower bound is the largest double.
  if (lo == INFINITY) lo = std::numeric_limits<double>::max();
  return d > 0 ? Interval(lo, hi) : Interval(-hi, -lo);
}

mpq_class BigFloat::to_mpq() const {
  mpq_class q(m_);
  if (e_ >= 0)
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), mp_bitcnt_t(e_));
  else
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), mp_bitcnt_t(-e_));
  return q;
}

}  // namespace csgeval::kernel

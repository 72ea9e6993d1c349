// An exact dyadic number m * 2^e with an arbitrary-precision integer mantissa (GMP). Sums,
// differences and products of doubles are dyadic, so every construction and predicate of the
// kernel stays exact without division (Lévy 2.4.2, "multiprecision floating-point").
#pragma once

#include <gmpxx.h>

#include <cstdint>

#include "kernel/interval.hpp"
#include "kernel/sign.hpp"

namespace csgeval::kernel {

// The tightest double interval around m * 2^exponent (bounds may be 0 or the largest double
// when out of range, never wrong).
Interval dyadic_interval(const mpz_class& m, int64_t exponent);
inline Interval to_interval(const mpz_class& m) { return dyadic_interval(m, 0); }

class BigFloat {
 public:
  BigFloat() = default;  // zero
  explicit BigFloat(double d);  // exact; precondition: d is finite

  friend BigFloat operator+(const BigFloat& a, const BigFloat& b);
  friend BigFloat operator-(const BigFloat& a, const BigFloat& b);
  friend BigFloat operator*(const BigFloat& a, const BigFloat& b);
  BigFloat operator-() const;
  BigFloat& operator+=(const BigFloat& b) { return *this = *this + b; }
  BigFloat& operator-=(const BigFloat& b) { return *this = *this - b; }
  BigFloat& operator*=(const BigFloat& b) { return *this = *this * b; }

  Sign sign() const { return Sign(mpz_sgn(m_.get_mpz_t())); }
  bool is_zero() const { return mpz_sgn(m_.get_mpz_t()) == 0; }
  // The tightest double interval around the value (bounds may be +-inf or 0 when out of range).
  Interval to_interval() const;
  // The value as an exact rational (for tests and oracles).
  mpq_class to_mpq() const;

  const mpz_class& mantissa() const { return m_; }
  int64_t exponent() const { return e_; }

  friend Sign compare(const BigFloat& a, const BigFloat& b) { return (a - b).sign(); }

 private:
  BigFloat(mpz_class m, int64_t e) : m_(std::move(m)), e_(e) {}
  mpz_class m_;
  int64_t e_ = 0;
};

}  // namespace csgeval::kernel

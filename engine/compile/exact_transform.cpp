#include "engine/compile/exact_transform.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/expansion.hpp"

namespace csgeval::compile {

using kernel::BigFloat;

ExactAffine::ExactAffine() {
  for (int i = 0; i < 3; ++i) m_[i][i] = BigFloat(1.0);
}

ExactAffine::ExactAffine(const geometry::Matrix4& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) m_[i][j] = BigFloat(m[i][j]);
}

ExactAffine ExactAffine::then(const ExactAffine& outer) const {
  ExactAffine r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      BigFloat s = j == 3 ? outer.m_[i][3] : BigFloat();
      for (int k = 0; k < 3; ++k) s += outer.m_[i][k] * m_[k][j];
      r.m_[i][j] = std::move(s);
    }
  return r;
}

double nearest_double(const BigFloat& x) {
  const kernel::Interval iv = x.to_interval();
  if (iv.lo == iv.hi) return iv.lo;
  const kernel::Sign c = compare(x - BigFloat(iv.lo), BigFloat(iv.hi) - x);
  if (c == kernel::Sign::Negative) return iv.lo;
  if (c == kernel::Sign::Positive) return iv.hi;
  // A tie: the one with an even last bit.
  int e;
  const double f = std::frexp(iv.lo, &e);
  return std::fmod(std::ldexp(f, 53), 2.0) == 0 ? iv.lo : iv.hi;
}

Vec3 ExactAffine::apply(const Vec3& v) const {
  const BigFloat p[3] = {BigFloat(v.x), BigFloat(v.y), BigFloat(v.z)};
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    BigFloat s = m_[i][3];
    for (int k = 0; k < 3; ++k)
      if (!m_[i][k].is_zero() && !p[k].is_zero()) s += m_[i][k] * p[k];
    out[i] = nearest_double(s);
  }
  return out;
}

kernel::Sign ExactAffine::determinant_sign() const {
  const auto& a = m_;
  const BigFloat det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return det.sign();
}

namespace {

using kernel::two_product;  // error-free while nothing under- or overflows (checked below)
using kernel::two_sum;

constexpr double kTiny = 0x1p-900;  // below it a product or a sum's error may be inexact (underflow)
constexpr double kHuge = 0x1p+900;  // above it a sum may overflow
constexpr double kRounding = 0x1p-52;  // a bound on one operation's relative rounding error

// |x| when it is safely inside the normal range (or zero), else infinity: every bound below then
// fails and the exact path is taken.
inline double checked(double x) {
  const double a = std::fabs(x);
  return (a == 0 || (a > kTiny && a < kHuge)) ? a : INFINITY;
}

}  // namespace

RoundedImage::RoundedImage(const ExactAffine& t) : exact_(t) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      const BigFloat& x = t.entry(i, j);
      Entry& e = m_[i][j];
      e.hi = nearest_double(x);
      const BigFloat rest = x - BigFloat(e.hi);
      e.lo = nearest_double(rest);
      const kernel::Interval left = (rest - BigFloat(e.lo)).to_interval();
      e.err = std::max(std::fabs(left.lo), std::fabs(left.hi));
      if (!std::isfinite(e.hi) || !std::isfinite(e.lo) || !std::isfinite(e.err)) e.err = INFINITY;
    }
}

Vec3 RoundedImage::operator()(const Vec3& v) const {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const Entry& t = m_[i][3];
    // sh + sl accumulates the components exactly but for sl's own roundings; `bound` holds
    // every error (the entries' truncation, lo * p's rounding, sl's roundings).
    double sh = t.hi, sl = t.lo, bound = t.err;
    double size = checked(t.hi) + checked(t.lo);
    auto add = [&](double x) {
      double s, e;
      two_sum(sh, x, s, e);
      sh = s;
      sl += e;
      size += checked(x);
      bound += checked(sl) * kRounding;
    };
    for (int k = 0; k < 3; ++k) {
      const Entry& m = m_[i][k];
      const double p = v[k];
      if (p == 0 || (m.hi == 0 && m.lo == 0 && m.err == 0)) continue;
      double ph, pl;
      two_product(m.hi, p, ph, pl);
      if (m.hi != 0 && checked(ph) == 0) return exact_.apply(v);  // underflow
      const double q = m.lo * p;
      if (m.lo != 0 && checked(q) == 0) return exact_.apply(v);
      bound += checked(q) * kRounding + m.err * checked(p) * (1 + kRounding);
      add(ph);
      add(pl);
      add(q);
    }
    // The exact value lies within `bound` of sh + sl = r + d (exactly); r is the nearest double
    // when that whole range lies strictly within half an ulp of r on either side.
    double r, d;
    two_sum(sh, sl, r, d);
    // (`bound` sums a dozen terms, each addition rounding by at most kRounding / 2 relative.)
    const double slack = (std::fabs(d) + bound * (1 + 16 * kRounding)) * (1 + 4 * kRounding);
    const double below = r - std::nextafter(r, -INFINITY), above = std::nextafter(r, INFINITY) - r;
    const bool decided = std::isfinite(size) && size < kHuge && r != 0 && std::fabs(r) > kTiny &&
                         slack < 0.5 * std::min(below, above);
    const bool exactly_zero = r == 0 && d == 0 && bound == 0 && std::isfinite(size);
    if (!decided && !exactly_zero) return exact_.apply(v);
    out[i] = exactly_zero ? 0.0 : r;  // (+0, as the exact path gives)
  }
  return out;
}

void apply(const ExactAffine& t, TriangleMesh& mesh) {
  const RoundedImage image(t);
  for (Vec3& v : mesh.vertices) v = image(v);
  if (t.determinant_sign() == kernel::Sign::Negative)
    for (Triangle& tri : mesh.triangles) std::swap(tri[1], tri[2]);
}

}  // namespace csgeval::compile

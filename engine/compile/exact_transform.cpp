#include "engine/compile/exact_transform.hpp"

#include <cmath>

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

void apply(const ExactAffine& t, TriangleMesh& mesh) {
  for (Vec3& v : mesh.vertices) v = t.apply(v);
  if (t.determinant_sign() == kernel::Sign::Negative)
    for (Triangle& tri : mesh.triangles) std::swap(tri[1], tri[2]);
}

}  // namespace csgeval::compile

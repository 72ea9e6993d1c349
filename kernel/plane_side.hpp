// orient3d(a, b, c, q) for many points q against one fixed plane through a, b, c: the plane's
// normal n = (b-a) x (c-a) is computed once in doubles, and each query costs one dot product
// n . (q-a) with a semi-static error bound, then the exact orient3d when the bound cannot tell.
// The sign is always exact; the double value n . (q-a) comes out too, as an estimate of the
// (unnormalised) distance of q from the plane, to rank points by it (convex hulls).
//
// Error bound (Shewchuk-style forward analysis). With U = b-a, V = c-a, W = q-a exact and every
// double operation rounding to nearest (relative error eps = 2^-53):
//   |n_i - N_i| <= ((1+eps)^4 - 1) P_i,  P_i = |U_j V_k| + |U_k V_j|,
//   |fl(n . w) - N . W| <= (8 eps + 30 eps^2) sum_i P_i |W_i|,
// and the computed weights P_i, |w_i| and their dot product S underestimate the exact sum by at
// most a factor (1 - 8 eps). So |det| > 9 eps S (+ an absolute term for products that underflow
// in the dot products) certifies the sign. The analysis needs the normal's own products free of
// underflow and overflow: every component of U and V is zero or of magnitude in [2^-480, 2^480]
// (any real model's coordinates); a plane outside that range keeps infinite weights, so that its
// filter never decides and every query is exact. A query whose products overflow gets an
// infinite or NaN bound and is exact too.
// A plane perpendicular to an axis (a, b, c share coordinate k: cube faces, cylinder caps, the
// rings of a snapped sphere) decides every query exactly and at once, zero included:
// orient3d = N_k (q_k - a_k), and the sign of N_k is orient2d(a, b, c) dropping k.
#pragma once

#include <cmath>
#include <optional>

#include "kernel/predicates.hpp"

namespace csgeval::kernel {

class PlaneSide {
 public:
  PlaneSide() = default;
  PlaneSide(Vec3 a, Vec3 b, Vec3 c) : a_(a) {
    const Vec3 u = b - a, v = c - a;
    normal_ = cross(u, v);
    weight_ = {std::fabs(u.y * v.z) + std::fabs(u.z * v.y), std::fabs(u.z * v.x) + std::fabs(u.x * v.z),
               std::fabs(u.x * v.y) + std::fabs(u.y * v.x)};
    for (double d : {u.x, u.y, u.z, v.x, v.y, v.z})
      if (d != 0 && !(std::fabs(d) >= 0x1p-480 && std::fabs(d) <= 0x1p480)) weight_ = {INFINITY, INFINITY, INFINITY};
    for (int k = 0; k < 3; ++k)
      if (a[k] == b[k] && a[k] == c[k]) {
        axis_sign_ = orient2d(a, b, c, k);
        if (axis_sign_ != Sign::Zero) axis_ = int8_t(k);
      }
  }

  // The sign of orient3d(a, b, c, q) when this certifies it, else nullopt (then call orient3d).
  // `estimate` receives n . (q-a) in doubles either way.
  std::optional<Sign> filtered(Vec3 q, double& estimate) const {
    const Vec3 w = q - a_;
    estimate = normal_.x * w.x + normal_.y * w.y + normal_.z * w.z;
    if (axis_ >= 0) return axis_sign_ * (q[axis_] > a_[axis_] ? Sign::Positive : q[axis_] < a_[axis_] ? Sign::Negative : Sign::Zero);
    const double s = weight_.x * std::fabs(w.x) + weight_.y * std::fabs(w.y) + weight_.z * std::fabs(w.z);
    const double bound = kRelative * s + 0x1p-1070;
    if (estimate > bound) return Sign::Positive;
    if (-estimate > bound) return Sign::Negative;
    return std::nullopt;
  }

  // orient3d(a, b, c, q), exact; b and c are the plane's other two points as constructed.
  Sign side(Vec3 b, Vec3 c, Vec3 q, double& estimate) const {
    const std::optional<Sign> s = filtered(q, estimate);
    return s ? *s : orient3d(a_, b, c, q);
  }

 private:
  static constexpr double kRelative = 9.0 * detail::kEpsilon;
  Vec3 a_, normal_, weight_;
  int8_t axis_ = -1;  // the axis the plane is perpendicular to, if its points show it
  Sign axis_sign_ = Sign::Zero;
};

}  // namespace csgeval::kernel

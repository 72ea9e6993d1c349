// Points inside an arrangement face for classifying it, and its plane's side test, shared by
// the classifications of culled arrangements (patch_classification.hpp, triangle_cull.hpp).
#pragma once

#include <array>

#include "engine/arrangement/arrangement.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

// Barycentric weights of the points tried in a face, no three of them on a line.
constexpr std::array<std::array<unsigned, 3>, 10> kFacePointWeights{
    {{1, 1, 1}, {1, 1, 2}, {1, 2, 1}, {2, 1, 1}, {1, 2, 4}, {4, 1, 2}, {2, 4, 1}, {1, 3, 6}, {6, 1, 3}, {3, 6, 1}}};

// A face's plane side test, exact where its vertices' boxes cannot tell (their exact
// coordinates are cached in the lazy points, which the threads classifying patches share).
class FaceExact {
 public:
  FaceExact(const Arrangement& arr, const ArrangementFace& f) : arr_(arr), f_(f) {}
  const kernel::ExactPoint3& vertex(int k) const { return arr_.vertices[f_.v[k]].exact(); }
  // The side of point p (exact coordinates made only when the boxes cannot tell).
  kernel::Sign side(Vec3 p) {
    const LazyPoint &a = arr_.vertices[f_.v[0]], &b = arr_.vertices[f_.v[1]], &c = arr_.vertices[f_.v[2]];
    const kernel::Sign s = kernel::orient3d(a.box(), b.box(), c.box(), kernel::interval_point(p));
    if (s != kernel::Sign::Zero) return s;
    return kernel::orient3d(vertex(0), vertex(1), vertex(2), kernel::exact_point(p));
  }

 private:
  const Arrangement& arr_;
  const ArrangementFace& f_;
};

// The box of the face point of barycentric weights w.
inline kernel::IntervalPoint3 face_point_box(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c,
                                             const std::array<unsigned, 3>& w) {
  kernel::IntervalPoint3 q;
  const kernel::Interval total(double(w[0] + w[1] + w[2]));
  for (int k = 0; k < 3; ++k)
    q.c[k] = (kernel::Interval(double(w[0])) * a.box().c[k] + kernel::Interval(double(w[1])) * b.box().c[k] +
              kernel::Interval(double(w[2])) * c.box().c[k]) /
             total;
  return q;
}

}  // namespace csgeval::arrangement

#include "engine/arrangement/point_key.hpp"

#include <algorithm>
#include <utility>

#include "kernel/constructions.hpp"

namespace csgeval::arrangement {

PointKey vertex_key(uint32_t v) {
  PointKey k;
  k.kind = PointKind::Vertex;
  k.id[0] = v;
  return k;
}

PointKey edge_plane_key(uint32_t e0, uint32_t e1, uint32_t triangle) {
  PointKey k;
  k.kind = PointKind::EdgePlane;
  k.id[0] = std::min(e0, e1);
  k.id[1] = std::max(e0, e1);
  k.id[2] = triangle;
  return k;
}

PointKey coplanar_edges_key(uint32_t a0, uint32_t a1, uint32_t b0, uint32_t b1, int axis) {
  std::pair<uint32_t, uint32_t> a{std::min(a0, a1), std::max(a0, a1)}, b{std::min(b0, b1), std::max(b0, b1)};
  if (b < a) std::swap(a, b);
  PointKey k;
  k.kind = PointKind::CoplanarEdges;
  k.axis = uint8_t(axis);
  k.id[0] = a.first;
  k.id[1] = a.second;
  k.id[2] = b.first;
  k.id[3] = b.second;
  return k;
}

PointKey three_planes_key(uint32_t t0, uint32_t t1, uint32_t t2) {
  uint32_t t[3] = {t0, t1, t2};
  std::sort(t, t + 3);
  PointKey k;
  k.kind = PointKind::ThreePlanes;
  k.id[0] = t[0];
  k.id[1] = t[1];
  k.id[2] = t[2];
  return k;
}

namespace {
template <class Result, class Vertex, class EdgePlane, class CoplanarEdges, class ThreePlanes>
Result construct(const PointKey& k, const Soup& s, Vertex vertex, EdgePlane edge_plane,
                 CoplanarEdges coplanar_edges, ThreePlanes three_planes) {
  auto P = [&](uint32_t v) { return s.point(v); };
  switch (k.kind) {
    case PointKind::Vertex:
      return vertex(P(k.id[0]));
    case PointKind::EdgePlane:
      return edge_plane(P(k.id[0]), P(k.id[1]), s.corner(k.id[2], 0), s.corner(k.id[2], 1), s.corner(k.id[2], 2));
    case PointKind::CoplanarEdges:
      return coplanar_edges(P(k.id[0]), P(k.id[1]), P(k.id[2]), P(k.id[3]), int(k.axis));
    case PointKind::ThreePlanes: {
      Vec3 a[3], b[3], c[3];
      for (int i = 0; i < 3; ++i) {
        a[i] = s.corner(k.id[0], i);
        b[i] = s.corner(k.id[1], i);
        c[i] = s.corner(k.id[2], i);
      }
      return three_planes(a, b, c);
    }
  }
  return vertex(Vec3{});
}
}  // namespace

kernel::IntervalPoint3 interval_of(const PointKey& key, const Soup& soup) {
  using R = kernel::IntervalPoint3;
  return construct<R>(
      key, soup, [](Vec3 p) { return kernel::interval_point(p); }, kernel::segment_plane_interval,
      kernel::coplanar_lines_interval,
      [](const Vec3(&a)[3], const Vec3(&b)[3], const Vec3(&c)[3]) { return kernel::three_planes_interval(a, b, c); });
}

kernel::ExactPoint3 exact_of(const PointKey& key, const Soup& soup) {
  using R = kernel::ExactPoint3;
  return construct<R>(
      key, soup, [](Vec3 p) { return kernel::exact_point(p); }, kernel::segment_plane_exact,
      kernel::coplanar_lines_exact,
      [](const Vec3(&a)[3], const Vec3(&b)[3], const Vec3(&c)[3]) { return kernel::three_planes_exact(a, b, c); });
}

}  // namespace csgeval::arrangement

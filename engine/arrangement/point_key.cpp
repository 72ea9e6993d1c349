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

// The axis triangle t's plane is perpendicular to (its corners share that coordinate, which
// goes to `value`), or -1. A non-degenerate triangle shares at most one.
int perpendicular_axis(const Soup& s, uint32_t t, double& value) {
  const Vec3 a = s.corner(t, 0), b = s.corner(t, 1), c = s.corner(t, 2);
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k] && a[k] == c[k]) {
      value = a[k];
      return k;
    }
  return -1;
}

// Takes coordinate k = value into the known ones.
void know(unsigned& mask, Vec3& values, int k, double value) {
  mask |= 1u << k;
  values[k] = value;
}

// Takes the coordinates along which the edge between input vertices a and b is constant.
void know_edge(const Soup& s, uint32_t a, uint32_t b, unsigned& mask, Vec3& values) {
  const Vec3 p = s.point(a), q = s.point(b);
  for (int k = 0; k < 3; ++k)
    if (p[k] == q[k]) know(mask, values, k, p[k]);
}

}  // namespace

unsigned double_coordinates(const PointKey& k, const Soup& s, Vec3& values) {
  unsigned mask = 0;
  switch (k.kind) {
    case PointKind::Vertex:
      values = s.point(k.id[0]);
      return 7;
    case PointKind::EdgePlane: {
      // On the edge, every coordinate its ends share; on the plane, the one its corners share.
      know_edge(s, k.id[0], k.id[1], mask, values);
      double value;
      if (const int axis = perpendicular_axis(s, k.id[2], value); axis >= 0) know(mask, values, axis, value);
      return mask;
    }
    case PointKind::CoplanarEdges: {
      // The crossing of two coplanar lines lies on both: every coordinate either edge's ends share.
      know_edge(s, k.id[0], k.id[1], mask, values);
      know_edge(s, k.id[2], k.id[3], mask, values);
      return mask;
    }
    case PointKind::ThreePlanes: {
      // On each plane, the coordinate its corners share.
      for (int i = 0; i < 3; ++i) {
        double value;
        if (const int axis = perpendicular_axis(s, k.id[i], value); axis >= 0) know(mask, values, axis, value);
      }
      return mask;
    }
  }
  return 0;
}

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

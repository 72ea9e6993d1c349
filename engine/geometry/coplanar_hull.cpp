// The hull of coplanar points as CGAL 5.5's convex_hull_3 builds it into a polygon mesh
// (convex_hull_3.h, coplanar_3_hull and copy_ch2_to_face_graph), which OpenSCAD 2021.01 writes
// as it is: a single-sided polygon, not a closed solid.
//  - The projection: xy when the three seed points are not collinear there (the plane is not
//    vertical), else yz, else xz; CGAL's Projection_traits_xz_3 orders the coordinates (x, z).
//  - The polygon: convex_hull_points_2 in that projection, the strict hull (no point on an edge),
//    counter-clockwise there, from the lexicographically smallest point.
//  - The triangles: Euler::split_face from the polygon's first halfedge leaves
//    (h0 h1 h2), (h0 h2 h3), ..., (h0 h_{k-3} h_{k-2}) and last (h_{k-2} h_{k-1} h0); a
//    triangle (k = 3) stays (h0 h1 h2).
#include <algorithm>
#include <vector>

#include "engine/geometry/exact_hull_3d.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::geometry {
namespace {

using kernel::Sign;

// The two coordinates CGAL's projection traits use, in their order.
struct Projection {
  int u, v;
  Vec2 operator()(const Vec3& p) const { return {p[u], p[v]}; }
};

Projection projection_of(Vec3 a, Vec3 b, Vec3 c) {
  for (Projection pr : {Projection{0, 1}, Projection{1, 2}, Projection{0, 2}})
    if (kernel::orient2d(pr(a), pr(b), pr(c)) != Sign::Zero) return pr;
  return {0, 2};  // unreachable for non-collinear a, b, c
}

}  // namespace

TriangleMesh coplanar_hull(std::span<const Vec3> points, Vec3 a, Vec3 b, Vec3 c) {
  const Projection pr = projection_of(a, b, c);
  // Distinct points of the plane project to distinct points, so a lexicographic sort on the
  // projected coordinates orders them as CGAL's less_xy_2 does.
  std::vector<Vec2> p;
  p.reserve(points.size());
  for (const Vec3& q : points) p.push_back(pr(q));
  std::vector<uint32_t> order(p.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto less = [&](uint32_t i, uint32_t j) { return p[i].x < p[j].x || (p[i].x == p[j].x && p[i].y < p[j].y); };
  std::sort(order.begin(), order.end(), less);
  order.erase(std::unique(order.begin(), order.end(), [&](uint32_t i, uint32_t j) { return p[i] == p[j]; }), order.end());
  // Andrew's monotone chain: lower chain left to right, upper chain back; collinear points go.
  std::vector<uint32_t> hull;
  auto add = [&](uint32_t i, size_t floor) {
    while (hull.size() >= floor + 2 && kernel::orient2d(p[hull[hull.size() - 2]], p[hull.back()], p[i]) != Sign::Positive)
      hull.pop_back();
    hull.push_back(i);
  };
  for (uint32_t i : order) add(i, 0);
  const size_t lower = hull.size() - 1;
  for (size_t k = order.size() - 1; k-- > 0;) add(order[k], lower);
  hull.pop_back();  // the first point again
  TriangleMesh m;
  const uint32_t k = uint32_t(hull.size());
  if (k < 3) return m;
  for (uint32_t i : hull) m.vertices.push_back(points[i]);
  if (k == 3) {
    m.triangles.push_back({0, 1, 2});  // the polygon itself, from its first halfedge
    return m;
  }
  for (uint32_t i = 1; i + 2 < k; ++i) m.triangles.push_back({0, i, i + 1});
  m.triangles.push_back({k - 2, k - 1, 0});
  return m;
}

}  // namespace csgeval::geometry

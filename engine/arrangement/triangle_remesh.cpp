#include "engine/arrangement/triangle_remesh.hpp"

#include <algorithm>
#include <unordered_map>

#include "engine/arrangement/cdt.hpp"
#include "engine/arrangement/lazy_point.hpp"
#include "engine/arrangement/triangle_intersection.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// The CDT's oracle for one triangle: its points as lazy points in the triangle's dominant
// projection, mirrored when the triangle is clockwise there so that it is counter-clockwise.
class TriangleGeometry {
 public:
  TriangleGeometry(const Soup& soup, uint32_t triangle) : soup_(soup), triangle_(triangle) {
    Vec3 a = soup.corner(triangle, 0), b = soup.corner(triangle, 1), c = soup.corner(triangle, 2);
    axis_ = dominant_axis(a, b, c);
    mirror_ = projected_orientation(a, b, c, axis_) > 0 ? Sign::Positive : Sign::Negative;
  }

  int add_point(const PointKey& key) {
    points_.emplace_back(key, soup_);
    return int(points_.size()) - 1;
  }
  int add_constraint(Support s) {
    supports_.push_back(s);
    return int(supports_.size()) - 1;
  }
  const PointKey& key(int p) const { return points_[p].key(); }

  Sign orient2d(int a, int b, int c) const {
    return mirror_ * arrangement::orient2d(points_[a], points_[b], points_[c], axis_);
  }

  // Delaunay with Simulation of Simplicity (Lévy 2.4): each point's lifted coordinate is
  // raised by eps^rank, rank = position in the global lexicographic order of points. When the
  // exact test is zero, the first nonzero coefficient, in increasing rank, decides; the
  // coefficient of row r of det[(u, v, u^2+v^2, 1)] is (-1)^r orient2d(the other three rows).
  Sign incircle(int a, int b, int c, int d) const {
    Sign s = arrangement::incircle(points_[a], points_[b], points_[c], points_[d], axis_);
    if (s != Sign::Zero) return mirror_ * s;
    int rows[4] = {a, b, c, d};
    int order[4] = {0, 1, 2, 3};
    std::sort(order, order + 4, [&](int x, int y) {
      return lexicographic_compare(points_[rows[x]], points_[rows[y]]) == Sign::Negative;
    });
    for (int r : order) {
      int others[3], n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != r) others[n++] = rows[i];
      Sign m = orient2d(others[0], others[1], others[2]);
      if (m != Sign::Zero) return r % 2 == 0 ? m : -m;
    }
    throw CdtError("incircle of four collinear points");
  }

  // Where constraints c1 and c2 cross: the intersection of their supports with this
  // triangle's plane, constructed from input data only.
  int crossing(int c1, int c2) {
    const Support &s = supports_[c1], &t = supports_[c2];
    using K = Support::Kind;
    PointKey key;
    if (s.kind == K::Plane && t.kind == K::Plane)
      key = three_planes_key(triangle_, s.a, t.a);
    else if (s.kind == K::Line && t.kind == K::Plane)
      key = edge_plane_key(s.a, s.b, t.a);
    else if (s.kind == K::Plane && t.kind == K::Line)
      key = edge_plane_key(t.a, t.b, s.a);
    else
      key = coplanar_edges_key(s.a, s.b, t.a, t.b, axis_);
    return add_point(key);
  }

 private:
  const Soup& soup_;
  uint32_t triangle_;
  int axis_;
  Sign mirror_;
  std::vector<LazyPoint> points_;
  std::vector<Support> supports_;
};

}  // namespace

RemeshOutput remesh_triangle(const Soup& soup, const RemeshInput& input) {
  const SoupTriangle& tri = soup.triangles[input.triangle];
  TriangleGeometry geometry(soup, input.triangle);
  std::unordered_map<PointKey, int, PointKeyHash> vertex_of;  // key -> CDT vertex
  for (int k = 0; k < 3; ++k) vertex_of[vertex_key(tri.v[k])] = geometry.add_point(vertex_key(tri.v[k]));
  for (int k = 0; k < 3; ++k)
    geometry.add_constraint({Support::Kind::Line, tri.v[(k + 1) % 3], tri.v[(k + 2) % 3]});
  ConstrainedDelaunay<TriangleGeometry> cdt(geometry, 0, 1, 2, 0, 1, 2);

  auto vertex_for = [&](const PointKey& key) {
    auto it = vertex_of.find(key);
    if (it != vertex_of.end()) return it->second;
    int v = cdt.insert_point(geometry.add_point(key));
    vertex_of.emplace(key, v);
    return v;
  };
  for (const PointKey& p : input.points) vertex_for(p);
  for (const ConstraintSegment& s : input.segments) {
    int a = vertex_for(s.from), b = vertex_for(s.to);
    if (a == b) continue;
    cdt.insert_constraint(a, b, geometry.add_constraint(s.support));
  }

  // Compact the vertices actually used (a point equal to an earlier one is not a vertex).
  RemeshOutput out;
  std::unordered_map<int, uint32_t> compact;
  for (const auto& t : cdt.triangles()) {
    std::array<uint32_t, 3> tri_out;
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = compact.emplace(t.v[k], uint32_t(out.vertices.size()));
      if (fresh) out.vertices.push_back(geometry.key(t.v[k]));
      tri_out[k] = it->second;
    }
    out.triangles.push_back(tri_out);
  }
  return out;
}

}  // namespace csgeval::arrangement

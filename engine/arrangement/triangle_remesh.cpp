#include "engine/arrangement/triangle_remesh.hpp"

#include <algorithm>
#include <unordered_map>

#include "engine/arrangement/cdt.hpp"
#include "engine/arrangement/planar_oracle.hpp"
#include "engine/arrangement/triangle_intersection.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// The CDT's oracle for one input triangle: its plane's predicates, and the construction of
// the point where two constraints cross.
class TriangleGeometry : public PlanarOracle {
 public:
  TriangleGeometry(const Soup& soup, uint32_t triangle)
      : PlanarOracle(axis_of(soup, triangle), mirror_of(soup, triangle)), soup_(soup), triangle_(triangle) {}

  int add_point(const PointKey& key) { return add(LazyPoint(key, soup_)); }
  int add_constraint(Support s) {
    supports_.push_back(s);
    return int(supports_.size()) - 1;
  }
  const PointKey& key(int p) const { return point(p).key(); }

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
      key = coplanar_edges_key(s.a, s.b, t.a, t.b, axis());
    return add_point(key);
  }

 private:
  static int axis_of(const Soup& soup, uint32_t t) {
    return dominant_axis(soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2));
  }
  static Sign mirror_of(const Soup& soup, uint32_t t) {
    return projected_orientation(soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2), axis_of(soup, t)) > 0
               ? Sign::Positive
               : Sign::Negative;
  }
  const Soup& soup_;
  uint32_t triangle_;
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

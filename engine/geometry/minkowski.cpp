// 3D minkowski as OpenSCAD 2021.01's CGALUtils::applyMinkowski: each operand through CGAL's
// polyhedron builder (grid-snapped), convex operands used whole, pairwise hulls of point sums.
// Non-convex operands need a convex decomposition (CGAL Nef); not supported yet.
#include "engine/geometry/geometry.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/geometry/node_support.hpp"

namespace csgeval::geometry {

bool hull_3d_strict(const std::vector<Vec3>& points, PolySet& result);

namespace {

// The vertex list CGAL_Build_PolySet produces: each polygon's vertices in reverse order, snapped,
// in order of first appearance.
std::vector<Vec3> builder_vertices(const PolySet& ps) {
  Grid3 grid;
  std::vector<Vec3> verts;
  for (size_t i = 0; i < ps.polygon_count(); ++i) {
    auto poly = ps.polygon(i);
    for (size_t k = poly.size(); k-- > 0;) {
      Vec3 v = poly[k];
      const size_t idx = size_t(grid.align(v));
      if (idx == verts.size()) verts.push_back(v);
    }
  }
  return verts;
}

}  // namespace

PolySet minkowski_3d_node(const parser::Node& node, const Context& ctx) {
  std::vector<PolySet> kids;
  for (PolySet& k : children_3d(node, ctx))
    if (!k.empty()) kids.push_back(std::move(k));
  if (kids.empty()) return PolySet{};
  if (kids.size() == 1) return std::move(kids[0]);
  PolySet acc = std::move(kids[0]);
  for (size_t c = 1; c < kids.size(); ++c) {
    const PolySet* operands[2] = {&acc, &kids[c]};
    std::vector<Vec3> points[2];
    for (int i = 0; i < 2; ++i) {
      const PolySet& ps = *operands[i];
      // PolySet::is_convex() on the untessellated polygons (OpenSCAD does not tessellate here).
      if (!is_convex(ps))
        throw ctx.error(node, "minkowski(): a non-convex operand needs a convex decomposition; not supported yet");
      points[i] = builder_vertices(ps);
    }
    std::vector<Vec3> sum;
    sum.reserve(points[0].size() * points[1].size());
    for (const Vec3& a : points[0])
      for (const Vec3& b : points[1]) sum.push_back(a + b);
    PolySet part;
    if (!hull_3d_strict(sum, part)) part = PolySet{};
    part.convex = Convexity::kConvex;
    acc = std::move(part);
  }
  const Arguments a(node, ctx, {"convexity"});
  acc.convexity = int(a.number("convexity", 0));
  return acc;
}

}  // namespace csgeval::geometry

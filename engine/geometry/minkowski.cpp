// 3D minkowski as OpenSCAD 2021.01's CGALUtils::applyMinkowski: each operand through CGAL's
// polyhedron builder (grid-snapped), convex operands used whole and non-convex ones as the
// parts of a convex decomposition, the hull of the point sums of every pair of parts, and the
// union of those hulls (through the boolean engine: Context::union_3d) when there is more than one.
#include "engine/geometry/geometry.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/geometry/node_support.hpp"
#include "engine/geometry/size_estimate.hpp"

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

// The convex pieces OpenSCAD sums for one operand: the operand itself when it is convex, else
// the parts of its decomposition (none when it is not a closed solid: OpenSCAD's empty Nef).
// A boolean result is a Nef polyhedron in OpenSCAD: decomposed as it is, not snapped again.
std::vector<std::vector<Vec3>> convex_pieces(const PolySet& ps, const Context& ctx) {
  // PolySet::is_convex() on the untessellated polygons (OpenSCAD does not tessellate here).
  if (is_convex(ps)) return {builder_vertices(ps)};
  const BooleanOperand op = to_boolean_operand(ps, ctx.options.snap_to_grid && !ps.from_boolean);
  if (op.mesh.empty() || op.openscad_drops) return {};
  return convex_parts(op.mesh);
}

// The union of convex hulls, each snapped as OpenSCAD's Nef conversion snaps it.
PolySet union_of_parts(const std::vector<PolySet>& parts, const parser::Node& node, const Context& ctx) {
  if (!ctx.union_3d)
    throw ctx.error(node, node.name + "(): the union of its convex parts needs the boolean engine (Context::union_3d)");
  std::vector<TriangleMesh> operands;
  for (const PolySet& part : parts) operands.push_back(to_boolean_operand(part, ctx.options.snap_to_grid).mesh);
  return polyset_from_mesh(ctx.union_3d(node, std::move(operands)));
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
    const std::vector<std::vector<Vec3>> pieces[2] = {convex_pieces(acc, ctx), convex_pieces(kids[c], ctx)};
    check_budget(ctx, node.location, "minkowski()", minkowski_size(pieces[0], pieces[1]));
    std::vector<PolySet> parts;
    for (const std::vector<Vec3>& a : pieces[0])
      for (const std::vector<Vec3>& b : pieces[1]) {
        std::vector<Vec3> sum;
        sum.reserve(a.size() * b.size());
        for (const Vec3& p : a)
          for (const Vec3& q : b) sum.push_back(p + q);
        PolySet part;
        if (sum.size() <= 3 || !hull_3d_strict(sum, part)) continue;
        part.convex = Convexity::kConvex;
        parts.push_back(std::move(part));
      }
    if (parts.empty())
      acc = PolySet{};
    else if (parts.size() == 1)
      acc = std::move(parts[0]);
    else
      acc = union_of_parts(parts, node, ctx);
  }
  const Arguments a(node, ctx, {"convexity"});
  acc.convexity = int(a.number("convexity", 0));
  return acc;
}

}  // namespace csgeval::geometry

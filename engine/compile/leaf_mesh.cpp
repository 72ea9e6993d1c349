#include "engine/compile/leaf_mesh.hpp"

#include "engine/mesh/mesh_builder.hpp"
#include "engine/mesh/mesh_checks.hpp"

namespace csgeval::compile {

using geometry::PolySet;

namespace {

std::string where(const Provenance& from) {
  return from.node + "()";
}

}  // namespace

TriangleMesh triangulate_polyset(const PolySet& ps) {
  MeshBuilder b;
  std::vector<std::array<uint32_t, 3>> tris;
  for (size_t i = 0; i < ps.polygon_count(); ++i) {
    const auto poly = ps.polygon(i);
    if (poly.size() == 3) {
      b.triangle(poly[0], poly[1], poly[2]);
      continue;
    }
    tris.clear();
    geometry::triangulate_polygon(poly, tris);
    for (const auto& t : tris) b.triangle(poly[t[0]], poly[t[1]], poly[t[2]]);
  }
  return b.take();
}

std::optional<TriangleMesh> operand_mesh(const PolySet& ps, const Provenance& from, const geometry::Context& ctx) {
  if (ps.empty()) return std::nullopt;
  TriangleMesh mesh;
  if (ps.from_boolean) {
    mesh = triangulate_polyset(ps);  // a Nef polyhedron in OpenSCAD: neither snapped nor hulled
  } else {
    geometry::BooleanOperand op = geometry::to_boolean_operand(ps, ctx.options.snap_to_grid);
    mesh = std::move(op.mesh);
    if (op.openscad_drops) {
      // OpenSCAD drops the operand (cgalutils.cc createNefPolyhedronFromPolySet); a PWN mesh has a
      // well-defined inside, so keep it when its snapped polygons close up.
      if (!is_closed(mesh)) {
        PolySet snapped = ps;
        if (ctx.options.snap_to_grid) geometry::quantize_vertices(snapped);
        mesh = triangulate_polyset(snapped);
      }
      if (!is_closed(mesh)) {
        ctx.warnings.add(ctx.file_of(from.location), from.location,
                         where(from) + ": the mesh is not closed (" + op.note +
                             "); dropped from the boolean, as OpenSCAD 2021.01 does");
        return std::nullopt;
      }
      ctx.warnings.add(ctx.file_of(from.location), from.location,
                       where(from) + ": OpenSCAD 2021.01 would drop this operand (" + op.note +
                           "); csgeval keeps it (its faces close up)");
    }
  }
  if (mesh.empty()) return std::nullopt;
  return mesh;  // (evaluate_compiled removes a leaf with non-finite coordinates, with a warning)
}

}  // namespace csgeval::compile

// linear_extrude(file=...) and rotate_extrude(file=...): the deprecated DXF source of an
// extrusion, as OpenSCAD 2021.01 reads it (linearextrude.cc, rotateextrude.cc,
// GeometryEvaluator: DxfData(fn, fs, fa, file, layer, origin, scale).toPolygon2d(), sanitized).
#include <cmath>

#include "engine/geometry/imports.hpp"
#include "engine/geometry/node_support.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

std::optional<Polygon2d> extrusion_file_2d(const Arguments& a, const Context& ctx, double scale) {
  const parser::Value* file = a.get("file");
  if (!file || !file->is_string()) return std::nullopt;  // only a string names a file
  a.deprecated("Support for reading files in " + a.node().name +
               " will be removed in future releases. Use a child import() instead.");
  std::filesystem::path path(file->string());
  if (path.is_relative()) path = ctx.folder / path;
  DxfOptions o;
  o.layer = a.maybe_string("layer").value_or("");
  if (const parser::Value* org = a.get("origin"); org && !org->is_undef()) {
    double x = 0, y = 0;
    if (get_vec2(*org, x, y) && std::isfinite(x) && std::isfinite(y)) o.origin_x = x, o.origin_y = y;
    else a.warn(a.node().name + "(..., origin=" + to_echo_string(*org) + ") could not be converted");
  }
  o.scale = scale;
  o.res = a.resolution();
  try {
    Polygon2d p = import_dxf(path, o, ctx.warnings);
    return p.empty() ? p : sanitize(p);
  } catch (const MissingFile&) {
    ctx.soft_failure(a.where("file"), "Can't open DXF file '" + absolute_name(path) + "'.");  // dxfdata.cc
  } catch (const ImportFailure& e) {
    import_failed(a, ctx, path, e.what());
  }
  return Polygon2d{};
}

}  // namespace csgeval::geometry

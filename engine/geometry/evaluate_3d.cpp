// Node-level 3D evaluation: binds arguments as OpenSCAD 2021.01's modules do and dispatches to
// the meshing functions; set operations pass a single child through or defer to the engine.
#include <algorithm>
#include <cmath>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/geometry.hpp"
#include "engine/geometry/imports.hpp"
#include "engine/geometry/memory_budget.hpp"
#include "engine/geometry/node_support.hpp"
#include "engine/geometry/size_estimate.hpp"
#include "engine/geometry/value_meshing.hpp"

namespace csgeval::geometry {

using parser::Node;
using parser::Value;

namespace {

// lookup_radius: the diameter wins (warned when both are given); nullopt when neither is a number.
std::optional<double> radius(const Arguments& a, std::string_view d, std::string_view r) {
  const auto dv = a.maybe_number(d);
  const auto rv = a.maybe_number(r);
  if (dv) {
    if (rv) a.warn("Ignoring radius variable '" + std::string(r) + "' as diameter '" + std::string(d) + "' is defined too.");
    return *dv / 2.0;
  }
  return rv;
}

PolySet cube(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"size", "center"});
  double x = 1, y = 1, z = 1;
  if (const Value* size = a.get("size"); size && !size->is_undef()) {
    const bool number = size->is_number();
    if (number) x = y = z = size->number();
    if (!number && !get_vec3(*size, x, y, z))
      a.warn("Unable to convert cube(size=" + to_echo_string(*size) + ", ...) parameter to a number or a vec3 of numbers");
    else if (ctx.options.range_check &&
             (!(x > 0 && y > 0 && z > 0) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)))
      a.warn("cube(size=" + to_echo_string(*size) + ", ...)");  // OpenSCAD's whole range warning
  }
  return mesh_cube(x, y, z, a.boolean("center", false));
}

PolySet sphere(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"r"});
  const double r = radius(a, "d", "r").value_or(1);
  if (ctx.options.range_check && (!(r > 0) || !std::isfinite(r))) a.warn("sphere(r=" + to_echo_string(Value(r)) + ")");
  check_budget(ctx, node.location, describe_resolution(a, {"r", "d"}), sphere_size(r, a.resolution()));
  return mesh_sphere(r, a.resolution());
}

PolySet cylinder(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"h", "r1", "r2", "center"});
  const double h = a.maybe_number("h").value_or(1);
  const auto r = radius(a, "d", "r");
  const auto r1v = radius(a, "d1", "r1");
  const auto r2v = radius(a, "d2", "r2");
  if (r && (r1v || r2v)) a.warn("Cylinder parameters ambiguous");
  double r1 = 1, r2 = 1;
  if (r) r1 = r2 = *r;
  if (r1v) r1 = *r1v;
  if (r2v) r2 = *r2v;
  if (ctx.options.range_check) {  // OpenSCAD's range warnings, off by default
    if (!(h > 0) || !std::isfinite(h)) a.warn("cylinder(h=" + to_echo_string(Value(h)) + ", ...)");
    if (r1 < 0 || r2 < 0 || (r1 == 0 && r2 == 0) || !std::isfinite(r1) || !std::isfinite(r2))
      a.warn("cylinder(r1=" + to_echo_string(Value(r1)) + ", r2=" + to_echo_string(Value(r2)) + ", ...)");
  }
  check_budget(ctx, node.location, describe_resolution(a, {"r", "r1", "r2", "d", "d1", "d2"}),
               cylinder_size(r1, r2, a.resolution()));
  return mesh_cylinder(h, r1, r2, a.boolean("center", false), a.resolution());
}

PolySet import_3d(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"file", "layer", "convexity", "origin", "scale"});
  const auto path = import_path(a, ctx);
  if (!path) return PolySet{};
  const std::string ext = lower_extension(*path);
  check_budget(ctx, node.location, describe_call(a, {"file"}), import_size(*path));
  PolySet ps;
  try {
    if (ext == ".stl") ps = import_stl(*path);
    else if (ext == ".off") ps = import_off(*path);
    else if (ext == ".amf") ps = import_amf(*path);
    else if (ext == ".3mf") ps = import_3mf(*path);
    else return unsupported_format(a, ctx), PolySet{};
  } catch (const MissingFile& e) {
    return missing_file(a, ctx, *path), PolySet{};
  } catch (const ImportFailure& e) {
    return import_failed(a, ctx, *path, e.what()), PolySet{};
  }
  ps.convexity = std::max(1, int(a.number("convexity", 1)));
  return ps;
}

PolySet surface(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"file", "center", "convexity"});
  const auto path = surface_path(a, ctx);
  if (!path) return PolySet{};
  check_budget(ctx, node.location, describe_call(a, {"file"}), surface_size(*path));
  try {
    return import_surface(*path, a.boolean("center", false), a.boolean("invert", false),
                          std::max(1, int(a.number("convexity", 1))));
  } catch (const MissingFile& e) {
    // surface.cc's words for a file it cannot open
    return ctx.soft_failure(a.where("file"), "The file '" + absolute_name(*path) + "' couldn't be opened."), PolySet{};
  } catch (const ImportFailure& e) {
    return ctx.soft_failure(a.where("file"), e.what()), PolySet{};  // its words name the file
  }
}

PolySet linear_extrude_node(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"file", "layer", "height", "origin", "scale", "center", "twist", "slices"});
  LinearExtrude p;
  p.res = a.resolution();
  // height: the named value, else a first positional number.
  p.height = 100;
  if (const Value* h = a.get("height"); h && !h->is_undef()) {
    if (h->is_number() && std::isfinite(h->number())) p.height = h->number();
  } else if (!node.arguments.empty() && node.arguments[0].name.empty() && node.arguments[0].value.is_number() &&
             std::isfinite(node.arguments[0].value.number())) {
    p.height = node.arguments[0].value.number();
  }
  if (const Value* s = a.get("scale"); s && !s->is_undef()) {
    double sx = 1, sy = 1;
    if (s->is_number() && std::isfinite(s->number())) sx = sy = s->number();
    else if (!get_vec2(*s, sx, sy, true) && a.defined("origin"))  // linearextrude.cc warns only then
      a.warn("linear_extrude(..., scale=" + to_echo_string(*s) + ") could not be converted");
    p.scale_x = sx, p.scale_y = sy;
  }
  p.center = a.boolean("center", false);
  if (p.height <= 0) p.height = 0;
  p.convexity = std::max(1, int(a.number("convexity", 0)));
  p.scale_x = std::max(p.scale_x, 0.0);
  p.scale_y = std::max(p.scale_y, 0.0);
  // static_cast<int> as OpenSCAD's x86-64 build does it: beyond int's range INT_MIN, not > 0,
  // so not given.
  if (auto s = a.maybe_number("slices"); s && std::isfinite(*s) && std::fabs(*s) < 2147483648.0)
    p.slices = std::max(0, int(*s));
  if (auto t = a.maybe_number("twist"); t && std::isfinite(*t)) p.twist = *t;
  // A DXF file= is read with the extrusion's x scale as its scale (GeometryEvaluator), and the
  // children are then not used.
  auto child = extrusion_file_2d(a, ctx, p.scale_x);
  if (!child) child = union_2d_children(node, ctx);
  if (!child) return PolySet{};
  check_budget(ctx, node.location, describe_call(a, {"height", "slices", "twist", "scale", "$fn", "$fa", "$fs"}),
               linear_extrude_size(*child, p));
  return linear_extrude(*child, p);
}

PolySet rotate_extrude_node(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"file", "layer", "origin", "scale"});  // rotateextrude.cc's order
  RotateExtrude p;
  p.res = a.resolution();
  p.convexity = int(a.number("convexity", 0));
  if (p.convexity <= 0) p.convexity = 2;
  if (auto an = a.maybe_number("angle"); an && std::isfinite(*an)) p.angle = *an;
  if (p.angle <= -360 || p.angle > 360) p.angle = 360;
  double scale = a.number("scale", 1);
  if (scale <= 0) scale = 1;
  auto child = extrusion_file_2d(a, ctx, scale);
  if (!child) child = union_2d_children(node, ctx);
  if (!child) return PolySet{};
  check_budget(ctx, node.location, describe_call(a, {"angle", "$fn", "$fa", "$fs"}), rotate_extrude_size(*child, p));
  PolySet ps;
  std::string error;
  // GeometryEvaluator: its ERROR, and the extrusion is empty.
  if (!rotate_extrude(*child, p, ps, error)) return ctx.soft_failure(node.location, error, true), PolySet{};
  return ps;
}

PolySet hull_3d_node(const Node& node, const Context& ctx) {
  std::vector<Vec3> points;
  for (const PolySet& ps : children_3d(node, ctx)) points.insert(points.end(), ps.points.begin(), ps.points.end());
  check_budget(ctx, node.location, "hull()", hull_points(double(points.size())));
  PolySet result;
  if (!hull_3d(points, result)) return PolySet{};
  return result;
}

PolySet resize_3d_node(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"newsize", "auto", "convexity"});
  std::array<double, 3> newsize{0, 0, 0};
  std::array<bool, 3> autosize{false, false, false};
  read_resize(a, newsize.data(), autosize.data(), 3);
  PolySet ps = union_3d(node, ctx);
  if (ps.empty()) return ps;
  resize(ps, newsize, autosize);
  ps.convexity = std::max(1, int(a.number("convexity", 0)));
  return ps;
}

}  // namespace

PolySet polyset_from_mesh(const TriangleMesh& mesh) {
  PolySet ps;
  ps.points.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles) {
    ps.begin_polygon();
    for (uint32_t i : t) ps.append_vertex(mesh.vertices[i]);
  }
  ps.from_boolean = true;
  return ps;
}

Matrix4 multmatrix_of(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"m"});
  Matrix4 m = kIdentity;
  const Value* v = a.get("m");
  if (!v || !v->is_vector()) {
    return m;  // transform.cc: anything but a matrix leaves the identity, silently
  }
  const auto& rows = v->vector();
  for (size_t r = 0; r < std::min<size_t>(rows.size(), 4); ++r) {
    if (!rows[r].is_vector()) continue;
    const auto& row = rows[r].vector();
    for (size_t c = 0; c < std::min<size_t>(row.size(), 4); ++c)
      if (row[c].is_number()) m[r][c] = row[c].number();
  }
  const double w = m[3][3];
  if (w != 1.0)
    for (auto& row : m)
      for (double& x : row) x /= w;
  return m;
}

bool is_geometry_node(const Node& node) {
  static constexpr std::string_view kNames[] = {"cube",           "sphere",         "cylinder", "polyhedron",
                                                "import",         "surface",        "linear_extrude",
                                                "rotate_extrude", "hull",           "minkowski", "resize"};
  return std::find(std::begin(kNames), std::end(kNames), node.name) != std::end(kNames);
}

namespace {

PolySet polyset_of(const Node& node, const Context& ctx) {
  const std::string& n = node.name;
  if (n == "cube") return cube(node, ctx);
  if (n == "sphere") return sphere(node, ctx);
  if (n == "cylinder") return cylinder(node, ctx);
  if (n == "polyhedron") return mesh_polyhedron(Arguments(node, ctx, {"points", "faces", "convexity"}));
  if (n == "import") return import_3d(node, ctx);
  if (n == "surface") return surface(node, ctx);
  if (n == "linear_extrude") return linear_extrude_node(node, ctx);
  if (n == "rotate_extrude") return rotate_extrude_node(node, ctx);
  if (n == "hull") return hull_3d_node(node, ctx);
  if (n == "minkowski") return minkowski_3d_node(node, ctx);
  if (n == "resize") return resize_3d_node(node, ctx);
  if (is_set_operation(n)) return set_operation_3d(node, ctx);
  throw ctx.error(node, n + "(): not a 3D geometry node");
}

}  // namespace

PolySet evaluate_polyset(const Node& node, const Context& ctx) {
  return naming_out_of_memory(node, ctx, [&] { return polyset_of(node, ctx); });
}

}  // namespace csgeval::geometry

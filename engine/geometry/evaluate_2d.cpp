// Node-level 2D evaluation (OpenSCAD 2021.01's GeometryEvaluator for Polygon2d results).
#include <cmath>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/geometry.hpp"
#include "engine/geometry/imports.hpp"
#include "engine/geometry/memory_budget.hpp"
#include "engine/geometry/node_support.hpp"
#include "engine/geometry/projection.hpp"
#include "engine/geometry/size_estimate.hpp"
#include "engine/geometry/text.hpp"
#include "engine/geometry/value_meshing.hpp"

namespace csgeval::geometry {

using parser::Node;
using parser::Value;

namespace {

// Leaves that are not sanitized go through Clipper's even-odd union (LeafNode visit).
Polygon2d leaf(Polygon2d p) {
  if (!p.sanitized && !p.empty()) {
    const int convexity = p.convexity;
    p = sanitize(p);
    p.convexity = convexity;
  }
  return p;
}

Polygon2d square(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"size", "center"});
  double x = 1, y = 1;
  if (const Value* size = a.get("size"); size && !size->is_undef()) {
    const bool number = size->is_number();
    if (number) x = y = size->number();
    if (!number && !get_vec2(*size, x, y))
      a.warn("Unable to convert square(size=" + to_echo_string(*size) + ", ...) parameter to a number or a vec2 of numbers");
    else if (ctx.options.range_check && (!(x > 0 && y > 0) || !std::isfinite(x) || !std::isfinite(y)))
      a.warn("square(size=" + to_echo_string(*size) + ", ...)");  // OpenSCAD's whole range warning
  }
  return mesh_square(x, y, a.boolean("center", false));
}

Polygon2d circle(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"r"});
  double r = 1;
  const auto d = a.maybe_number("d");
  const auto rv = a.maybe_number("r");
  if (d) {
    if (rv) a.warn("Ignoring radius variable 'r' as diameter 'd' is defined too.");
    r = *d / 2.0;
  } else if (rv) {
    r = *rv;
  }
  if (ctx.options.range_check && (!(r > 0) || !std::isfinite(r))) a.warn("circle(r=" + to_echo_string(Value(r)) + ")");
  check_budget(ctx, node.location, describe_resolution(a, {"r", "d"}), circle_size(r, a.resolution()));
  return mesh_circle(r, a.resolution());
}

Polygon2d import_2d(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"file", "layer", "convexity", "origin", "scale"});
  const auto path = import_path(a, ctx);
  if (!path) return {};
  const std::string ext = lower_extension(*path);
  try {
    Polygon2d p;
    if (ext == ".dxf") {
      DxfOptions o;
      if (auto l = a.maybe_string("layer")) o.layer = *l;
      else if (auto l2 = a.maybe_string("layername")) o.layer = *l2;
      if (const Value* org = a.get("origin"); org && !org->is_undef()) {
        double x = 0, y = 0;
        if (get_vec2(*org, x, y) && std::isfinite(x) && std::isfinite(y)) o.origin_x = x, o.origin_y = y;
        else a.warn("linear_extrude(..., origin=" + to_echo_string(*org) + ") could not be converted");  // import.cc's words
      }
      o.scale = a.number("scale", 0);
      if (o.scale <= 0) o.scale = 1;
      o.res = a.resolution();
      p = import_dxf(*path, o, ctx.warnings);
    } else {
      double dpi = 72.0;  // ImportNode::SVG_DEFAULT_DPI
      if (auto d = a.maybe_number("dpi")) {
        if (*d < 0.001) a.warn("Invalid dpi value giving, using default of 72.000000 dpi. Value must be positive and >= 0.001");
        else dpi = *d;
      }
      p = import_svg(*path, dpi, a.boolean("center", false), a.resolution());
    }
    p.convexity = std::max(1, int(a.number("convexity", 1)));
    return leaf(std::move(p));
  } catch (const MissingFile&) {
    if (ext == ".dxf") ctx.soft_failure(a.where("file"), "Can't open DXF file '" + absolute_name(*path) + "'.");  // dxfdata.cc
    else missing_file(a, ctx, *path);
    return {};
  } catch (const ImportFailure& e) {
    import_failed(a, ctx, *path, e.what());
    return {};
  }
}

Polygon2d offset_node(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"r"});
  double delta = 1;
  JoinType join = JoinType::kRound;
  if (auto r = a.maybe_number("r")) {
    delta = *r;
  } else if (auto d = a.maybe_number("delta")) {
    delta = *d;
    join = a.boolean("chamfer", false) ? JoinType::kSquare : JoinType::kMiter;
  }
  const Resolution res = a.resolution();
  const auto child = union_2d_children(node, ctx);
  if (!child) return {};
  if (join == JoinType::kRound) check_budget(ctx, node.location, describe_resolution(a, {"r"}), offset_size(*child, delta, res));
  return offset(*child, delta, join, res);
}

Polygon2d set_operation_2d(const Node& node, const Context& ctx) {
  const Children2d c = children_2d(node, ctx);
  Polygon2d result;
  if (c.ptrs.size() == 1) {
    if (c.ptrs[0]) result = *c.ptrs[0];
  } else if (c.ptrs.size() > 1) {
    const ClipOp op = node.name == "difference" ? ClipOp::kDifference
                      : node.name == "intersection" ? ClipOp::kIntersection
                                                    : ClipOp::kUnion;
    result = clip(c.ptrs, op);
  }
  if (node.name == "multmatrix" && !result.empty()) {
    const Matrix4 m = multmatrix_of(node, ctx);
    if (has_non_finite(m)) {
      ctx.warn(node, "Transformation matrix contains Not-a-Number and/or Infinity - removing object.");
      return {};
    }
    if (!transform(result, m)) ctx.warn(node, "Scaling a 2D object with 0 - removing object");
  }
  return result;
}

Polygon2d resize_2d(const Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"newsize", "auto", "convexity"});
  double newsize[3] = {0, 0, 0};
  bool autosize[3] = {false, false, false};
  read_resize(a, newsize, autosize, 3);
  auto child = union_2d_children(node, ctx);
  if (!child || child->empty()) return {};
  resize(*child, {newsize[0], newsize[1]}, {autosize[0], autosize[1]});
  return *child;
}

Polygon2d polygon_of(const Node& node, const Context& ctx) {
  const std::string& n = node.name;
  if (n == "square") return square(node, ctx);
  if (n == "circle") return circle(node, ctx);
  if (n == "polygon") return leaf(mesh_polygon(Arguments(node, ctx, {"points", "paths", "convexity"})));
  if (n == "import") return import_2d(node, ctx);
  if (n == "text") return evaluate_text(node, ctx);
  if (n == "offset") return offset_node(node, ctx);
  if (n == "projection") return projection_node(node, ctx);
  if (n == "hull") return hull_2d(children_2d(node, ctx).ptrs);
  if (n == "minkowski") {
    const Children2d c = children_2d(node, ctx);
    if (c.ptrs.empty()) return {};
    check_budget(ctx, node.location, "minkowski()", minkowski_2d_size(c.ptrs));
    return minkowski_2d(c.ptrs);
  }
  if (n == "resize") return resize_2d(node, ctx);
  if (is_set_operation(n)) return set_operation_2d(node, ctx);
  throw ctx.error(node, n + "(): not a 2D node");
}

}  // namespace

Polygon2d evaluate_2d(const Node& node, const Context& ctx) {
  return naming_out_of_memory(node, ctx, [&] { return polygon_of(node, ctx); });
}

}  // namespace csgeval::geometry

#include "engine/geometry/node_support.hpp"

#include <algorithm>
#include <cctype>

#include "engine/geometry/geometry.hpp"

namespace csgeval::geometry {

using parser::Node;
using parser::Value;

bool is_set_operation(const std::string& n) {
  return n == "group" || n == "union" || n == "difference" || n == "intersection" || n == "multmatrix" ||
         n == "color" || n == "render";
}

bool participates(const Node& child) {
  return !(child.modifiers & (parser::kBackground | parser::kDisable));
}

// Each participating child in order: `take` for those of dimension `want`, `skip` for the others
// (those of the other dimension with OpenSCAD's warning: they count as empty).
template <class Take, class Skip>
void for_each_child(const Node& node, const Context& ctx, Dimension want, Take take, Skip skip) {
  for (const Node& c : node.children) {
    if (!participates(c)) continue;
    const Dimension d = dimension_of(c);
    if (d == want) {
      take(c);
      continue;
    }
    if (d != Dimension::kNone)
      ctx.warn(c, want == Dimension::k3 ? "Ignoring 2D child object for 3D operation" : "Ignoring 3D child object for 2D operation");
    skip();
  }
}

std::vector<PolySet> children_3d(const Node& node, const Context& ctx) {
  std::vector<PolySet> out;
  for_each_child(
      node, ctx, Dimension::k3, [&](const Node& c) { out.push_back(evaluate_polyset(c, ctx)); },
      [&] { out.emplace_back(); });
  return out;
}

Children2d children_2d(const Node& node, const Context& ctx) {
  Children2d c;
  std::vector<int> which;
  for_each_child(
      node, ctx, Dimension::k2,
      [&](const Node& k) {
        Polygon2d p = evaluate_2d(k, ctx);
        which.push_back(p.empty() ? -1 : int(c.storage.size()));
        if (!p.empty()) c.storage.push_back(std::move(p));
      },
      [&] { which.push_back(-1); });
  for (int w : which) c.ptrs.push_back(w < 0 ? nullptr : &c.storage[w]);
  return c;
}

namespace {

PolySet boolean_of(const Node& node, const Context& ctx) {
  if (!ctx.evaluate_3d)
    throw ctx.error(node, node.name + "(): this subtree is a 3D boolean; its geometry needs the boolean engine (Context::evaluate_3d)");
  return polyset_from_mesh(ctx.evaluate_3d(node));
}

// The children's union as OpenSCAD: no non-empty child -> empty, one -> itself, more -> boolean.
PolySet union_of(std::vector<PolySet> children, const Node& node, const Context& ctx) {
  size_t non_empty = 0, which = 0;
  for (size_t i = 0; i < children.size(); ++i)
    if (!children[i].empty()) ++non_empty, which = i;
  if (non_empty == 0) return PolySet{};
  if (non_empty == 1) return std::move(children[which]);
  return boolean_of(node, ctx);
}

}  // namespace

PolySet union_3d(const Node& node, const Context& ctx) { return union_of(children_3d(node, ctx), node, ctx); }

PolySet set_operation_3d(const Node& node, const Context& ctx) {
  std::vector<PolySet> children = children_3d(node, ctx);
  if (node.name == "difference" || node.name == "intersection") {
    if (children.empty()) return PolySet{};
    if (children.size() == 1) return std::move(children[0]);
    if (children[0].empty()) return PolySet{};
    if (node.name == "intersection")
      for (const PolySet& c : children)
        if (c.empty()) return PolySet{};
    return boolean_of(node, ctx);  // OpenSCAD's result is a Nef polyhedron here
  }
  if (node.name == "multmatrix") {
    const Matrix4 m = multmatrix_of(node, ctx);
    if (has_non_finite(m)) {
      ctx.warn(node, "Transformation matrix contains Not-a-Number and/or Infinity - removing object.");
      return PolySet{};
    }
    // With several non-empty children, union_of asks the engine for this node, matrix included;
    // a single child (even a boolean result from deeper down) still needs the matrix.
    size_t non_empty = 0;
    for (const PolySet& c : children) non_empty += !c.empty();
    PolySet ps = union_of(std::move(children), node, ctx);
    if (non_empty <= 1) transform(ps, m);
    return ps;
  }
  PolySet ps = union_of(std::move(children), node, ctx);
  if (node.name == "render") {
    const Arguments a(node, ctx, {"convexity"});
    ps.convexity = int(a.number("convexity", 1));
  }
  return ps;
}

std::optional<Polygon2d> union_2d_children(const Node& node, const Context& ctx) {
  const Children2d kids = children_2d(node, ctx);
  if (kids.ptrs.empty()) return std::nullopt;
  if (kids.ptrs.size() == 1) return kids.ptrs[0] ? *kids.ptrs[0] : Polygon2d{};
  return clip(kids.ptrs, ClipOp::kUnion);
}

namespace {

// The `file` argument (import() also takes the deprecated `filename`) as the .csg names it.
std::string file_argument(const Arguments& a) {
  auto file = a.maybe_string("file");
  if (!file) file = a.maybe_string("filename");
  return file.value_or("");
}

}  // namespace

std::optional<std::filesystem::path> import_path(const Arguments& a, const Context& ctx) {
  const std::string file = file_argument(a);
  // import.cc: no file name has no extension, so no format: its ERROR, and nothing imported.
  if (file.empty()) return unsupported_format(a, ctx), std::nullopt;
  std::filesystem::path p(file);
  if (p.is_relative()) p = ctx.folder / p;
  return p;
}

std::optional<std::filesystem::path> surface_path(const Arguments& a, const Context& ctx) {
  const std::string file = file_argument(a);
  if (file.empty()) return ctx.soft_failure(a.where("file"), "The file '' couldn't be opened."), std::nullopt;
  std::filesystem::path p(file);
  if (p.is_relative()) p = ctx.folder / p;
  return p;
}

std::string absolute_name(const std::filesystem::path& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

void missing_file(const Arguments& a, const Context& ctx, const std::filesystem::path& p) {
  ctx.soft_failure(a.where("file"), "Can't open import file '" + absolute_name(p) + "', " + a.node().name +
                                        "() at line " + std::to_string(a.node().location.line));
}

void unsupported_format(const Arguments& a, const Context& ctx) {
  ctx.soft_failure(a.where("file"),
                   "Unsupported file format while trying to import file '\"" + file_argument(a) + "\"', " +
                       a.node().name + "() at line " + std::to_string(a.node().location.line),
                   true);
}

void import_failed(const Arguments& a, const Context& ctx, const std::filesystem::path& p, const std::string& why) {
  ctx.soft_failure(a.where("file"), why + " (importing '" + absolute_name(p) + "'); nothing imported");
}

void read_resize(const Arguments& a, double* newsize, bool* autosize, int dims) {
  if (const Value* ns = a.get("newsize"); ns && ns->is_vector())
    for (int i = 0; i < dims && i < int(ns->vector().size()); ++i) {
      const Value& v = ns->vector()[i];
      newsize[i] = v.is_number() ? v.number() : 0;
    }
  if (const Value* au = a.get("auto")) {
    if (au->is_vector()) {
      for (int i = 0; i < dims && i < int(au->vector().size()); ++i) {
        const Value& v = au->vector()[i];
        autosize[i] = v.is_bool() ? v.boolean() : v.is_number() ? v.number() != 0 : v.is_string() ? !v.string().empty()
                                                                  : v.is_vector() ? !v.vector().empty() : v.is_range();
      }
    } else if (au->is_bool()) {
      for (int i = 0; i < dims; ++i) autosize[i] = au->boolean();
    }
  }
}

// Leaves by name, import by extension, operations by their first child with a dimension
// (OpenSCAD decides by the first geometry; a mixed group warns).
Dimension dimension_of(const Node& node) {
  const std::string& n = node.name;
  if (n == "square" || n == "circle" || n == "polygon" || n == "text" || n == "projection" || n == "offset")
    return Dimension::k2;
  if (n == "cube" || n == "sphere" || n == "cylinder" || n == "polyhedron" || n == "surface" ||
      n == "linear_extrude" || n == "rotate_extrude")
    return Dimension::k3;
  if (n == "import") {
    const parser::Argument* f = node.find("file");
    if (!f && !node.arguments.empty() && node.arguments[0].name.empty()) f = &node.arguments[0];
    if (f && f->value.is_string()) {
      const std::string e = lower_extension(f->value.string());
      if (e == ".dxf" || e == ".svg") return Dimension::k2;
    }
    return Dimension::k3;
  }
  for (const Node& c : node.children) {
    if (!participates(c)) continue;
    const Dimension d = dimension_of(c);
    if (d != Dimension::kNone) return d;
  }
  return Dimension::kNone;
}

}  // namespace csgeval::geometry

// The walk of compile.hpp, node by node as GeometryEvaluator (OpenSCAD 2021.01) visits them.
#include <Eigen/Dense>

#include <map>

#include "engine/compile/color.hpp"
#include "engine/compile/compile.hpp"
#include "engine/compile/exact_transform.hpp"
#include "engine/compile/leaf_mesh.hpp"
#include "engine/geometry/node_support.hpp"

namespace csgeval::compile {

using geometry::Dimension;
using geometry::Matrix4;
using geometry::PolySet;
using parser::Node;

namespace {

// A node's result as OpenSCAD holds it: nothing, a PolySet (no boolean below: vertices still in
// doubles, not snapped), or a boolean (a Nef polyhedron: here an expression over leaves
// [first_leaf, end_leaf)).
struct Result {
  enum class Kind : uint8_t { kEmpty, kPolySet, kBoolean };
  Kind kind = Kind::kEmpty;
  PolySet ps;
  Provenance from;
  Expression expression;
  uint32_t first_leaf = 0, end_leaf = 0;

  bool empty() const { return kind == Kind::kEmpty; }
};

// A multmatrix over a boolean result: applied to the leaves it covers when the walk is done.
struct PendingTransform {
  uint32_t first_leaf, end_leaf;
  Matrix4 m;
};

Eigen::Matrix4d eigen(const Matrix4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[r][c];
  return e;
}

class Walker {
 public:
  Walker(const geometry::Context& ctx, Compiled& out) : ctx_(ctx), out_(out) {}

  Result visit(const Node& node) {
    const std::string& n = node.name;
    const uint32_t first = leaf_count();
    if (n == "multmatrix") {
      const Matrix4 m = geometry::multmatrix_of(node, ctx_);
      if (geometry::has_non_finite(m)) {
        ctx_.warn(node, "Transformation matrix contains Not-a-Number and/or Infinity - removing object.");
        return {};
      }
      Result r = union_of(children_of(node), first);
      transform(r, m, node);
      return r;
    }
    if (n == "color") {
      colors_.push_back(color_of(node));
      Result r = union_of(children_of(node), first);
      colors_.pop_back();
      return r;
    }
    if (n == "group" || n == "union" || n == "render") return union_of(children_of(node), first);
    if (n == "difference" || n == "intersection") return csg(n == "difference", children_of(node), first);
    if (geometry::is_geometry_node(node)) {
      Result r;
      r.ps = geometry::evaluate_polyset(node, ctx_);
      if (r.ps.empty()) return {};
      r.kind = Result::Kind::kPolySet;
      r.from = {n, node.location, current_color()};
      return r;
    }
    throw ctx_.error(node, n + "(): unsupported node");
  }

  // A PolySet becomes a leaf (snapped, as where OpenSCAD converts it to a Nef polyhedron).
  Expression as_operand(Result& r) {
    if (r.kind == Result::Kind::kBoolean) return std::move(r.expression);
    if (r.kind == Result::Kind::kEmpty) return Expression::empty();
    std::optional<TriangleMesh> mesh = operand_mesh(r.ps, r.from, ctx_);
    if (!mesh) return Expression::empty();
    out_.meshes.push_back(std::move(*mesh));
    out_.provenance.push_back(r.from);
    return Expression::of_leaf(leaf_count() - 1);
  }

  // applyToChildren3D(UNION): the non-empty children; one passes through unchanged.
  Result union_of(std::vector<Result> children, uint32_t first) {
    std::vector<Result*> present;
    for (Result& c : children)
      if (!c.empty()) present.push_back(&c);
    if (present.empty()) return {};
    if (present.size() == 1) return std::move(*present[0]);
    std::vector<Expression> operands;
    for (Result* c : present) operands.push_back(as_operand(*c));
    return boolean(Expression::Kind::kUnion, std::move(operands), first);
  }

  // applyOperator3D: one child passes through; with more, an empty first child (difference) or
  // any empty child (intersection) makes the result empty.
  Result csg(bool difference, std::vector<Result> children, uint32_t first) {
    if (children.empty()) return {};
    if (children.size() == 1) return std::move(children[0]);
    if (children[0].empty()) return {};
    std::vector<Expression> operands;
    for (Result& c : children) {
      if (c.empty()) {
        if (!difference) return {};
        continue;
      }
      operands.push_back(as_operand(c));
    }
    return boolean(difference ? Expression::Kind::kDifference : Expression::Kind::kIntersection, std::move(operands),
                   first);
  }

  // The pending transforms composed exactly per leaf (innermost first) and applied once
  // (exact_transform.hpp). Leaves under the same chain of transforms share its product.
  void finish() {
    std::map<std::vector<uint32_t>, ExactAffine> products;
    std::vector<uint32_t> chain;
    for (uint32_t l = 0; l < leaf_count(); ++l) {
      chain.clear();
      for (uint32_t t = 0; t < pending_.size(); ++t)
        if (pending_[t].first_leaf <= l && l < pending_[t].end_leaf) chain.push_back(t);
      if (chain.empty()) continue;
      auto it = products.find(chain);
      if (it == products.end()) {
        ExactAffine product;
        for (uint32_t t : chain) product = product.then(ExactAffine(pending_[t].m));
        it = products.emplace(chain, std::move(product)).first;
      }
      apply(it->second, out_.meshes[l]);
    }
    pending_.clear();
  }

 private:
  // The children that take part (not `%`, not `*`), 2D ones replaced by nothing with
  // OpenSCAD's warning (collectChildren3D).
  std::vector<Result> children_of(const Node& node) {
    std::vector<Result> out;
    for (const Node& c : node.children) {
      if (!geometry::participates(c)) continue;
      if (geometry::dimension_of(c) == Dimension::k2) {
        ctx_.warn(c, "Ignoring 2D child object for 3D operation");
        out.emplace_back();
        continue;
      }
      out.push_back(visit(c));
    }
    return out;
  }

  Result boolean(Expression::Kind kind, std::vector<Expression> operands, uint32_t first) {
    Result r;
    r.kind = Result::Kind::kBoolean;
    r.expression = Expression::operation(kind, std::move(operands));
    r.first_leaf = first;
    r.end_leaf = leaf_count();
    return r;
  }

  void transform(Result& r, const Matrix4& m, const Node& node) {
    if (r.kind == Result::Kind::kPolySet) {
      geometry::transform(r.ps, m);
    } else if (r.kind == Result::Kind::kBoolean) {
      // CGAL_Nef_polyhedron::transform: a singular matrix removes the object.
      if (eigen(m).determinant() == 0) {
        ctx_.warn(node, "Scaling a 3D object with 0 - removing object");
        r = {};
        return;
      }
      pending_.push_back({r.first_leaf, r.end_leaf, m});
    }
  }

  std::optional<Rgba> current_color() const {
    for (auto it = colors_.rbegin(); it != colors_.rend(); ++it)
      if (*it) return *it;
    return std::nullopt;
  }

  uint32_t leaf_count() const { return uint32_t(out_.meshes.size()); }

  const geometry::Context& ctx_;
  Compiled& out_;
  std::vector<std::optional<Rgba>> colors_;
  std::vector<PendingTransform> pending_;
};

// A top level that is 2D: the implicit union of the top-level statements as a Polygon2d.
geometry::Polygon2d evaluate_top_2d(const std::vector<const Node*>& tops, const geometry::Context& ctx) {
  if (tops.size() == 1) return geometry::evaluate_2d(*tops[0], ctx);
  Node group;
  group.name = "group";
  for (const Node* t : tops) group.children.push_back(*t);
  return geometry::evaluate_2d(group, ctx);
}

}  // namespace

const Node* find_root_modifier(const std::vector<Node>& roots) {
  // Pre-order, as find_root_tag in openscad.cc; `*` subtrees are not instantiated at all.
  std::vector<const Node*> todo;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) todo.push_back(&*it);
  while (!todo.empty()) {
    const Node* n = todo.back();
    todo.pop_back();
    if (n->modifiers & parser::kDisable) continue;
    if (n->modifiers & parser::kRoot) return n;
    for (auto it = n->children.rbegin(); it != n->children.rend(); ++it) todo.push_back(&*it);
  }
  return nullptr;
}

Compiled compile(const parser::Ast& ast, const geometry::Context& ctx) {
  Compiled out;
  std::vector<const Node*> tops;
  if (const Node* root = find_root_modifier(ast.roots)) {
    tops.push_back(root);
  } else {
    for (const Node& n : ast.roots)
      if (geometry::participates(n)) tops.push_back(&n);
  }
  for (const Node* t : tops)
    if (const Dimension d = geometry::dimension_of(*t); d != Dimension::kNone) {
      out.dimension = d;
      break;
    }
  if (out.dimension == Dimension::kNone) return out;
  if (out.dimension == Dimension::k2) {
    out.polygon = evaluate_top_2d(tops, ctx);
    return out;
  }
  Walker walk(ctx, out);
  std::vector<Result> results;
  for (const Node* t : tops) {
    if (geometry::dimension_of(*t) == Dimension::k2) {
      ctx.warn(*t, "Ignoring 2D child object for 3D operation");
      results.emplace_back();
      continue;
    }
    results.push_back(walk.visit(*t));
  }
  Result top = walk.union_of(std::move(results), 0);
  walk.finish();
  if (top.kind == Result::Kind::kPolySet) {
    // No boolean anywhere: OpenSCAD exports the PolySet as it is.
    out.through_cgal = false;
    out.meshes.push_back(triangulate_polyset(top.ps));
    out.provenance.push_back(top.from);
    out.expression = Expression::of_leaf(uint32_t(out.meshes.size() - 1));
  } else if (top.kind == Result::Kind::kBoolean) {
    out.expression = std::move(top.expression);
  }
  return out;
}

Compiled compile_subtree(const Node& node, const geometry::Context& ctx) {
  Compiled out;
  out.dimension = Dimension::k3;
  Walker walk(ctx, out);
  Result r = walk.visit(node);
  out.expression = walk.as_operand(r);
  walk.finish();
  return out;
}

}  // namespace csgeval::compile

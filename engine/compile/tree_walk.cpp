// The walk of compile.hpp, node by node as GeometryEvaluator (OpenSCAD 2021.01) visits them.
#include <Eigen/Dense>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>
#include <string_view>

#include "engine/compile/color.hpp"
#include "engine/compile/compile.hpp"
#include "engine/compile/leaf_mesh.hpp"
#include "engine/compile/nested_jobs.hpp"
#include "engine/compile/pending_transforms.hpp"
#include "engine/compile/provenance.hpp"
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

Eigen::Matrix4d eigen(const Matrix4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[r][c];
  return e;
}

// The node names of OpenSCAD 2021.01's .csg output that csgeval evaluates.
bool is_known(const Node& node) {
  static constexpr std::string_view kOthers[] = {"group", "union", "difference", "intersection", "multmatrix",
                                                 "color", "render", "square", "circle", "polygon", "text",
                                                 "projection", "offset"};
  return geometry::is_geometry_node(node) ||
         std::find(std::begin(kOthers), std::end(kOthers), node.name) != std::end(kOthers);
}

class Walker {
 public:
  Walker(const geometry::Context& ctx, Compiled& out, const BooleanEvaluator& nest, NestedJobs& jobs,
         FaceProvenance provenance)
      : ctx_(ctx), out_(out), nest_(nest), jobs_(jobs), provenance_(provenance) {}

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
    return Expression::of_leaf(add_leaf(std::move(*mesh), r.from));
  }

  // as_operand() of each child, in order. The PolySets among them are meshed side by side
  // (convex hulls of spheres are most of some models' meshing); each one's warnings are kept
  // apart and added in order, and the first failure in order is thrown after the warnings of
  // those before it: what a sequential walk reports.
  std::vector<Expression> operands_of(const std::vector<Result*>& children) {
    std::vector<size_t> polysets;
    for (size_t i = 0; i < children.size(); ++i)
      if (children[i]->kind == Result::Kind::kPolySet) polysets.push_back(i);
    std::vector<Expression> operands;
    if (polysets.size() < 2) {
      for (Result* c : children) operands.push_back(as_operand(*c));
      return operands;
    }
    std::vector<std::optional<TriangleMesh>> meshes(children.size());
    std::vector<Warnings> warnings(children.size());
    std::vector<std::exception_ptr> failures(children.size());
    tbb::parallel_for(size_t(0), polysets.size(), [&](size_t k) {
      const size_t i = polysets[k];
      const geometry::Context local{ctx_.file,        ctx_.folder,   warnings[i], ctx_.options,
                                    ctx_.evaluate_3d, ctx_.union_3d, ctx_.other_files};
      try {
        meshes[i] = operand_mesh(children[i]->ps, children[i]->from, local);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    });
    for (size_t i = 0; i < children.size(); ++i) {
      Result& c = *children[i];
      if (c.kind != Result::Kind::kPolySet) {
        operands.push_back(as_operand(c));
        continue;
      }
      for (const Warning& w : warnings[i].entries()) ctx_.warnings.append(w);
      if (failures[i]) std::rethrow_exception(failures[i]);
      operands.push_back(meshes[i] ? Expression::of_leaf(add_leaf(std::move(*meshes[i]), c.from)) : Expression::empty());
    }
    return operands;
  }

  // applyToChildren3D(UNION): the non-empty children; one passes through unchanged.
  Result union_of(std::vector<Result> children, uint32_t first) {
    std::vector<Result*> present;
    for (Result& c : children)
      if (!c.empty()) present.push_back(&c);
    if (present.empty()) return {};
    if (present.size() == 1) return std::move(*present[0]);
    return boolean(Expression::Kind::kUnion, operands_of(present), first);
  }

  // applyOperator3D: one child passes through; with more, an empty first child (difference) or
  // any empty child (intersection) makes the result empty.
  Result csg(bool difference, std::vector<Result> children, uint32_t first) {
    if (children.empty()) return {};
    if (children.size() == 1) return std::move(children[0]);
    if (children[0].empty()) return {};
    std::vector<Result*> present;
    for (Result& c : children) {
      if (c.empty()) {
        if (!difference) return {};
        continue;
      }
      present.push_back(&c);
    }
    return boolean(difference ? Expression::Kind::kDifference : Expression::Kind::kIntersection,
                   operands_of(present), first);
  }

  // The nested booleans' results in their leaves, then every pending transform applied to its
  // leaves.
  void finish() {
    jobs_.wait();
    for (uint32_t l = 0; l < job_of_leaf_.size(); ++l)
      if (job_of_leaf_[l] >= 0) {
        out_.meshes[l] = jobs_.take(uint32_t(job_of_leaf_[l]));
        out_.triangle_provenance[l] = jobs_.take_provenance(uint32_t(job_of_leaf_[l]));
        job_of_leaf_[l] = -1;
      }
    pending_.apply(0, leaf_count(), out_.meshes);
  }

 private:
  // A boolean under a transformation that moves doubles off their exact images (a rotation, a
  // general scale): its operands' faces meet exactly only in its own frame, so it is evaluated
  // there (OpenSCAD transforms its exact result) and its mesh becomes one leaf. Its evaluation
  // is a job (nested_jobs.hpp): it may run beside the rest of the walk; its leaf is filled when
  // the walk finishes, or by the job of the boolean it is a leaf of.
  void nest(Result& r, const Node& node) {
    Compiled sub;
    sub.dimension = Dimension::k3;
    std::vector<std::pair<uint32_t, uint32_t>> children;  // (leaf of sub, job)
    for (uint32_t l = r.first_leaf; l < r.end_leaf; ++l) {
      sub.meshes.push_back(std::move(out_.meshes[l]));
      sub.provenance.push_back(out_.provenance[l]);
      sub.triangle_provenance.push_back(std::move(out_.triangle_provenance[l]));
      out_.meshes[l] = {};
      out_.triangle_provenance[l] = {};
      if (l < job_of_leaf_.size() && job_of_leaf_[l] >= 0) {
        children.push_back({l - r.first_leaf, uint32_t(job_of_leaf_[l])});
        job_of_leaf_[l] = -1;
      }
    }
    sub.expression = shifted(std::move(r.expression), r.first_leaf);
    PendingTransforms transforms = pending_.take(r.first_leaf, r.end_leaf);
    NestedJobs::Finish finish;
    if (provenance_ == FaceProvenance::kTriangles)
      finish = [fallback = Provenance{"multmatrix", node.location, current_color()}](const TriangleMesh& mesh,
                                                                                       const Compiled& sub) {
        std::vector<Provenance> origin;
        for (const Provenance* p : face_provenance(mesh, sub)) origin.push_back(p ? *p : fallback);
        return origin;
      };
    const uint32_t leaf = add_leaf({}, {"multmatrix", node.location, current_color()});
    job_of_leaf_.resize(leaf_count(), -1);
    job_of_leaf_[leaf] = int(jobs_.start(std::move(sub), std::move(children), std::move(transforms), std::move(finish)));
    r.expression = Expression::of_leaf(leaf);
    r.first_leaf = leaf;
    r.end_leaf = leaf + 1;
  }

  static Expression shifted(Expression e, uint32_t first) {
    if (e.kind == Expression::Kind::kLeaf) e.leaf -= first;
    for (Expression& o : e.operands) o = shifted(std::move(o), first);
    return e;
  }

  uint32_t add_leaf(TriangleMesh mesh, Provenance from, std::vector<Provenance> per_triangle = {}) {
    out_.meshes.push_back(std::move(mesh));
    out_.provenance.push_back(std::move(from));
    out_.triangle_provenance.push_back(std::move(per_triangle));
    return leaf_count() - 1;
  }

  // The children that take part (not `%`, not `*`), 2D ones replaced by nothing with
  // OpenSCAD's warning (collectChildren3D).
  std::vector<Result> children_of(const Node& node) {
    std::vector<Result> out;
    for (const Node& c : node.children) {
      if (!geometry::participates(c)) continue;
      if (!is_known(c)) throw ctx_.error(c, c.name + "(): unsupported node");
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
      if (nest_ && !keeps_contacts(m) && r.end_leaf - r.first_leaf >= 2) nest(r, node);
      pending_.add(r.first_leaf, r.end_leaf, m);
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
  const BooleanEvaluator& nest_;
  NestedJobs& jobs_;
  const FaceProvenance provenance_;
  std::vector<int> job_of_leaf_;  // the job whose result a leaf will hold, or -1
  std::vector<std::optional<Rgba>> colors_;
  PendingTransforms pending_;
};

// Nested booleans run as concurrent jobs when this thread may have company.
bool concurrent_nests() { return tbb::this_task_arena::max_concurrency() > 1; }

// The walk; when it throws, its jobs are waited for, and a failure of one started before the
// walk's goes first (a sequential walk would have met it first).
template <typename Walk>
void walking(NestedJobs& jobs, Walk&& walk) {
  try {
    walk();
  } catch (...) {
    jobs.wait(std::current_exception(), jobs.started());
  }
}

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

Compiled compile(const parser::Ast& ast, const geometry::Context& ctx, const BooleanEvaluator& nest,
                 FaceProvenance provenance) {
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
  NestedJobs jobs(nest, ctx.warnings, concurrent_nests());
  Walker walk(ctx, out, nest, jobs, provenance);
  Result top;
  walking(jobs, [&] {
    std::vector<Result> results;
    for (const Node* t : tops) {
      if (!is_known(*t)) throw ctx.error(*t, t->name + "(): unsupported node");
      if (geometry::dimension_of(*t) == Dimension::k2) {
        ctx.warn(*t, "Ignoring 2D child object for 3D operation");
        results.emplace_back();
        continue;
      }
      results.push_back(walk.visit(*t));
    }
    top = walk.union_of(std::move(results), 0);
  });
  walk.finish();
  if (top.kind == Result::Kind::kPolySet) {
    // No boolean anywhere: OpenSCAD exports the PolySet as it is.
    out.through_cgal = false;
    out.meshes.push_back(triangulate_polyset(top.ps));
    out.provenance.push_back(top.from);
    out.triangle_provenance.emplace_back();
    out.expression = Expression::of_leaf(uint32_t(out.meshes.size() - 1));
  } else if (top.kind == Result::Kind::kBoolean) {
    out.expression = std::move(top.expression);
  }
  return out;
}

Compiled compile_subtree(const Node& node, const geometry::Context& ctx, const BooleanEvaluator& nest,
                         FaceProvenance provenance) {
  Compiled out;
  out.dimension = Dimension::k3;
  NestedJobs jobs(nest, ctx.warnings, concurrent_nests());
  Walker walk(ctx, out, nest, jobs, provenance);
  walking(jobs, [&] {
    Result r = walk.visit(node);
    out.expression = walk.as_operand(r);
  });
  walk.finish();
  return out;
}

}  // namespace csgeval::compile

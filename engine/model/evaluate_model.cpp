#include "engine/model/evaluate_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "engine/arrangement/program_formula.hpp"
#include "engine/compile/compile.hpp"
#include "engine/compile/same_solid.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "engine/geometry/memory_budget.hpp"
#include "engine/mesh/shell_orientation.hpp"
#include "engine/round/self_union.hpp"

namespace csgeval::compile {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool finite(const TriangleMesh& m) {
  for (const Vec3& v : m.vertices)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  return true;
}

// The figures of one evaluation of nested booleans added to the model's.
void add(ModelStats& total, const ModelStats& s) {
  total.seconds_arrangement += s.seconds_arrangement;
  total.seconds_extract += s.seconds_extract;
  total.seconds_merge += s.seconds_merge;
  total.seconds_round += s.seconds_round;
  total.boolean_calls += s.boolean_calls;
  total.dropped_operands += s.dropped_operands;
  total.same_operands += s.same_operands;
}

void add(ModelStats& total, const EvaluateStats& s) {
  total.seconds_arrangement += s.seconds_arrangement;
  total.seconds_extract += s.seconds_extract;
  total.seconds_merge += s.seconds_merge;
  total.seconds_round += s.seconds_round;
  ++total.boolean_calls;
}

// The union of meshes `node` made, as a compiled boolean (each operand's provenance is `node`).
Compiled union_of(const parser::Node& node, std::vector<TriangleMesh> operands) {
  Compiled c;
  c.dimension = geometry::Dimension::k3;
  std::vector<Expression> leaves;
  for (uint32_t l = 0; l < operands.size(); ++l) leaves.push_back(Expression::of_leaf(l));
  c.expression = Expression::operation(Expression::Kind::kUnion, std::move(leaves));
  c.provenance.assign(operands.size(), Provenance{node.name, node.location, std::nullopt});
  c.triangle_provenance.resize(operands.size());
  c.meshes = std::move(operands);
  return c;
}

Error out_of_memory_in_boolean(const geometry::Context& ctx, size_t operands, size_t triangles) {
  return Error(ctx.file + ": ran out of memory in the boolean of " + geometry::operand_count(operands) + " (" +
               geometry::short_number(double(triangles)) + " triangles; more than the machine has or the process may "
               "use)");
}

double engine_seconds(const ModelStats& s) {
  return s.seconds_arrangement + s.seconds_extract + s.seconds_merge + s.seconds_round;
}

}  // namespace

TriangleMesh evaluate_compiled(const Compiled& compiled, const geometry::Context& ctx, const ModelOptions& options,
                               ModelStats& stats, bool top_level) {
  const size_t n = compiled.meshes.size();
  std::vector<bool> absent(n, false);
  for (size_t l = 0; l < n; ++l) {
    if (compiled.meshes[l].empty()) absent[l] = true;
    else if (!finite(compiled.meshes[l])) {
      absent[l] = true;
      const Provenance& p = compiled.provenance[l];
      ctx.warnings.add(ctx.file_of(p.location), p.location, p.node + "(): non-finite coordinates after its transformations; removed");
    }
  }
  // Copies of a solid among an operation's operands are one operand (same_solid.hpp).
  const std::vector<uint32_t> same = same_solid_leaves(compiled);
  for (;;) {
    std::vector<uint32_t> operand_leaf;
    size_t same_dropped = 0;
    const Program program = build_program(compiled.expression, absent, operand_leaf, &same, &same_dropped);
    if (program.is_false()) return {};
    std::vector<TriangleMesh> subset;
    bool identity = operand_leaf.size() == n;
    for (size_t i = 0; identity && i < n; ++i) identity = operand_leaf[i] == i;
    if (!identity)
      for (uint32_t l : operand_leaf) subset.push_back(compiled.meshes[l]);
    const std::span<const TriangleMesh> operands = identity ? std::span<const TriangleMesh>(compiled.meshes) : subset;
    size_t triangles = 0;
    for (const TriangleMesh& m : operands) triangles += m.triangles.size();
    if (top_level) {
      stats.leaves = operands.size();
      stats.input_triangles = triangles;
    }
    if (options.on_phase)
      options.on_phase(std::string(top_level ? "boolean" : "nested boolean") + " of " + std::to_string(operands.size()) +
                       " operands (" + std::to_string(triangles) + " triangles)");
    geometry::check_boolean_budget(ctx, operands.size(), triangles);
    EvaluateStats es;
    EvaluateOptions engine = options.engine;
    engine.formula = arrangement::formula_of(program);
    try {
      TriangleMesh mesh = evaluate_boolean(operands, extract::inside_function(program), engine, &es);
      add(stats, es);
      stats.same_operands += same_dropped;  // of the evaluation that succeeded
      if (top_level) stats.top = es;
      return mesh;
    } catch (const arrangement::NotClosedError& e) {
      // OpenSCAD drops operands CGAL cannot convert; drop these and evaluate again.
      add(stats, es);
      if (e.operands().empty()) throw Error(std::string("internal error in the arrangement: ") + e.what());
      for (uint32_t op : e.operands()) {
        // The operand and the copies of it that were merged into it.
        const uint32_t solid = same[operand_leaf.at(op)];
        for (uint32_t l = solid; l < n; ++l) {
          if (same[l] != solid || absent[l]) continue;
          const Provenance& p = compiled.provenance[l];
          ctx.warnings.add(ctx.file_of(p.location), p.location,
                           p.node + "(): the mesh is not closed (its edges do not cancel); dropped from the boolean, "
                                    "as OpenSCAD 2021.01 does");
          absent[l] = true;
          ++stats.dropped_operands;
        }
      }
    } catch (const arrangement::ArrangementError& e) {
      throw Error(std::string("internal error in the arrangement: ") + e.what());
    } catch (const round::RoundingError& e) {
      throw Error(std::string("internal error in rounding to doubles: ") + e.what());
    } catch (const std::bad_alloc&) {
      throw out_of_memory_in_boolean(ctx, operands.size(), triangles);
    } catch (const std::length_error&) {  // a std::vector asked for more than it can index
      throw out_of_memory_in_boolean(ctx, operands.size(), triangles);
    }
  }
}

Model evaluate_model(const parser::Ast& ast, const std::filesystem::path& folder, Warnings& warnings,
                     const ModelOptions& options, ModelStats* stats_out) {
  ModelStats local;
  ModelStats& stats = stats_out ? *stats_out : local;
  geometry::Context ctx{ast.file, folder, warnings, options.geometry};
  ctx.other_files = &ast.other_files;
  // The geometry's seam for 3D booleans below barrier nodes: compiled and evaluated on their own.
  // Booleans under rotations are evaluated on their own, in their own frame (compile.hpp).
  const FaceProvenance provenance = options.face_provenance ? FaceProvenance::kTriangles : FaceProvenance::kLeaf;
  // Nested booleans may run on several threads at once (nested_jobs.hpp): each gathers its
  // figures on its own and adds them under the lock; only the walk's thread shows progress.
  std::mutex stats_lock;
  const auto merged = [&](const ModelStats& s) {
    std::lock_guard lock(stats_lock);
    add(stats, s);
  };
  const std::thread::id walk_thread = std::this_thread::get_id();
  ModelOptions quiet = options;
  quiet.on_phase = nullptr;
  // A nested or barrier boolean, its figures added to the model's.
  const auto evaluate_nested = [&](const Compiled& sub, const geometry::Context& c) {
    const bool walk = std::this_thread::get_id() == walk_thread;
    ModelStats s;
    TriangleMesh mesh = evaluate_compiled(sub, c, walk ? options : quiet, s, false);
    merged(s);
    if (walk && options.on_phase) options.on_phase("meshing");
    return mesh;
  };
  const BooleanEvaluator nest = [&](const Compiled& sub, Warnings& messages) {
    const geometry::Context local{ctx.file,        ctx.folder,   messages,         ctx.options,
                                  ctx.evaluate_3d, ctx.union_3d, ctx.other_files};
    return evaluate_nested(sub, local);
  };
  ctx.evaluate_3d = [&](const parser::Node& node) {
    return evaluate_nested(compile_subtree(node, ctx, nest, provenance), ctx);
  };
  ctx.union_3d = [&](const parser::Node& node, std::vector<TriangleMesh> operands) {
    return evaluate_nested(union_of(node, std::move(operands)), ctx);
  };
  if (options.on_phase) options.on_phase("meshing");
  const auto t0 = std::chrono::steady_clock::now();
  Model model;
  try {
    model.compiled = compile(ast, ctx, nest, provenance);
  } catch (const std::bad_alloc&) {  // outside any one node's meshing (those name their node)
    throw Error(ast.file + ": ran out of memory while meshing (more than the machine has or the process may use)");
  }
  model.dimension = model.compiled.dimension;
  // (With nested booleans on several threads their seconds may add up to more than the wall's.)
  stats.seconds_meshing = std::max(0.0, seconds_since(t0) - engine_seconds(stats));
  if (model.dimension == geometry::Dimension::k2) model.polygon = std::move(model.compiled.polygon);
  if (model.dimension == geometry::Dimension::k3) {
    model.mesh = evaluate_compiled(model.compiled, ctx, options, stats, true);
    // Rounding may leave a sliver shell nested inside the solid with the solid's orientation;
    // the self-union of the result (winding 2 there) removes it.
    stats.misoriented_shells = misoriented_shells(model.mesh);
    if (stats.misoriented_shells > 0) {
      if (options.on_phase) options.on_phase("resolving nested shells");
      EvaluateStats es;
      try {
        model.mesh = round::self_union(std::move(model.mesh), options.engine, &es);
      } catch (const std::bad_alloc&) {
        throw Error(ast.file + ": ran out of memory while resolving nested shells");
      } catch (const std::exception& e) {
        throw Error(std::string("internal error while resolving nested shells: ") + e.what());
      }
      add(stats, es);
    }
  }
  return model;
}

}  // namespace csgeval::compile

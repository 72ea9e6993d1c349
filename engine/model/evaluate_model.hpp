// The library's top-level entry: a parsed .csg file -> its solid (or its 2D outlines), through
// compile (leaves + one boolean expression) and one call of the boolean engine. The 3D booleans
// below barrier nodes (hull, minkowski, resize, projection over a union, ...) are evaluated the
// same way, each in its own call, when the geometry asks for them (Context::evaluate_3d).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "engine/compile/compiled.hpp"
#include "engine/evaluate.hpp"
#include "engine/geometry/context.hpp"
#include "parser/ast.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::compile {

struct ModelOptions {
  geometry::Options geometry;  // snap_to_grid = true: OpenSCAD's 2^-20 grid (compatibility)
  EvaluateOptions engine;
  // Each result triangle's leaf node and color (compile::face_provenance, for colors and
  // sources) also through nested booleans; without it a nested result's faces are its own.
  bool face_provenance = false;
  // Told what is being done ("meshing", "boolean of 12 operands ..."), for a progress line.
  std::function<void(const std::string&)> on_phase{};
};

struct ModelStats {
  double seconds_meshing = 0;  // the tree walk and every leaf/barrier mesh (nested booleans excluded)
  // Summed over every call of the boolean engine.
  double seconds_arrangement = 0, seconds_extract = 0, seconds_merge = 0, seconds_round = 0;
  size_t boolean_calls = 0;     // calls of evaluate_boolean (the top level and nested ones)
  size_t leaves = 0;            // operands of the top-level expression
  size_t input_triangles = 0;   // their triangles
  size_t dropped_operands = 0;  // operands that are not closed, dropped as OpenSCAD does
  size_t same_operands = 0;     // copies of a sibling operand's solid, merged into it (same_solid.hpp)
  size_t misoriented_shells = 0;  // nested shells in the engine's result, resolved by a self-union
  EvaluateStats top;            // the top-level call
};

struct Model {
  geometry::Dimension dimension = geometry::Dimension::kNone;  // kNone: nothing to render
  TriangleMesh mesh;             // k3: closed, without self-intersections; may be empty
  geometry::Polygon2d polygon;   // k2
  Compiled compiled;             // the leaves and the expression (for provenance)
};

// `file` names the input in messages; imports are relative to `folder`. Throws csgeval::Error for
// bad input and for internal failures of the engine (named as such).
Model evaluate_model(const parser::Ast& ast, const std::filesystem::path& folder, Warnings& warnings,
                     const ModelOptions& options = {}, ModelStats* stats = nullptr);

// The expression of `compiled` evaluated by the engine; operands the engine finds not closed are
// dropped (the empty set) with a warning and the evaluation is repeated.
TriangleMesh evaluate_compiled(const Compiled& compiled, const geometry::Context& ctx, const ModelOptions& options,
                               ModelStats& stats, bool top_level);

}  // namespace csgeval::compile

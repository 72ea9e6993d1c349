// The library entry point of the boolean engine: N operand meshes and a boolean function of
// their winding numbers, in one arrangement, one extraction, one rounding.
#pragma once

#include <optional>
#include <span>

#include "engine/arrangement/arrangement.hpp"
#include "engine/extract/extract.hpp"
#include "engine/mesh/triangle_mesh.hpp"
#include "engine/round/round.hpp"

namespace csgeval {

struct EvaluateOptions {
  bool merge_coplanar = true;  // Lévy 2.2.4
  // Operands known free of self-intersections and T-junctions (see ArrangementOptions).
  std::vector<bool> clean_operands;
  // `inside` as a formula (the compiled Program's): enables culling.
  std::optional<arrangement::BooleanFormula> formula;
  // Culling's parameters, and culling even where it would not pay (tests).
  arrangement::CullOptions cull = arrangement::CullOptions::from_environment();
  bool always_cull = arrangement::always_cull_from_environment();
  arrangement::TriangleCulling triangle_culling = arrangement::triangle_culling_from_environment();
};

struct EvaluateStats {
  arrangement::ArrangementStats arrangement;
  round::RoundStats rounding;
  double seconds_arrangement = 0, seconds_extract = 0, seconds_merge = 0, seconds_round = 0;
  size_t output_triangles = 0;
};

TriangleMesh evaluate_boolean(std::span<const TriangleMesh> operands, const extract::InsideFunction& inside,
                              const EvaluateOptions& options = {}, EvaluateStats* stats = nullptr);

}  // namespace csgeval

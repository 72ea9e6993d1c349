#include "engine/evaluate.hpp"

#include <chrono>

#include "engine/extract/coplanar_merge.hpp"

namespace csgeval {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

TriangleMesh evaluate_boolean(std::span<const TriangleMesh> operands, const extract::InsideFunction& inside,
                              const EvaluateOptions& options, EvaluateStats* stats_out) {
  EvaluateStats local;
  EvaluateStats& stats = stats_out ? *stats_out : local;
  auto t0 = std::chrono::steady_clock::now();
  arrangement::ArrangementOptions arrangement_options;
  arrangement_options.clean_operands = options.clean_operands;
  if (options.formula) arrangement_options.formula = &*options.formula;
  arrangement_options.cull = options.cull;
  arrangement_options.always_cull = options.always_cull;
  arrangement::Arrangement arr = arrangement::build_arrangement(operands, arrangement_options);
  stats.arrangement = arr.stats;
  stats.seconds_arrangement = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  std::vector<uint32_t> faces;
  auto triangles = extract::extract_boundary(arr, inside, &faces);
  stats.seconds_extract = seconds_since(t0);
  if (options.merge_coplanar) {
    t0 = std::chrono::steady_clock::now();
    triangles = extract::merge_coplanar(arr, triangles, faces);
    stats.seconds_merge = seconds_since(t0);
  }
  // Rounding reads only the vertices: the faces, patches and cells go first (rounding's
  // allocations then reuse their memory instead of faulting in fresh pages).
  arr.faces = {};
  arr.patches = {};
  arr.cells = {};
  faces = {};
  t0 = std::chrono::steady_clock::now();
  TriangleMesh mesh = round::round_solid(arr, triangles, &stats.rounding);
  stats.seconds_round = seconds_since(t0);
  stats.output_triangles = mesh.triangles.size();
  return mesh;
}

}  // namespace csgeval

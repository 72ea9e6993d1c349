#include "engine/evaluate.hpp"

#include <chrono>

#include "engine/extract/coplanar_merge.hpp"
#include "engine/mesh/mesh_checks.hpp"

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
  arrangement_options.triangle_culling = options.triangle_culling;
  arrangement::Arrangement arr = arrangement::build_arrangement(operands, arrangement_options);
  stats.seconds_arrangement = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  std::vector<uint32_t> faces;
  auto triangles = extract::extract_boundary(arr, inside, &faces);
  stats.seconds_extract = seconds_since(t0);
  // The exact boundary of a union of cells always closes. When it does not, the arrangement is
  // wrong: a culled one is built again in full (culling is an optimization and must never cost
  // a solid); a full one is an internal error, never an open result.
  if (!edges_cancel(triangles)) {
    if (!arr.stats.culled) throw arrangement::ArrangementError("the exact result is not closed");
    t0 = std::chrono::steady_clock::now();
    arrangement_options.formula = nullptr;
    arr = arrangement::build_arrangement(operands, arrangement_options);
    arr.stats.culling_undone = true;
    stats.seconds_arrangement += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    triangles = extract::extract_boundary(arr, inside, &faces);
    stats.seconds_extract += seconds_since(t0);
    if (!edges_cancel(triangles)) throw arrangement::ArrangementError("the exact result is not closed");
  }
  stats.arrangement = arr.stats;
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

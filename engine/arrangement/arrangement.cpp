#include "engine/arrangement/arrangement.hpp"

#include <chrono>

#include "engine/arrangement/cells.hpp"
#include "engine/arrangement/corefine.hpp"
#include "engine/arrangement/edge_fans.hpp"
#include "engine/arrangement/face_merge.hpp"
#include "engine/arrangement/operand_checks.hpp"
#include "engine/arrangement/patches.hpp"

namespace csgeval::arrangement {

namespace {

// Seconds since `t`, which is then reset to now.
double lap(std::chrono::steady_clock::time_point& t) {
  auto now = std::chrono::steady_clock::now();
  double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// `claimed`: operands the caller says are clean; the others are clean when proven so.
Arrangement build(std::span<const TriangleMesh> operands, const std::vector<bool>& claimed) {
  Arrangement arr;
  auto t = std::chrono::steady_clock::now();
  arr.soup = std::make_unique<Soup>(make_soup(operands));
  arr.stats.input_triangles = arr.soup->triangles.size();
  const std::vector<OperandFacts> facts = check_operands(*arr.soup);
  std::vector<bool> clean(facts.size());
  for (size_t i = 0; i < facts.size(); ++i) {
    clean[i] = facts[i].clean || (i < claimed.size() && claimed[i]);
    arr.stats.clean_operands += clean[i];
  }
  arr.stats.seconds_soup = lap(t);
  {
    Corefinement co = corefine(*arr.soup, clean);
    arr.stats.seconds_corefine = lap(t);
    arr.stats.candidate_pairs = co.stats.candidate_pairs;
    arr.stats.intersecting_pairs = co.stats.intersecting_pairs;
    arr.stats.remeshed_triangles = co.stats.remeshed_triangles;
    arr.vertices = std::move(co.vertices);
    arr.faces = merge_faces(co.faces, uint32_t(arr.vertices.size()));
  }  // the co-refined faces go now: later phases reuse their memory
  arr.stats.faces = arr.faces.size();
  arr.stats.seconds_faces = lap(t);
  EdgeFans fans = build_edge_fans(arr.faces, uint32_t(arr.vertices.size()));
  check_closed(fans, arr.faces);
  arr.stats.seconds_fans = lap(t);
  arr.patches = build_patches(arr.faces, fans);
  arr.stats.seconds_patches = lap(t);
  build_cells(arr, fans);
  arr.stats.seconds_cells = lap(t);
  return arr;
}

}  // namespace

Arrangement build_arrangement(std::span<const TriangleMesh> operands, const ArrangementOptions& options) {
  bool trusting = false;
  for (bool c : options.clean_operands) trusting |= c;
  if (!trusting) return build(operands, {});  // only what is proven
  try {
    return build(operands, options.clean_operands);
  } catch (const NotClosedError&) {
  } catch (const ArrangementError&) {
  }
  // An operand claimed clean was not (it had self-intersections or T-junctions).
  return build(operands, {});
}

}  // namespace csgeval::arrangement

// The mesh arrangement of N operands (Zhou et al. 2016): the co-refined faces, grouped into
// patches (faces joined by manifold edges), the cells of space the patches bound, and the
// winding-number vector of every cell. Any boolean function of the winding numbers is then
// extracted from it without further geometry.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/arrangement/cull_tree.hpp"
#include "engine/arrangement/lazy_point.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::arrangement {

// Thrown when operands are not PWN (piecewise-constant winding number: closed, possibly
// self-intersecting): their boundary does not cancel along some edge.
class NotClosedError : public std::runtime_error {
 public:
  NotClosedError(std::vector<uint32_t> operands, const std::string& what)
      : std::runtime_error(what), operands_(std::move(operands)) {}
  const std::vector<uint32_t>& operands() const { return operands_; }

 private:
  std::vector<uint32_t> operands_;
};

// Thrown when an invariant of the construction fails (a bug, never bad input).
class ArrangementError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

struct ArrangementFace {
  std::array<uint32_t, 3> v;  // vertices; the face's normal follows this order
  uint32_t parent;            // a soup triangle it lies in (for its plane)
  WindingVector jump;         // w(back) - w(front): the operands' boundaries it carries
  uint32_t patch = 0;
  bool flipped = false;       // orientation opposite to its patch's
};

struct Patch {
  std::vector<uint32_t> faces;
  WindingVector jump;  // in the patch's orientation
  uint32_t component = 0;
  uint32_t front_cell = 0, back_cell = 0;  // the cells its normal points to / away from
  // Culled arrangements: the function's value on each side, classified directly (no cells).
  bool front_inside = false, back_inside = false;
};

struct Cell {
  uint32_t component = 0;
  WindingVector winding;
};

struct ArrangementStats {
  size_t input_triangles = 0;
  size_t clean_operands = 0;  // proven (or claimed) free of self-intersections: own pairs not tested
  size_t candidate_pairs = 0;
  size_t intersecting_pairs = 0;
  size_t remeshed_triangles = 0;
  size_t faces = 0;
  size_t nonmanifold_edges = 0;
  size_t components = 0;
  // Culling (cull_tree.hpp): whether it applied, the tree's leaves (dead ones: the function is
  // constant there), (leaf, kept triangle) incidences, triangles kept nowhere, cuts at walls.
  bool culled = false;
  bool culled_by_triangles = false;  // culled whole triangles (triangle_cull.hpp), no tree
  // A culled arrangement whose result did not close, built again in full (engine/evaluate.cpp);
  // never seen outside a bug, counted so that the benchmarks and the fuzzers show it.
  bool culling_undone = false;
  size_t cull_leaves = 0, cull_dead_leaves = 0, cull_plane_leaves = 0, kept_incidences = 0, culled_triangles = 0,
         wall_segments = 0;
  // Seconds per phase (for --stats and the benchmarks); seconds_cells: cells and winding
  // numbers, or the culled patches' classification.
  double seconds_soup = 0, seconds_cull = 0, seconds_corefine = 0, seconds_faces = 0, seconds_fans = 0,
         seconds_patches = 0, seconds_cells = 0;
};

struct Arrangement {
  std::unique_ptr<Soup> soup;       // owned: vertices refer to it
  std::vector<LazyPoint> vertices;  // lexicographically increasing
  std::vector<ArrangementFace> faces;
  std::vector<Patch> patches;
  std::vector<Cell> cells;
  uint32_t component_count = 0;
  bool classified = false;  // culled: patches carry their sides' values, there are no cells
  ArrangementStats stats;

  // Distinct regions of space: each component's unbounded cell is a cell of what surrounds it.
  size_t region_count() const { return component_count == 0 ? 1 : cells.size() - component_count + 1; }
};

// (Experiments, fuzzing the culling) CSGEVAL_CULL_ALWAYS set: culling even where it would not pay.
bool always_cull_from_environment();
// Culling by whole triangles (triangle_cull.hpp): where it pays (kAuto), wherever it can
// classify (kAlways, tests), or never. CSGEVAL_TRIANGLE_CULL=always|never (experiments).
enum class TriangleCulling { kAuto, kAlways, kNever };
TriangleCulling triangle_culling_from_environment();

struct ArrangementOptions {
  // Operands known to be free of self-intersections and T-junctions: pairs of their own
  // triangles are not tested, which is most of the work. (Operands proven clean, see
  // operand_checks.hpp, need no claim.) When the result shows a claim was wrong, the
  // arrangement is built again without the claims.
  std::vector<bool> clean_operands;
  // The boolean function to be extracted, when known as a formula: geometry that cannot be on
  // its result's boundary is culled before co-refinement (cull_tree.hpp).
  const BooleanFormula* formula = nullptr;
  // The culling tree's parameters (tests: small leaves, deep trees), and culling even where it
  // would not pay (tests).
  CullOptions cull = CullOptions::from_environment();
  bool always_cull = always_cull_from_environment();
  TriangleCulling triangle_culling = triangle_culling_from_environment();
  // When set, only these pairs of triangles are intersected: the caller knows that every other
  // pair meets at most in corners or an edge they share by index (rounding's repair, which found
  // the crossing pairs exactly). A triangle is named by its index in the operands' triangles
  // taken one operand after another. No culling then.
  const std::vector<std::pair<uint32_t, uint32_t>>* only_pairs = nullptr;
};

// Builds the arrangement of the operands (each a PWN triangle mesh). Throws NotClosedError.
Arrangement build_arrangement(std::span<const TriangleMesh> operands, const ArrangementOptions& options = {});

}  // namespace csgeval::arrangement

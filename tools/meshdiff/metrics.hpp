// The figures by which DESIGN.md ("How a result is judged") compares a result with a reference:
// volume, area, bounding box, symmetric Hausdorff distance, components, shells, Euler
// characteristic, closedness, degenerate triangles, self-intersections.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::tools {

struct MeshFigures {
  size_t vertices = 0, triangles = 0;
  double volume = 0, area = 0;
  std::array<Vec3, 2> bbox{};  // min, max (zeros for an empty mesh)
  size_t components = 0;       // connected through shared vertices (equal coordinates)
  size_t shells = 0;           // connected through shared edges
  long euler = 0;              // V - E + F after merging equal coordinates
  bool closed = false;         // every edge cancels
  size_t degenerate_triangles = 0;
  size_t self_intersections = 0;  // pairs of triangles (exact test; 0 when not tested)
  size_t misoriented_shells = 0;  // shells whose outside is not at winding number 0 (when tested)
  bool valid() const {
    return closed && degenerate_triangles == 0 && self_intersections == 0 && misoriented_shells == 0;
  }
};

MeshFigures mesh_figures(const TriangleMesh& mesh, bool test_self_intersections = true);

// DESIGN.md's tolerances.
struct Tolerances {
  double volume = 1e-6, area = 1e-6;  // relative
  double bbox = 1e-6;                 // of the reference's diagonal
  double hausdorff = 1e-5;            // of the reference's diagonal
};

struct Comparison {
  MeshFigures result, reference;
  double volume_rel = 0, area_rel = 0;  // |a - b| / |b|
  double bbox_rel = 0;                  // largest corner difference / diagonal of b
  double hausdorff = 0, hausdorff_rel = 0;
  size_t hausdorff_samples = 0;
  std::vector<std::string> differences;  // the criteria that fail, e.g. "volume", "euler"
  bool match() const { return differences.empty(); }
};

// `result` against `reference` (the reference is not tested for self-intersections).
Comparison compare_meshes(const TriangleMesh& result, const TriangleMesh& reference, const Tolerances& tol = {});

// Sampled symmetric Hausdorff distance between the two surfaces: every vertex, edge midpoint and
// triangle centroid of each (and area-weighted random points on small meshes) against the other
// surface (AABB trees; exactly collinear triangles count as their longest edge). A lower bound
// of the exact distance; `samples` receives the count.
double hausdorff_distance(const TriangleMesh& a, const TriangleMesh& b, size_t* samples = nullptr);

// For each triangle of `a`, the largest distance of its vertices, edge midpoints and centroid to
// the surface of `b` (infinity when `b` is empty): where the two surfaces part.
std::vector<double> face_distances(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace csgeval::tools

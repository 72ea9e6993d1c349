// The exact oracle: CGAL's Nef_polyhedron_3 over Gmpq (as OpenSCAD's CGAL backend), with the
// exact volume of its result. Kept in one translation unit: CGAL Nef headers are heavy.
#pragma once

#include <gmpxx.h>

#include <memory>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::testing {

enum class NefOperation { Union, Intersection, Difference };  // Difference: first minus the rest

// Each solid must be a closed, non-self-intersecting, outward-oriented mesh.
mpq_class nef_volume(const std::vector<TriangleMesh>& solids, NefOperation op);

// A Nef_polyhedron_3 over Gmpq read as a regularized solid (the closure of its interior after
// every operation, as a solid modeller's result is), for evaluating whole CSG trees exactly.
// Lower-dimensional leftovers are kept but never read (CGAL's regularization() can corrupt a
// non-manifold Nef, nef_oracle.cpp).
class ExactSolid {
 public:
  ExactSolid();  // empty
  explicit ExactSolid(const TriangleMesh& closed_mesh);
  // The convex hull of the solids' vertices (exact; empty when they span no volume).
  static ExactSolid hull(const std::vector<ExactSolid>& solids);
  ExactSolid joined(const ExactSolid& other) const;
  ExactSolid intersected(const ExactSolid& other) const;
  ExactSolid subtracted(const ExactSolid& other) const;
  mpq_class volume() const;  // exact, >= 0
  bool empty() const;
  // Whether every vertex coordinate is a multiple of 2^-bits (OpenSCAD's grid snapping of
  // boolean operands, 2^-20, leaves such a solid as it is).
  bool vertices_on_grid(int bits) const;
  size_t vertex_count() const;

  struct Nef;  // the CGAL type, kept out of this header

 private:
  std::shared_ptr<const Nef> nef_;
};

}  // namespace csgeval::testing

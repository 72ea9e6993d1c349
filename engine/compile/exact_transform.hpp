// The transformations above a boolean, applied as OpenSCAD applies them to its exact Nef result
// (CGAL_Nef_polyhedron::transform with the matrix's doubles as exact numbers): the matrices
// compose exactly, each coordinate is computed exactly and rounded once to the nearest double.
// Composing in doubles instead moves points that lie exactly on a plane such as x = 0 by ~1e-13,
// and faces that touch there would then cross (slivers, spurious voids).
#pragma once

#include <array>

#include "engine/geometry/operations.hpp"
#include "engine/mesh/triangle_mesh.hpp"
#include "kernel/big_float.hpp"

namespace csgeval::compile {

class ExactAffine {
 public:
  ExactAffine();  // the identity
  explicit ExactAffine(const geometry::Matrix4& m);  // rows 0..2; the last row is (0, 0, 0, 1)

  // outer * this: this transformation, then `outer`.
  ExactAffine then(const ExactAffine& outer) const;
  // The exact image of v, each coordinate rounded to the nearest double (ties to even).
  Vec3 apply(const Vec3& v) const;
  // The sign of the determinant of the linear part.
  kernel::Sign determinant_sign() const;
  const kernel::BigFloat& entry(int row, int column) const { return m_[row][column]; }

 private:
  std::array<std::array<kernel::BigFloat, 4>, 3> m_;
};

// The nearest double of an exact dyadic number (ties to even).
double nearest_double(const kernel::BigFloat& x);

// ExactAffine::apply for many points: each coordinate computed in double-double arithmetic with
// a rigorous bound on its error, and taken when the bound proves which double is nearest; only
// the points where it cannot (a coordinate within the bound of halfway between two doubles, or
// of zero, as where the exact image is 0) are computed exactly. The same doubles as apply().
class RoundedImage {
 public:
  explicit RoundedImage(const ExactAffine& t);
  Vec3 operator()(const Vec3& v) const;

 private:
  struct Entry {
    double hi, lo, err;  // the entry is hi + lo + e, |e| <= err
  };
  const ExactAffine& exact_;
  std::array<std::array<Entry, 4>, 3> m_;
};

// Applies t to every vertex; a mirroring t reverses the triangles (as PolySet::transform).
void apply(const ExactAffine& t, TriangleMesh& mesh);

}  // namespace csgeval::compile

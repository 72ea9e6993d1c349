// A solid's faces as CGAL's Nef_polyhedron_3 has them (maximal planar regions, however the
// surface was triangulated), each as its boundary cycles of exact vertices in the order that
// keeps the solid on one side: comparing them compares the surface and its orientation, not only
// the vertex set.
#pragma once

#include <string>
#include <vector>

#include "tests/geometry/reference.hpp"

namespace csgeval::geometry::test {

// A cycle starts at its least vertex; a face's cycles (outer boundary and holes) are sorted.
using FaceCycle = std::vector<ExactPoint>;
using NefFace = std::vector<FaceCycle>;

// The boundary faces of OpenSCAD's .nef3 export (sorted).
std::vector<NefFace> nef3_faces(const std::string& nef3);
// The boundary faces of the Nef polyhedron of a closed mesh (sorted).
std::vector<NefFace> nef_faces(const TriangleMesh& mesh);

std::string describe_faces(const std::vector<NefFace>& ours, const std::vector<NefFace>& ref);

}  // namespace csgeval::geometry::test

// Exact coplanarity of a face's vertices (CGAL's filtered exact predicates), the condition under
// which CGAL 2021's Nef construction accepts a polygon of more than 3 vertices.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "engine/geometry/planarity.hpp"

namespace csgeval::geometry {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

bool is_exactly_planar(std::span<const Vec3> poly) {
  if (poly.size() <= 3) return true;
  const K::Point_3 p0(poly[0].x, poly[0].y, poly[0].z);
  // Two more points that span a plane with p0; a face whose points are all collinear has a zero
  // Newell normal, which CGAL's check accepts.
  size_t a = 1;
  const K::Point_3 pa(poly[a].x, poly[a].y, poly[a].z);
  size_t b = 2;
  for (; b < poly.size(); ++b)
    if (!CGAL::collinear(p0, pa, K::Point_3(poly[b].x, poly[b].y, poly[b].z))) break;
  if (b == poly.size()) return true;
  const K::Point_3 pb(poly[b].x, poly[b].y, poly[b].z);
  for (size_t i = 2; i < poly.size(); ++i)
    if (!CGAL::coplanar(p0, pa, pb, K::Point_3(poly[i].x, poly[i].y, poly[i].z))) return false;
  return true;
}

}  // namespace csgeval::geometry

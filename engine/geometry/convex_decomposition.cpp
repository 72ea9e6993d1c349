// Convex parts of a closed solid, as OpenSCAD 2021.01's minkowski gets them: CGAL's
// convex_decomposition_3 on the exact Nef polyhedron, each bounded marked volume a part. (The
// Minkowski sum of a union is the union of the sums of its parts, so which decomposition CGAL
// picks does not change the result.) CGAL's Nef headers are heavy: this file holds them alone.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_decomposition_3.h>

#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;
}  // namespace

std::vector<std::vector<Vec3>> convex_parts(const TriangleMesh& solid) {
  std::vector<Kernel::Point_3> points;
  points.reserve(solid.vertices.size());
  for (const Vec3& p : solid.vertices) points.emplace_back(p.x, p.y, p.z);
  std::vector<std::vector<size_t>> faces;
  faces.reserve(solid.triangles.size());
  for (const Triangle& t : solid.triangles) faces.push_back({t[0], t[1], t[2]});
  Polyhedron polyhedron;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, polyhedron);
  if (polyhedron.empty() || !polyhedron.is_closed()) return {};
  Nef nef(polyhedron);
  CGAL::convex_decomposition_3(nef);
  std::vector<std::vector<Vec3>> parts;
  // The first volume is the unbounded outside.
  for (auto volume = ++nef.volumes_begin(); volume != nef.volumes_end(); ++volume) {
    if (!volume->mark()) continue;
    Polyhedron part;
    nef.convert_inner_shell_to_polyhedron(volume->shells_begin(), part);
    std::vector<Vec3> vertices;
    vertices.reserve(part.size_of_vertices());
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v)
      vertices.push_back({CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                          CGAL::to_double(v->point().z())});
    parts.push_back(std::move(vertices));
  }
  return parts;
}

}  // namespace csgeval::geometry

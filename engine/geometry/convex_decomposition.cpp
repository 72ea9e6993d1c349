// Convex parts of a closed solid, as OpenSCAD 2021.01's minkowski gets them: CGAL's
// convex_decomposition_3 on the exact Nef polyhedron, each bounded marked volume a part. (The
// Minkowski sum of a union is the union of the sums of its parts, so which decomposition CGAL
// picks does not change the result.) CGAL's Nef headers are heavy: this file holds them alone.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_decomposition_3.h>

#include <map>

#include <numeric>

#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;
}  // namespace

namespace {

// The triangles of each shell (edge-connected component), by union-find over shared edges.
std::vector<std::vector<size_t>> shells_of(const TriangleMesh& solid) {
  std::vector<size_t> parent(solid.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](size_t t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  std::map<std::pair<uint32_t, uint32_t>, size_t> edge_owner;
  for (size_t t = 0; t < solid.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = solid.triangles[t][k], b = solid.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, fresh] = edge_owner.emplace(std::make_pair(a, b), t);
      if (!fresh) parent[find(t)] = find(it->second);
    }
  std::map<size_t, std::vector<size_t>> by_root;
  for (size_t t = 0; t < solid.triangles.size(); ++t) by_root[find(t)].push_back(t);
  std::vector<std::vector<size_t>> shells;
  for (auto& [root, tris] : by_root) shells.push_back(std::move(tris));
  return shells;
}

// The region one closed shell encloses, whichever way it faces (a cavity's shell faces inward).
bool enclosed_region(const TriangleMesh& solid, const std::vector<size_t>& shell, Nef& region) {
  // Only the shell's own vertices: an isolated vertex breaks the Nef conversion.
  std::vector<Kernel::Point_3> points;
  std::map<uint32_t, size_t> index;
  std::vector<std::vector<size_t>> faces;
  faces.reserve(shell.size());
  for (size_t t : shell) {
    std::vector<size_t> face;
    for (uint32_t v : solid.triangles[t]) {
      auto [it, fresh] = index.emplace(v, points.size());
      if (fresh) points.emplace_back(solid.vertices[v].x, solid.vertices[v].y, solid.vertices[v].z);
      face.push_back(it->second);
    }
    faces.push_back(std::move(face));
  }
  Polyhedron polyhedron;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, polyhedron);
  if (polyhedron.empty() || !polyhedron.is_closed()) return false;
  if (!CGAL::Polygon_mesh_processing::is_outward_oriented(polyhedron))
    CGAL::Polygon_mesh_processing::reverse_face_orientations(polyhedron);
  region = Nef(polyhedron);
  return true;
}

}  // namespace

std::vector<std::vector<Vec3>> convex_parts(const TriangleMesh& solid) {
  // OpenSCAD decomposes the Nef polyhedron of the boolean result, voids included. From the
  // mesh: the symmetric difference of the regions its shells enclose (the shells do not cross,
  // so a cavity's shell removes its region from the one around it).
  Nef nef;
  for (const std::vector<size_t>& shell : shells_of(solid)) {
    Nef region;
    if (!enclosed_region(solid, shell, region)) return {};
    nef = nef.symmetric_difference(region);
  }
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

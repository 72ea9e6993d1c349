#include "tools/meshdiff/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "engine/mesh/shell_orientation.hpp"
#include "engine/mesh/mesh_builder.hpp"
#include "engine/mesh/mesh_checks.hpp"

namespace csgeval::tools {

namespace {

// One index per position, so that shells do not depend on how a writer numbered vertices.
TriangleMesh by_position(const TriangleMesh& m) {
  MeshBuilder b;
  for (const Triangle& t : m.triangles) b.triangle(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
  return b.take();
}

// Triangles connected through shared edges (any number of triangles at an edge).
size_t count_shells(const TriangleMesh& m) {
  const std::vector<size_t> shell = triangle_shells(m);
  size_t shells = 0;
  for (size_t t = 0; t < shell.size(); ++t) shells += shell[t] == t;
  return shells;
}

double relative(double a, double b) {
  if (a == b) return 0;
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

}  // namespace

MeshFigures mesh_figures(const TriangleMesh& input, bool test_self_intersections) {
  MeshFigures f;
  static_cast<round::Validity&>(f) = round::check_validity(input, test_self_intersections);
  // Topology on the triangles that have three distinct vertices (a file may keep collapsed ones).
  const TriangleMesh mesh = without_collapsed_triangles(input);
  f.vertices = mesh.vertices.size();
  f.triangles = mesh.triangles.size();
  f.volume = signed_volume(mesh);
  f.area = surface_area(mesh);
  if (!mesh.vertices.empty()) {
    f.bbox = {mesh.vertices[0], mesh.vertices[0]};
    for (const Vec3& v : mesh.vertices)
      for (int i = 0; i < 3; ++i) {
        f.bbox[0][i] = std::min(f.bbox[0][i], v[i]);
        f.bbox[1][i] = std::max(f.bbox[1][i], v[i]);
      }
  }
  f.components = count_components(mesh);
  f.shells = count_shells(by_position(mesh));
  f.euler = euler_characteristic(mesh);
  return f;
}

Comparison compare_meshes(const TriangleMesh& result, const TriangleMesh& reference, const Tolerances& tol) {
  Comparison c;
  c.result = mesh_figures(result);
  c.reference = mesh_figures(reference, false);
  c.volume_rel = relative(c.result.volume, c.reference.volume);
  c.area_rel = relative(c.result.area, c.reference.area);
  const double diagonal = norm(c.reference.bbox[1] - c.reference.bbox[0]);
  double corner = 0;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) corner = std::max(corner, std::fabs(c.result.bbox[k][i] - c.reference.bbox[k][i]));
  c.bbox_rel = diagonal > 0 ? corner / diagonal : corner;
  c.hausdorff = hausdorff_distance(result, reference, &c.hausdorff_samples);
  c.hausdorff_rel = diagonal > 0 ? c.hausdorff / diagonal : c.hausdorff;
  auto fail = [&](bool bad, const char* what) {
    if (bad) c.differences.emplace_back(what);
  };
  fail(!c.result.closed, "result not closed");
  fail(!c.reference.closed, "reference not closed");
  fail(c.result.self_intersections > 0, "result self-intersects");
  fail(c.result.degenerate_triangles > 0, "result has degenerate triangles");
  fail(c.result.misoriented_shells > 0, "result has misoriented shells");
  fail(c.result.components != c.reference.components, "components");
  fail(c.result.shells != c.reference.shells, "shells");
  fail(c.result.euler != c.reference.euler, "euler");
  fail(!(c.volume_rel <= tol.volume), "volume");
  fail(!(c.area_rel <= tol.area), "area");
  fail(!(c.bbox_rel <= tol.bbox), "bbox");
  fail(!(c.hausdorff_rel <= tol.hausdorff), "hausdorff");
  return c;
}

}  // namespace csgeval::tools

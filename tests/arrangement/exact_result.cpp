#include "exact_result.hpp"

#include <sstream>

#include "engine/extract/coplanar_merge.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "engine/round/round.hpp"
#include "engine/round/self_intersections.hpp"

namespace csgeval::testing {

namespace {
mpq_class det3(const mpq_class (&c)[3][3]) {
  return c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1]) - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0]) +
         c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
}
}  // namespace

mpq_class exact_volume(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles) {
  mpq_class sum = 0;
  for (const auto& t : triangles) {
    mpq_class c[3][3];
    for (int i = 0; i < 3; ++i) {
      const kernel::ExactPoint3& e = arr.vertices[t[i]].exact();
      for (int k = 0; k < 3; ++k) c[i][k] = kernel::coordinate(e, k);
    }
    sum += det3(c);
  }
  return sum / 6;
}

mpq_class exact_volume(const TriangleMesh& mesh) {
  mpq_class sum = 0;
  for (const Triangle& t : mesh.triangles) {
    mpq_class c[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) c[i][k] = mesh.vertices[t[i]][k];
    sum += det3(c);
  }
  return sum / 6;
}

std::string ExactResult::describe() const {
  std::ostringstream s;
  s << "volume " << volume.get_d() << " (" << volume.get_str() << "), triangles " << mesh.triangles.size()
    << ", closed " << closed << ", degenerate " << degenerate << ", self-intersections " << self_intersections
    << ", components " << components << ", euler " << euler << ", merge keeps volume " << merge_keeps_volume;
  return s.str();
}

ExactResult evaluate_exact(const arrangement::Arrangement& arr, const extract::InsideFunction& inside) {
  ExactResult r;
  std::vector<uint32_t> faces;
  auto tris = extract::extract_boundary(arr, inside, &faces);
  r.volume = exact_volume(arr, tris);
  tris = extract::merge_coplanar(arr, tris, faces);
  r.merge_keeps_volume = exact_volume(arr, tris) == r.volume;
  r.exact_triangles = tris.size();
  r.mesh = round::round_solid(arr, tris);
  r.closed = is_closed(r.mesh);
  r.degenerate = count_degenerate_triangles(r.mesh);
  r.self_intersections = round::find_self_intersections(r.mesh).size();
  r.components = count_components(r.mesh);
  r.euler = euler_characteristic(r.mesh);
  return r;
}

ExactResult evaluate_exact(std::span<const TriangleMesh> operands, const extract::InsideFunction& inside) {
  arrangement::Arrangement arr = arrangement::build_arrangement(operands);
  return evaluate_exact(arr, inside);
}

}  // namespace csgeval::testing

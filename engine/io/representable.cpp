#include "engine/io/representable.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "engine/compile/shell_orientation.hpp"
#include "engine/evaluate.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "engine/io/mesh_builder.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "engine/round/self_intersections.hpp"
#include "parser/diagnostics.hpp"

namespace csgeval::io {

namespace {

constexpr int kMaxRepairs = 8;

bool is_float(const Vec3& v) {
  return v.x == double(float(v.x)) && v.y == double(float(v.y)) && v.z == double(float(v.z));
}
Vec3 nearest_float(const Vec3& v) { return {double(float(v.x)), double(float(v.y)), double(float(v.z))}; }

// The spacing of floats around the largest coordinate of the mesh.
double float_ulp(const TriangleMesh& m) {
  double largest = 1e-30;
  for (const Vec3& v : m.vertices) largest = std::max({largest, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  int e;
  std::frexp(largest, &e);
  return std::ldexp(1.0, e - 24);
}

// Every vertex to float. A vertex that is not a float already (one the repair made where
// triangles crossed) joins the nearest float vertex within `reach` float spacings, if any:
// rounded on its own it would recreate the sliver it came from. Vertices that meet are merged;
// triangles left with a repeated vertex go, which keeps every edge cancelling (closed).
TriangleMesh round_to_float(const TriangleMesh& mesh, double reach) {
  const double cell = std::max(reach, 1.0) * float_ulp(mesh);
  auto key = [cell](const Vec3& v) {
    return std::array<int64_t, 3>{int64_t(std::floor(v.x / cell)), int64_t(std::floor(v.y / cell)), int64_t(std::floor(v.z / cell))};
  };
  std::map<std::array<int64_t, 3>, std::vector<uint32_t>> grid;
  if (reach > 0)
    for (uint32_t i = 0; i < mesh.vertices.size(); ++i)
      if (is_float(mesh.vertices[i])) grid[key(mesh.vertices[i])].push_back(i);
  MeshBuilder b;
  std::vector<uint32_t> index(mesh.vertices.size());
  for (uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    Vec3 target = nearest_float(v);
    if (reach > 0 && !is_float(v)) {
      double best = cell;
      const auto k = key(v);
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dz = -1; dz <= 1; ++dz) {
            const auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
            if (it == grid.end()) continue;
            for (uint32_t j : it->second)
              if (const double d = norm(mesh.vertices[j] - v); d < best) best = d, target = mesh.vertices[j];
          }
    }
    index[i] = b.vertex(target);
  }
  for (const Triangle& t : mesh.triangles) b.triangle(index[t[0]], index[t[1]], index[t[2]]);
  return b.take();
}

}  // namespace

Precision precision_of(Format f) { return is_binary(f) ? Precision::kFloat : Precision::kDouble; }

Validity check_validity(const TriangleMesh& mesh) {
  Validity v;
  v.closed = is_closed(mesh);
  v.degenerate_triangles = count_degenerate_triangles(mesh);
  v.self_intersections = round::find_self_intersections(mesh).size();
  if (v.closed && v.self_intersections == 0) v.misoriented_shells = compile::misoriented_shells(mesh);
  return v;
}

TriangleMesh make_representable(const TriangleMesh& mesh, Precision p) {
  if (p == Precision::kDouble || mesh.empty()) return mesh;
  TriangleMesh current = round_to_float(mesh, 0);
  for (int pass = 0; pass < kMaxRepairs; ++pass) {
    if (check_validity(current).valid()) return current;
    const TriangleMesh operands[1] = {std::move(current)};
    try {
      current = round_to_float(evaluate_boolean(operands, extract::union_of()), 4 << pass);
    } catch (const std::exception& e) {
      throw Error(std::string("cannot round the result to float precision: ") + e.what());
    }
  }
  if (check_validity(current).valid()) return current;
  throw Error("cannot round the result to float precision without self-intersections");
}

}  // namespace csgeval::io

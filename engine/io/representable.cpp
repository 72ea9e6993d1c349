#include "engine/io/representable.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "engine/mesh/mesh_builder.hpp"
#include "engine/round/self_union.hpp"
#include "engine/round/valid_solid.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::io {

namespace {

constexpr int kMaxRepairs = 8;

// A coordinate as the file stores it and reads back: float32, or lib3mf 1.8's text: the float
// times 10^6 in float arithmetic, truncated to an integer, written with 6 decimals
// (CModelWriterNode100_Mesh::putFloat), read back as the nearest float.
double stored(double x, Precision p) {
  const float f = float(x);
  if (p != Precision::kSixDecimals) return f;
  const float scaled = f * 1000000.0f;
  const long long n = static_cast<long long>(scaled);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", double(n) / 1e6);
  return std::strtof(buf, nullptr);
}
Vec3 stored(const Vec3& v, Precision p) { return {stored(v.x, p), stored(v.y, p), stored(v.z, p)}; }
bool is_stored(const Vec3& v, Precision p) { return stored(v, p) == v; }

// The spacing of stored values around the largest coordinate of the mesh.
double spacing(const TriangleMesh& m, Precision p) {
  double largest = 1e-30;
  for (const Vec3& v : m.vertices) largest = std::max({largest, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  int e;
  std::frexp(largest, &e);
  const double ulp = std::ldexp(1.0, e - 24);
  return p == Precision::kSixDecimals ? std::max(ulp, 1e-6) : ulp;
}

// Every vertex as stored. A vertex that is not stored exactly already (one the repair made where
// triangles crossed) joins the nearest stored vertex within `reach` spacings, if any: rounded on
// its own it would recreate the sliver it came from. Vertices that meet are merged; triangles
// left with a repeated vertex go, which keeps every edge cancelling (closed).
TriangleMesh round_to_stored(const TriangleMesh& mesh, Precision p, double reach) {
  const double cell = std::max(reach, 1.0) * spacing(mesh, p);
  auto key = [cell](const Vec3& v) {
    return std::array<int64_t, 3>{int64_t(std::floor(v.x / cell)), int64_t(std::floor(v.y / cell)), int64_t(std::floor(v.z / cell))};
  };
  std::map<std::array<int64_t, 3>, std::vector<uint32_t>> grid;
  if (reach > 0)
    for (uint32_t i = 0; i < mesh.vertices.size(); ++i)
      if (is_stored(mesh.vertices[i], p)) grid[key(mesh.vertices[i])].push_back(i);
  MeshBuilder b;
  std::vector<uint32_t> index(mesh.vertices.size());
  for (uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    Vec3 target = stored(v, p);
    if (reach > 0 && !is_stored(v, p)) {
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

Precision precision_of(Format f) {
  if (f == Format::kBinaryStl) return Precision::kFloat;
  if (f == Format::kThreeMf) return Precision::kSixDecimals;
  return Precision::kDouble;
}

TriangleMesh make_representable(const TriangleMesh& mesh, Precision p) {
  if (p == Precision::kDouble || mesh.empty()) return mesh;
  TriangleMesh current = round_to_stored(mesh, p, 0);
  for (int pass = 0; pass < kMaxRepairs; ++pass) {
    if (round::check_validity(current).valid()) return current;
    try {
      current = round_to_stored(round::self_union(std::move(current)), p, 4 << pass);
    } catch (const std::exception& e) {
      throw Error(std::string("cannot round the result to the output's precision: ") + e.what());
    }
  }
  if (round::check_validity(current).valid()) return current;
  throw Error("cannot round the result to the output's precision without self-intersections");
}

}  // namespace csgeval::io

// Builds an indexed TriangleMesh from triangles given by their corner positions: one vertex per
// distinct position (+0 and -0 are the same), in order of first appearance. Used by the readers
// (STL is a triangle soup) and wherever a polygon soup becomes a mesh.
#pragma once

#include <bit>
#include <cstdint>
#include <unordered_map>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval {

class MeshBuilder {
 public:
  uint32_t vertex(const Vec3& p) {
    auto [it, inserted] = index_.emplace(p, uint32_t(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }
  // Triangles with a repeated vertex bound nothing and are left out.
  void triangle(uint32_t a, uint32_t b, uint32_t c) {
    if (a != b && b != c && a != c) mesh_.triangles.push_back({a, b, c});
  }
  void triangle(const Vec3& a, const Vec3& b, const Vec3& c) { triangle(vertex(a), vertex(b), vertex(c)); }
  // Keeps a triangle even with a repeated vertex (a file read as it is).
  void triangle_as_is(const Vec3& a, const Vec3& b, const Vec3& c) {
    mesh_.triangles.push_back({vertex(a), vertex(b), vertex(c)});
  }
  size_t vertex_count() const { return mesh_.vertices.size(); }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  struct Hash {
    static uint64_t bits(double d) { return d == 0 ? 0 : std::bit_cast<uint64_t>(d); }
    size_t operator()(const Vec3& v) const {
      uint64_t h = bits(v.x) * 0x9E3779B97F4A7C15ull;
      h ^= bits(v.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= bits(v.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
      return size_t(h);
    }
  };
  TriangleMesh mesh_;
  std::unordered_map<Vec3, uint32_t, Hash> index_;
};

}  // namespace csgeval

// A mesh's edges grouped by their smaller vertex (vertex_bucket_sort.hpp, each bucket sorted by
// the other vertex and the triangle): the edges shared by triangles come out as runs,
// in O(n + vertices) where a std::map or a sort of all edges costs O(n log n). For meshes
// whose vertex indices are dense (a mesh's own, an arrangement's extracted boundary); callers
// with sparse indices (a soup's subset) sort instead.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"

namespace csgeval {

struct EdgeBuckets {
  struct Entry {
    uint32_t other;     // the edge's larger vertex
    uint32_t triangle;  // the triangle it is an edge of
    bool forward;       // the triangle runs it from smaller to larger
  };
  std::vector<uint32_t> start;  // the edges at vertex v: entries[start[v], start[v + 1])
  std::vector<Entry> entries;   // each bucket by (other, triangle)

  // Whether indices below `vertex_count` make buckets worth it for this many triangles.
  static bool dense(size_t vertex_count, size_t triangles) { return vertex_count <= 8 * triangles + 1024; }

  EdgeBuckets(std::span<const Triangle> triangles, uint32_t vertex_count) {
    auto produce = [&](size_t first, size_t last, auto emit) {
      for (size_t i = first; i < last; ++i)
        for (int k = 0; k < 3; ++k) {
          const uint32_t a = triangles[i][k], b = triangles[i][(k + 1) % 3];
          emit(std::min(a, b), Entry{std::max(a, b), uint32_t(i), a < b});
        }
    };
    auto less = [](const Entry& x, const Entry& y) {  // (a total order: filled side by side)
      return x.other != y.other ? x.other < y.other : x.triangle != y.triangle ? x.triangle < y.triangle : x.forward < y.forward;
    };
    VertexBuckets<Entry> b = bucket_by_vertex_parallel<Entry>(vertex_count, triangles.size(), produce, less);
    start = std::move(b.start);
    entries = std::move(b.items);
  }

  // f(first, last) for each edge: the entries [first, last) of one (smaller, larger) pair.
  template <class F>
  void for_each_edge(F f) const {
    edges_at(0, start.size() - 1, f);
  }
  // The same for the edges whose smaller vertex is in [first, last).
  template <class F>
  void edges_at(size_t first, size_t last, F f) const {
    for (size_t v = first; v < last; ++v)
      for (uint32_t i = start[v], end = start[v + 1]; i < end;) {
        uint32_t j = i + 1;
        while (j < end && entries[j].other == entries[i].other) ++j;
        f(i, j);
        i = j;
      }
  }
};

// One past the largest vertex index the triangles use.
inline uint32_t vertex_bound(std::span<const Triangle> triangles) {
  uint32_t n = 0;
  for (const Triangle& t : triangles) n = std::max({n, t[0] + 1, t[1] + 1, t[2] + 1});
  return n;
}

}  // namespace csgeval

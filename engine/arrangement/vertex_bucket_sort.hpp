// Sorting records keyed first by a vertex index: a counting sort on that vertex, then a
// comparison sort within each (small) bucket. The same order as std::sort with `less`, whose
// first criterion must be the vertex; O(n + vertices) instead of O(n log n) for the millions
// of faces and edges an arrangement sorts.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace csgeval::arrangement {

template <class T, class Vertex, class Less>
void sort_by_vertex(std::vector<T>& items, Vertex vertex_of, Less less) {
  if (items.size() < 2) return;
  uint32_t vertices = 0;
  for (const T& x : items) vertices = std::max(vertices, vertex_of(x) + 1);
  std::vector<uint32_t> start(size_t(vertices) + 1, 0);
  for (const T& x : items) ++start[vertex_of(x) + 1];
  for (size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  std::vector<T> out(items.size());
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  for (T& x : items) out[next[vertex_of(x)]++] = std::move(x);
  for (size_t v = 0; v < vertices; ++v)
    if (start[v + 1] - start[v] > 1) std::sort(out.begin() + start[v], out.begin() + start[v + 1], less);
  items = std::move(out);
}

}  // namespace csgeval::arrangement

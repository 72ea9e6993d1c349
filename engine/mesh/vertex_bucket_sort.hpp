// Records grouped by a vertex index: a counting sort that writes each record straight into
// its vertex's bucket (the producer runs twice: once to count, once to place), then a
// comparison sort within each (small) bucket. O(n + vertices) instead of O(n log n) for the
// millions of faces and edges an arrangement sorts, and one array of compact records instead
// of a copy of the input: most of the cost of those passes is touching memory.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace csgeval {

template <class T>
struct VertexBuckets {
  std::vector<uint32_t> start;  // bucket of vertex v: items[start[v], start[v + 1])
  std::vector<T> items;
};

// produce(emit) calls emit(vertex, record) for every record, the same each time it runs.
template <class T, class Produce, class Less>
VertexBuckets<T> bucket_by_vertex(uint32_t vertex_count, Produce produce, Less less) {
  VertexBuckets<T> b;
  b.start.assign(size_t(vertex_count) + 1, 0);
  produce([&](uint32_t v, const T&) { ++b.start[v + 1]; });
  for (size_t v = 0; v < vertex_count; ++v) b.start[v + 1] += b.start[v];
  b.items.resize(b.start[vertex_count]);
  std::vector<uint32_t> next(b.start.begin(), b.start.end() - 1);
  produce([&](uint32_t v, const T& x) { b.items[next[v]++] = x; });
  // (`less` is a total order: the buckets come out the same whichever thread sorts them.)
  tbb::parallel_for(tbb::blocked_range<size_t>(0, vertex_count, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t v = r.begin(); v < r.end(); ++v)
      if (b.start[v + 1] - b.start[v] > 1)
        std::sort(b.items.begin() + b.start[v], b.items.begin() + b.start[v + 1], less);
  });
  return b;
}

}  // namespace csgeval

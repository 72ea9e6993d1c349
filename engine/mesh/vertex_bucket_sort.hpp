// Records grouped by a vertex index: a counting sort that writes each record straight into
// its vertex's bucket (the producer runs twice: once to count, once to place), then a
// comparison sort within each (small) bucket. O(n + vertices) instead of O(n log n) for the
// millions of faces and edges an arrangement sorts, and one array of compact records instead
// of a copy of the input: most of the cost of those passes is touching memory.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "engine/mesh/fresh_pages.hpp"

namespace csgeval {

template <class T>
struct VertexBuckets {
  std::vector<uint32_t> start;  // bucket of vertex v: items[start[v], start[v + 1])
  std::vector<T> items;
};

namespace detail {
// Each bucket sorted (`less` is a total order: the buckets come out the same whichever thread
// sorts them, and whichever placed their records).
template <class T, class Less>
void sort_buckets(VertexBuckets<T>& b, uint32_t vertex_count, Less less) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, vertex_count, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t v = r.begin(); v < r.end(); ++v)
      if (b.start[v + 1] - b.start[v] > 1)
        std::sort(b.items.begin() + b.start[v], b.items.begin() + b.start[v + 1], less);
  });
}
}  // namespace detail

// produce(emit) calls emit(vertex, record) for every record, the same each time it runs.
template <class T, class Produce, class Less>
VertexBuckets<T> bucket_by_vertex(uint32_t vertex_count, Produce produce, Less less) {
  VertexBuckets<T> b;
  b.start.assign(size_t(vertex_count) + 1, 0);
  produce([&](uint32_t v, const T&) { ++b.start[v + 1]; });
  for (size_t v = 0; v < vertex_count; ++v) b.start[v + 1] += b.start[v];
  resize_with_fresh_pages(b.items, b.start[vertex_count]);
  std::vector<uint32_t> next(b.start.begin(), b.start.end() - 1);
  produce([&](uint32_t v, const T& x) { b.items[next[v]++] = x; });
  detail::sort_buckets(b, vertex_count, less);
  return b;
}

// The same buckets from `inputs` inputs (faces, say) counted and placed side by side:
// produce(first, last, emit) calls emit(vertex, record) for the records of inputs [first, last).
// Records land in their bucket in any order, so `less` must be a total order (its sort makes
// the buckets the same whatever the threads did). For the arrangement's millions of faces and
// half-edges, where the two passes over every face had been serial in merging faces and in
// building edge fans.
template <class T, class Produce, class Less>
VertexBuckets<T> bucket_by_vertex_parallel(uint32_t vertex_count, size_t inputs, Produce produce, Less less) {
  if (tbb::this_task_arena::max_concurrency() == 1)  // (no atomics needed)
    return bucket_by_vertex<T>(vertex_count, [&](auto emit) { produce(size_t(0), inputs, emit); }, less);
  VertexBuckets<T> b;
  resize_with_fresh_pages(b.start, size_t(vertex_count) + 1);
  const auto blocks = tbb::blocked_range<size_t>(0, inputs, 4096);
  tbb::parallel_for(blocks, [&](const tbb::blocked_range<size_t>& r) {
    produce(r.begin(), r.end(), [&](uint32_t v, const T&) {
      std::atomic_ref<uint32_t>(b.start[v + 1]).fetch_add(1, std::memory_order_relaxed);
    });
  });
  for (size_t v = 0; v < vertex_count; ++v) b.start[v + 1] += b.start[v];
  resize_with_fresh_pages(b.items, b.start[vertex_count]);
  std::vector<uint32_t> next(b.start.begin(), b.start.end() - 1);
  tbb::parallel_for(blocks, [&](const tbb::blocked_range<size_t>& r) {
    produce(r.begin(), r.end(), [&](uint32_t v, const T& x) {
      b.items[std::atomic_ref<uint32_t>(next[v]).fetch_add(1, std::memory_order_relaxed)] = x;
    });
  });
  detail::sort_buckets(b, vertex_count, less);
  return b;
}

}  // namespace csgeval

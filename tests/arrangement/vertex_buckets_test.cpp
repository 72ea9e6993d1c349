// The arrangement's passes over every face bucket records by vertex (vertex_bucket_sort.hpp):
// side by side, records land in their buckets in any order, and the buckets must still come out
// the same as one serial pass makes them, whatever the threads; a fresh vector grown with its
// pages faulted in first keeps what it held and zeroes the rest.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdint>
#include <random>
#include <vector>

#include "engine/mesh/fresh_pages.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"

namespace csgeval {
namespace {

struct Record {
  uint32_t vertex, payload;
  friend bool operator==(const Record&, const Record&) = default;
};

TEST(VertexBuckets, SideBySideIsTheSerialPass) {
  std::mt19937 rng(20261224);
  const uint32_t vertex_count = 5000;
  std::vector<Record> input(300000);
  // Skewed: a few vertices with thousands of records (an arrangement's hubs), most with a few.
  for (uint32_t i = 0; i < input.size(); ++i)
    input[i] = {uint32_t(rng() % 4 == 0 ? rng() % 8 : rng() % vertex_count), i};
  const auto less = [](const Record& a, const Record& b) { return a.payload < b.payload; };  // total
  const auto serial = bucket_by_vertex<Record>(
      vertex_count,
      [&](auto emit) {
        for (const Record& r : input) emit(r.vertex, r);
      },
      less);
  for (int threads : {1, 2, 4}) {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      const auto parallel = bucket_by_vertex_parallel<Record>(
          vertex_count, input.size(),
          [&](size_t first, size_t last, auto emit) {
            for (size_t i = first; i < last; ++i) emit(input[i].vertex, input[i]);
          },
          less);
      EXPECT_EQ(parallel.start, serial.start) << threads << " threads";
      EXPECT_EQ(parallel.items, serial.items) << threads << " threads";
    });
  }
  // Each record in its vertex's bucket, ascending.
  for (uint32_t v = 0; v < vertex_count; ++v)
    for (uint32_t i = serial.start[v]; i < serial.start[v + 1]; ++i) {
      ASSERT_EQ(serial.items[i].vertex, v);
      if (i > serial.start[v]) {
        ASSERT_LT(serial.items[i - 1].payload, serial.items[i].payload);
      }
    }
}

TEST(FreshPages, GrowingKeepsTheOldAndZeroesTheNew) {
  std::vector<uint64_t> v(1000);
  for (size_t i = 0; i < v.size(); ++i) v[i] = i * 2654435761u + 1;
  resize_with_fresh_pages(v, size_t(6) << 20);  // 48 MB: over the size its pages are faulted in for
  ASSERT_EQ(v.size(), size_t(6) << 20);
  for (size_t i = 0; i < 1000; ++i) ASSERT_EQ(v[i], i * 2654435761u + 1);
  for (size_t i = 1000; i < v.size(); ++i) ASSERT_EQ(v[i], 0u) << i;
  // Within the capacity already held: the same.
  v.resize(10);
  resize_with_fresh_pages(v, size_t(5) << 20);
  for (size_t i = 0; i < 10; ++i) ASSERT_EQ(v[i], i * 2654435761u + 1);
  for (size_t i = 10; i < v.size(); ++i) ASSERT_EQ(v[i], 0u) << i;
}

}  // namespace
}  // namespace csgeval

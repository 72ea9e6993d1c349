// The engine's output does not depend on the number of threads: byte-identical meshes with 1
// and 2 threads (pair tests, re-triangulations and broad phase run in parallel).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

#include "engine/evaluate.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "test_meshes.hpp"

namespace csgeval::testing {
namespace {

TriangleMesh run(const std::vector<TriangleMesh>& ops, const extract::InsideFunction& inside, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  return evaluate_boolean(ops, inside);
}

void expect_identical(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    // Bit for bit, including the sign of zero.
    ASSERT_EQ(std::memcmp(&a.vertices[i], &b.vertices[i], sizeof(Vec3)), 0) << "vertex " << i;
  }
  for (size_t i = 0; i < a.triangles.size(); ++i) ASSERT_EQ(a.triangles[i], b.triangles[i]) << "triangle " << i;
}

TEST(Determinism, SameOutputForOneAndTwoThreads) {
  std::vector<TriangleMesh> gear;
  for (int i = 0; i < 10; ++i) gear.push_back(rotated_z(box({-1, -1, 0}, {1, 1, 1}), 9.0 * i));
  std::vector<TriangleMesh> spheres;
  for (int i = 0; i < 6; ++i) spheres.push_back(sphere({0.4 * i, 0.3 * (i % 2), 0.1 * i}, 1, 24, 12));
  for (const auto* ops : {&gear, &spheres}) {
    TriangleMesh one = run(*ops, extract::union_of(), 1), two = run(*ops, extract::union_of(), 2);
    ASSERT_FALSE(one.triangles.empty());
    expect_identical(one, two);
    TriangleMesh d1 = run(*ops, extract::difference_of(), 1), d2 = run(*ops, extract::difference_of(), 2);
    expect_identical(d1, d2);
  }
}

}  // namespace
}  // namespace csgeval::testing

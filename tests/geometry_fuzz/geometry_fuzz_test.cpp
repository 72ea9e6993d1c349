// The geometry fuzzer's seeded run (ctest, every build) and its long run (tools/fuzz-geometry.sh):
// random grid-snapped CSG trees through the whole engine against CGAL Nef over exact rationals
// (check_case.hpp). Environment: CSGEVAL_FUZZ_SEED (the first seed, default 1), CSGEVAL_FUZZ_CASES
// (default 120), CSGEVAL_FUZZ_SECONDS (run until then instead, for the long run), and
// CSGEVAL_FUZZ_FAILURES (a folder: each failing case's .csg is written there as seed-N.csg).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/geometry_fuzz/check_case.hpp"

namespace csgeval::fuzz {
namespace {

uint64_t env_number(const char* name, uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

void keep_failure(uint64_t seed, const TreeNode& tree) {
  const char* folder = std::getenv("CSGEVAL_FUZZ_FAILURES");
  if (!folder || !*folder) return;
  std::filesystem::create_directories(folder);
  std::ofstream(std::filesystem::path(folder) / ("seed-" + std::to_string(seed) + ".csg")) << to_csg(tree);
}

TEST(GeometryFuzz, SeededCasesMatchNef) {
  const uint64_t first = env_number("CSGEVAL_FUZZ_SEED", 1), cases = env_number("CSGEVAL_FUZZ_CASES", 120),
                 seconds = env_number("CSGEVAL_FUZZ_SECONDS", 0);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  size_t run = 0, exact = 0, empty = 0, failed = 0;
  for (uint64_t seed = first; seconds ? elapsed() < double(seconds) : seed < first + cases; ++seed) {
    const TreeNode tree = random_tree(seed);
    const CaseOutcome o = check_tree(tree);
    ++run, exact += o.exact, empty += o.empty;
    if (!o.failure.empty()) {
      ++failed;
      keep_failure(seed, tree);
      ADD_FAILURE() << "seed " << seed << ": " << o.failure << "\n" << to_csg(tree);
    }
  }
  std::printf("geometry fuzz: %zu cases from seed %llu (%zu compared exactly, %zu empty), %zu failed, %.0f s\n", run,
              (unsigned long long)first, exact, empty, failed, elapsed());
  // The cases are not all trivial: many are compared exactly, few are empty.
  EXPECT_GT(exact * 4, run);
  EXPECT_LT(empty * 4, run);
}

// Seeds the long run once failed on, replayed on every build.
void expect_seed_passes(uint64_t seed) {
  const CaseOutcome o = check_tree(random_tree(seed));
  EXPECT_EQ(o.failure, "") << "seed " << seed << "\n" << to_csg(random_tree(seed));
}

// The oracle's CGAL regularization() corrupted a valid non-manifold Nef (volume 1/2310 and
// 10.82 instead of OpenSCAD's 8.1373 and 28.5645).
TEST(GeometryFuzz, RegressionNefRegularization) {
  expect_seed_passes(438043);
  expect_seed_passes(422326);
}

// A hull over a boolean whose engine result kept rounded vertices on straight edges of flat
// faces (where co-refinement cut the faces' diagonals): it was within rounding's bound only
// (92/3 + 3e-7, 7/4 + 8e-7; OpenSCAD hulls the exact Nef vertices). The coplanar merge drops
// such vertices now, so the hull is of exact corners and compares exactly.
TEST(GeometryFuzz, RegressionHullOfRoundedBoolean) {
  for (uint64_t seed : {415497, 410919}) {
    const CaseOutcome o = check_tree(random_tree(seed));
    EXPECT_EQ(o.failure, "") << "seed " << seed;
    EXPECT_TRUE(o.exact) << "seed " << seed;
  }
}

// Forced culling: the culled arrangement did not close, was built again in full, and the
// coplanar merge read the culled one's stale face list ("degenerate triangle in the
// triangulation"; extract.cpp).
TEST(GeometryFuzz, RegressionCullingUndoneFaces) {
  const char* before = std::getenv("CSGEVAL_CULL_ALWAYS");
  setenv("CSGEVAL_CULL_ALWAYS", "1", 1);
  expect_seed_passes(410736);
  if (!before) unsetenv("CSGEVAL_CULL_ALWAYS");
}

}  // namespace
}  // namespace csgeval::fuzz

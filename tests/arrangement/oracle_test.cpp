// The exact oracle: >= 1000 random small configurations, each evaluated for union,
// intersection and difference in ONE arrangement; the exact volume of each result (before
// rounding) equals CGAL Nef_polyhedron_3 over Gmpq exactly, and every rounded result is
// valid. A failure prints the seed: replay it with --gtest_filter and CSGEVAL_ORACLE_SEED.
#include <gtest/gtest.h>

#include <cstdlib>

#include "engine/extract/boolean_functions.hpp"
#include "exact_result.hpp"
#include "nef_oracle.hpp"
#include "random_configurations.hpp"

namespace csgeval::testing {
namespace {

void check_configuration(uint64_t seed) {
  std::vector<TriangleMesh> solids = random_configuration(seed);
  arrangement::Arrangement arr = arrangement::build_arrangement(solids);
  const uint32_t n = uint32_t(solids.size());
  struct Case {
    const char* name;
    extract::InsideFunction inside;
    NefOperation op;
  } cases[] = {{"union", extract::union_of(), NefOperation::Union},
               {"intersection", extract::intersection_of(n), NefOperation::Intersection},
               {"difference", extract::difference_of(), NefOperation::Difference}};
  for (const Case& c : cases) {
    ExactResult r = evaluate_exact(arr, c.inside);
    mpq_class expected = nef_volume(solids, c.op);
    ASSERT_EQ(r.volume, expected) << "seed " << seed << " " << c.name << ": " << r.describe();
    ASSERT_TRUE(r.valid()) << "seed " << seed << " " << c.name << ": " << r.describe();
  }
}

// Shards of 125 configurations, so that ctest runs them in parallel.
class Oracle : public ::testing::TestWithParam<int> {};

TEST_P(Oracle, MatchesNefExactly) {
  if (const char* s = std::getenv("CSGEVAL_ORACLE_SEED")) {
    check_configuration(std::strtoull(s, nullptr, 10));
    return;
  }
  for (int i = 0; i < 125; ++i) {
    uint64_t seed = uint64_t(GetParam()) * 125 + i;
    check_configuration(seed);
    if (HasFatalFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Shards, Oracle, ::testing::Range(0, 8));

// The rotated-cubes ring of the named cases, checked against Nef too.
TEST(OracleNamed, FiftyRotatedCubesSubset) {
  std::vector<TriangleMesh> outer, inner;
  for (int i = 0; i < 5; ++i) outer.push_back(rotated_z(box({-1, -1, 0}, {1, 1, 1}), 18.0 * i));
  for (int i = 0; i < 5; ++i) inner.push_back(rotated_z(box({-0.8, -0.8, 0}, {0.8, 0.8, 1}), 9.0 + 18.0 * i));
  std::vector<TriangleMesh> all = outer;
  all.insert(all.end(), inner.begin(), inner.end());
  ExactResult u = evaluate_exact(all, extract::union_of());
  EXPECT_EQ(u.volume, nef_volume(all, NefOperation::Union));
  EXPECT_TRUE(u.valid()) << u.describe();
}

}  // namespace
}  // namespace csgeval::testing

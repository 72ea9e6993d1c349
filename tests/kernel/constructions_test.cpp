// Constructions against rational formulas: the exact homogeneous point is the rational point,
// and the interval version encloses it.
#include "kernel/constructions.hpp"

#include <gtest/gtest.h>

#include <random>

#include "kernel/predicates.hpp"
#include "random_inputs.hpp"
#include "rational_reference.hpp"

namespace csgeval::kernel {
namespace {

constexpr int kCases = 100000;

void expect_same(const ExactPoint3& exact, const IntervalPoint3& box, const reference::Q3& want, uint64_t seed) {
  ASSERT_GT(sgn(exact.w), 0) << "seed " << seed;
  reference::Q3 got = reference::q(exact);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(got[k], want[k]) << "seed " << seed << " coordinate " << k;
    ASSERT_TRUE(reference::encloses(box.c[k], want[k])) << "seed " << seed;
  }
}

testing::Flavor flavor(int i) { return testing::kFlavors[i % 3]; }

TEST(Constructions, SegmentPlane) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 7000000 + i;
    std::mt19937_64 rng(seed);
    auto p = [&] { return testing::random_point(rng, flavor(i)); };
    Vec3 s = p(), t = p(), a = p(), b = p(), c = p();
    if (orient3d(a, b, c, s) == orient3d(a, b, c, t)) continue;  // parallel (or no crossing)
    expect_same(segment_plane_exact(s, t, a, b, c), segment_plane_interval(s, t, a, b, c),
                reference::segment_plane(s, t, a, b, c), seed);
  }
}

TEST(Constructions, ThreePlanes) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 8000000 + i;
    std::mt19937_64 rng(seed);
    auto p = [&] { return testing::random_point(rng, flavor(i)); };
    Vec3 a[3] = {p(), p(), p()}, b[3] = {p(), p(), p()}, c[3] = {p(), p(), p()};
    expect_same(three_planes_exact(a, b, c), three_planes_interval(a, b, c), reference::three_planes(a, b, c), seed);
  }
}

TEST(Constructions, CoplanarLines) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 9000000 + i;
    std::mt19937_64 rng(seed);
    auto p = [&] { return testing::random_point(rng, flavor(i)); };
    Vec3 s = p(), t = p(), u = p(), v = p();
    int axis = int(rng() % 3);
    if (orient2d(Vec3{}, t - s, v - u, axis) == Sign::Zero) continue;  // may not be exact; skip rare cases
    expect_same(coplanar_lines_exact(s, t, u, v, axis), coplanar_lines_interval(s, t, u, v, axis),
                reference::coplanar_lines(s, t, u, v, axis), seed);
  }
}

// A segment crossing an axis-aligned plane at a lattice point gives exactly that point.
TEST(Constructions, LandsExactlyOnLatticePoints) {
  Vec3 target{3.5, -2.25, 7.0};
  ExactPoint3 e = segment_plane_exact({3.5, -2.25, 5.0}, {3.5, -2.25, 9.0}, {0, 0, 7}, {1, 0, 7}, {0, 1, 7});
  EXPECT_EQ(lexicographic_compare(e, exact_point(target)), Sign::Zero);
  Vec3 p1[3] = {{3.5, 0, 0}, {3.5, 1, 0}, {3.5, 0, 1}};
  Vec3 p2[3] = {{0, -2.25, 0}, {0, -2.25, 1}, {1, -2.25, 0}};
  Vec3 p3[3] = {{0, 0, 7}, {1, 0, 7}, {0, 1, 7}};
  EXPECT_EQ(lexicographic_compare(three_planes_exact(p1, p2, p3), exact_point(target)), Sign::Zero);
  EXPECT_EQ(nearest_double(three_planes_exact(p1, p2, p3)), target);
}

}  // namespace
}  // namespace csgeval::kernel

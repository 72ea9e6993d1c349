// kernel::PlaneSide against the rational orient3d: random planes and queries of every flavour,
// queries in the plane and one ulp off it, planes whose edges leave the filter's range, and the
// filter's certified decisions alone (they must never contradict the rational sign).
#include <gtest/gtest.h>

#include "kernel/plane_side.hpp"
#include "tests/kernel/random_inputs.hpp"
#include "tests/kernel/rational_reference.hpp"

namespace csgeval::kernel {
namespace {

constexpr int kCases = 200000;

Sign rational(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  return reference::orient3d(reference::q(a), reference::q(b), reference::q(c), reference::q(d));
}

// One plane and several queries: random, in the plane (lattice combinations), nudged off it.
void check_plane(std::mt19937_64& rng, Vec3 a, Vec3 b, Vec3 c, testing::Flavor flavor, uint64_t seed) {
  const PlaneSide plane(a, b, c);
  for (int k = 0; k < 6; ++k) {
    Vec3 d;
    if (k < 2) {
      d = testing::random_point(rng, flavor);
    } else {
      const int s = int(rng() % 5) - 2, t = int(rng() % 5) - 2;
      d = a + double(s) * (b - a) + double(t) * (c - a);
      if (k >= 4) d = testing::nudge(rng, d);
    }
    const Sign expected = rational(a, b, c, d);
    double estimate;
    const std::optional<Sign> quick = plane.filtered(d, estimate);
    if (quick) {
      ASSERT_EQ(*quick, expected) << "seed " << seed << " query " << k;
    }
    ASSERT_EQ(plane.side(b, c, d, estimate), expected) << "seed " << seed << " query " << k;
  }
}

TEST(PlaneSide, MatchesRationalOrient3d) {
  for (int i = 0; i < kCases / 6; ++i) {
    const uint64_t seed = 7000000 + i;
    std::mt19937_64 rng(seed);
    const int kind = i % 5;
    Vec3 a, b, c;
    testing::Flavor flavor = testing::Flavor::Grid;
    if (kind < 4) {
      flavor = testing::kFlavors[kind];
      a = testing::random_point(rng, flavor);
      b = testing::random_point(rng, flavor);
      c = testing::random_point(rng, flavor);
    } else {
      const double offset = std::ldexp(1.0, int(rng() % 30));
      a = testing::random_lattice_point(rng, offset);
      b = testing::random_lattice_point(rng, offset);
      c = testing::random_lattice_point(rng, offset);
    }
    check_plane(rng, a, b, c, flavor, seed);
  }
}

// Nearly coplanar quadruples from a fine sphere on the 2^-20 grid (a hull's typical near-miss).
TEST(PlaneSide, SnappedSpherePoints) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  auto sphere_point = [&](double r, double t, double p) {
    auto snap = [](double v) { return std::trunc(v * 0x1p20) * 0x1p-20; };
    return Vec3{snap(r * std::sin(p) * std::cos(t)), snap(r * std::sin(p) * std::sin(t)), snap(r * std::cos(p))};
  };
  for (int i = 0; i < 50000; ++i) {
    const double t = angle(rng), p = angle(rng) / 2, r = std::ldexp(1.0, int(rng() % 12) - 6), h = 0.004;
    const Vec3 a = sphere_point(r, t, p), b = sphere_point(r, t + h, p), c = sphere_point(r, t, p + h);
    const Vec3 d = sphere_point(r, t + h * angle(rng) / 6, p + h * angle(rng) / 6);
    double estimate;
    ASSERT_EQ(PlaneSide(a, b, c).side(b, c, d, estimate), rational(a, b, c, d)) << i;
  }
}

// Planes perpendicular to an axis decide every query, zero included, from one comparison.
TEST(PlaneSide, AxisPlanesDecideEveryQuery) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const int k = i % 3;
    const double level = testing::random_double(rng, testing::kFlavors[i % 4]);
    Vec3 a = testing::random_point(rng, testing::Flavor::Grid), b = testing::random_point(rng, testing::Flavor::Grid),
         c = testing::random_point(rng, testing::Flavor::Grid), d = testing::random_point(rng, testing::Flavor::Grid);
    a[k] = b[k] = c[k] = level;
    if (i % 2) d[k] = (i % 4 == 1) ? level : std::nextafter(level, (rng() & 1) ? INFINITY : -INFINITY);
    const PlaneSide plane(a, b, c);
    double estimate;
    const std::optional<Sign> quick = plane.filtered(d, estimate);
    ASSERT_TRUE(quick) << i;
    ASSERT_EQ(*quick, rational(a, b, c, d)) << i;
  }
}

// Edges too short or too long for the error analysis: the filter never decides, queries are exact.
TEST(PlaneSide, OutOfRangePlanesAreExact) {
  const Vec3 a{1, 1, 1}, b{1 + 0x1p-52, 1, 1}, c{1, 1 + 0x1p-52, 1 + 0x1p-52};
  const Vec3 tiny_a{0, 0, 0}, tiny_b{0x1p-600, 0, 0}, tiny_c{0, 0x1p-600, 0};
  const Vec3 huge_a{0, 0, 0}, huge_b{0x1p600, 0, 0}, huge_c{0, 0x1p600, 0};
  double estimate;
  for (const Vec3 d : {Vec3{0x1p-700, 0x1p-700, 0x1p-1000}, Vec3{3, 4, -0x1p-1070}, Vec3{1, 1, 0}}) {
    EXPECT_FALSE(PlaneSide(tiny_a, tiny_b + Vec3{0, 0, 0x1p-600}, tiny_c).filtered(d, estimate));
    EXPECT_EQ(PlaneSide(tiny_a, tiny_b, tiny_c).side(tiny_b, tiny_c, d, estimate), rational(tiny_a, tiny_b, tiny_c, d));
    EXPECT_FALSE(PlaneSide(huge_a, huge_b + Vec3{0, 0, 0x1p600}, huge_c).filtered(d, estimate));
    EXPECT_EQ(PlaneSide(huge_a, huge_b, huge_c).side(huge_b, huge_c, d, estimate), rational(huge_a, huge_b, huge_c, d));
    EXPECT_EQ(PlaneSide(a, b, c).side(b, c, d, estimate), rational(a, b, c, d));
  }
  // A query whose products overflow is decided exactly.
  EXPECT_EQ(PlaneSide(a, b, c).side(b, c, Vec3{1e300, -1e300, 1e300}, estimate),
            rational(a, b, c, Vec3{1e300, -1e300, 1e300}));
}

}  // namespace
}  // namespace csgeval::kernel

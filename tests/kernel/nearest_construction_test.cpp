// The expansion-based nearest doubles of segment-plane points against the rounding of the
// exact rational point (GMP): equal whenever the quick path answers, and it answers nearly
// always; inputs include OpenSCAD's grid, wide exponents, out-of-range values (it must
// decline), crossings on input points, near-ties and exact ties (declined).
#include "kernel/nearest_construction.hpp"

#include <gtest/gtest.h>

#include <random>

#include "kernel/constructions.hpp"
#include "kernel/predicates.hpp"
#include "random_inputs.hpp"

namespace csgeval::kernel {
namespace {

TEST(SegmentPlaneNearest, EqualsTheRoundedExactPoint) {
  size_t answered = 0, tried = 0;
  for (int i = 0; i < 200000; ++i) {
    uint64_t seed = 12000000 + i;
    std::mt19937_64 rng(seed);
    testing::Flavor f = testing::kFlavors[i % 4];
    auto p = [&] { return testing::random_point(rng, f); };
    Vec3 s = p(), t = p(), a = p(), b = p(), c = p();
    if (i % 7 == 0) {
      // Through the midpoint of a b (in the plane, usually a double): crossings at or
      // within rounding of a representable point.
      Vec3 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
      s = m - Vec3{0.25, -0.5, 1.0};
      t = m + Vec3{0.25, -0.5, 1.0};
    }
    if (orient3d(a, b, c, s) == orient3d(a, b, c, t)) continue;  // parallel, or no crossing
    ++tried;
    std::optional<Vec3> quick = segment_plane_nearest(s, t, a, b, c);
    if (!quick) continue;
    ++answered;
    Vec3 want = nearest_double(segment_plane_exact(s, t, a, b, c));
    for (int k = 0; k < 3; ++k) ASSERT_EQ((*quick)[k], want[k]) << "seed " << seed << " coordinate " << k;
  }
  // The extreme quarter is declined; nearly all of the rest is answered.
  EXPECT_GT(answered, tried * 7 / 10);
}

TEST(SegmentPlaneNearest, TiesZerosAndRange) {
  // The plane z = 0 crossed by the segment from (x0, 0.5, -1) to (x1, 0.5, 1): the crossing is
  // at x = (x0 + x1) / 2. Adjacent doubles x0, x1 make that a tie (declined); x0 == x1 makes
  // it x0 itself; z is exactly 0.
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  double x0 = 0.3, x1 = std::nextafter(0.3, 1.0);
  EXPECT_FALSE(segment_plane_nearest({x0, 0.5, -1}, {x1, 0.5, 1}, a, b, c));
  std::optional<Vec3> on = segment_plane_nearest({x0, 0.5, -1}, {x0, 0.5, 1}, a, b, c);
  ASSERT_TRUE(on);
  EXPECT_EQ(on->x, x0);
  EXPECT_EQ(on->y, 0.5);
  EXPECT_EQ(on->z, 0.0);
  // A quarter of a gap from x0: answered, x0, as GMP rounds it.
  Vec3 s{x0, 0.5, -1}, t{x1, 0.5, 3};
  std::optional<Vec3> near = segment_plane_nearest(s, t, a, b, c);
  ASSERT_TRUE(near);
  EXPECT_EQ(near->x, x0);
  EXPECT_EQ(near->x, nearest_double(segment_plane_exact(s, t, a, b, c)).x);
  // Outside the quick path's range: declined, never wrong.
  EXPECT_FALSE(segment_plane_nearest({1e-200, 0.5, -1}, {1e-200, 0.5, 1}, a, b, c));
}

}  // namespace
}  // namespace csgeval::kernel

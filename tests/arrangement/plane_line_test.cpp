// Guigue and Devillers' early exit (apart_along_plane_line) against CGAL's exact triangle
// intersection: for triangles that each cross the other's plane with no corner on it, "apart"
// exactly when CGAL says they do not intersect; over random triangles in general position and
// on a small grid (where the two segments on the planes' line often touch at an end).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <random>

#include "engine/arrangement/triangle_intersection.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using kernel::Sign;

bool cgal_intersect(const Vec3 (&a)[3], const Vec3 (&b)[3]) {
  auto pt = [](Vec3 v) { return K::Point_3(v.x, v.y, v.z); };
  return CGAL::do_intersect(K::Triangle_3(pt(a[0]), pt(a[1]), pt(a[2])), K::Triangle_3(pt(b[0]), pt(b[1]), pt(b[2])));
}

// Checks one pair when it is in the test's domain; counts it.
void check(const Vec3 (&a)[3], const Vec3 (&b)[3], size_t& apart, size_t& meeting) {
  Sign sa[3], sb[3];
  for (int k = 0; k < 3; ++k) {
    sa[k] = kernel::orient3d(b[0], b[1], b[2], a[k]);
    sb[k] = kernel::orient3d(a[0], a[1], a[2], b[k]);
  }
  for (int k = 0; k < 3; ++k)
    if (sa[k] == Sign::Zero || sb[k] == Sign::Zero) return;
  if ((sa[0] == sa[1] && sa[1] == sa[2]) || (sb[0] == sb[1] && sb[1] == sb[2])) return;  // one side: not this test's
  const bool ours = apart_along_plane_line(a, sa, b, sb);
  ASSERT_EQ(ours, !cgal_intersect(a, b));
  (ours ? apart : meeting) += 1;
}

TEST(PlaneLine, AgreesWithCGALInGeneralPosition) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(-1, 1);
  size_t apart = 0, meeting = 0;
  for (int i = 0; i < 40000; ++i) {
    Vec3 a[3], b[3];
    for (Vec3& v : a) v = {unit(rng), unit(rng), unit(rng)};
    for (Vec3& v : b) v = {unit(rng), unit(rng), unit(rng)};
    check(a, b, apart, meeting);
  }
  EXPECT_GT(apart, 1000u);
  EXPECT_GT(meeting, 1000u);
}

TEST(PlaneLine, AgreesWithCGALOnAGrid) {
  std::mt19937_64 rng(43);
  std::uniform_int_distribution<int> at(0, 4);
  size_t apart = 0, meeting = 0;
  for (int i = 0; i < 40000; ++i) {
    Vec3 a[3], b[3];
    for (Vec3& v : a) v = {double(at(rng)), double(at(rng)), double(at(rng))};
    for (Vec3& v : b) v = {double(at(rng)), double(at(rng)), double(at(rng))};
    check(a, b, apart, meeting);
  }
  EXPECT_GT(apart, 500u);
  EXPECT_GT(meeting, 500u);
}

}  // namespace
}  // namespace csgeval::arrangement

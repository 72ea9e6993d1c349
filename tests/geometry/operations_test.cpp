// Unit tests of the building blocks (no openscad needed): fragments, degree trigonometry and the
// order-dependent grid snapping.
#include <gtest/gtest.h>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/geometry.hpp"

namespace csgeval::geometry::test {
namespace {

TEST(Fragments, AsOpenscad2021) {
  EXPECT_EQ(get_fragments_from_r(1, {0, 12, 2}), 5);      // 2 pi r / $fs = 3.14 -> at least 5
  EXPECT_EQ(get_fragments_from_r(10, {0, 12, 2}), 30);    // 360 / $fa
  EXPECT_EQ(get_fragments_from_r(10, {0, 12, 0.5}), 30);
  EXPECT_EQ(get_fragments_from_r(3, {0, 1, 0.1}), 189);   // ceil(6 pi / 0.1)
  EXPECT_EQ(get_fragments_from_r(1, {2.5, 12, 2}), 3);    // $fn below 3
  EXPECT_EQ(get_fragments_from_r(1, {7.9, 12, 2}), 7);    // truncated
  EXPECT_EQ(get_fragments_from_r(1, {1.0 / 0.0, 12, 2}), 3);
  EXPECT_EQ(get_fragments_from_r(9e-7, {100, 12, 2}), 3);  // below the 2^-20 grid
}

TEST(DegreeTrig, ExactAtSpecialAngles) {
  EXPECT_EQ(cos_degrees(90), 0.0);
  EXPECT_EQ(sin_degrees(180), 0.0);
  EXPECT_EQ(sin_degrees(30), 0.5);
  EXPECT_EQ(cos_degrees(60), 0.5);
  EXPECT_EQ(sin_degrees(-90), -1.0);
  EXPECT_EQ(cos_degrees(720 + 45), M_SQRT1_2);
}

TEST(Quantize, TruncatesAndMergesWithAnAlreadySeenNeighbour) {
  const double g = kGridFine;
  auto snap = [](std::vector<Vec3> pts) {
    PolySet ps;
    ps.begin_polygon();
    for (const Vec3& p : pts) ps.append_vertex(p);
    ps.begin_polygon();
    for (const Vec3& p : pts) ps.append_vertex(p);
    quantize_vertices(ps);
    return ps;
  };
  // Truncation toward zero: 2.9 cells -> 2, -2.9 cells -> -2.
  PolySet a = snap({{2.9 * g, -2.9 * g, 0}, {100 * g, 0, 0}, {0, 100 * g, 0}});
  EXPECT_EQ(a.points[0], (Vec3{2 * g, -2 * g, 0}));
  // (10.5 g) lands in cell 10; (11.5 g) in cell 11, next to an already-seen cell: merged into it.
  PolySet b = snap({{10.5 * g, 0, 0}, {11.5 * g, 0, 0}, {0, 50 * g, 0}, {50 * g, 50 * g, 0}});
  ASSERT_EQ(b.polygon_count(), 2u);
  EXPECT_EQ(b.polygon(0).size(), 3u);  // the two collapsed into one vertex
  EXPECT_EQ(b.points[0], (Vec3{10 * g, 0, 0}));
  // The other order keeps cell 11.
  PolySet c = snap({{11.5 * g, 0, 0}, {10.5 * g, 0, 0}, {0, 50 * g, 0}, {50 * g, 50 * g, 0}});
  EXPECT_EQ(c.points[0], (Vec3{11 * g, 0, 0}));
  // A triangle that collapses to a point is removed.
  PolySet d = snap({{0.1 * g, 0, 0}, {0.2 * g, 0, 0}, {0.3 * g, 0, 0}});
  EXPECT_TRUE(d.empty());
}

}  // namespace
}  // namespace csgeval::geometry::test

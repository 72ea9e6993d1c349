// The coplanar merge removes the vertices that co-refinement left inside flat faces and on
// straight edges between them: a box with a bar across one side (the bar's corners fall inside
// the box's top and bottom faces, diagonals cross its concave edges) and a "#" of crossing bars
// come out with their corners only, while the unmerged results keep the rest; so does an input
// vertex on a straight edge that nothing cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/evaluate.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "tests/arrangement/test_meshes.hpp"

namespace csgeval {
namespace {

TEST(CoplanarMerge, FlatFacesLoseTheVerticesInsideThem) {
  // Union of [0,2]^3 and the bar [1,3] x [0.5,1.5] x [0,2]: a T-shaped prism along z.
  std::vector<TriangleMesh> operands{testing::box({0, 0, 0}, {2, 2, 2}), testing::box({1, 0.5, 0}, {3, 1.5, 2})};
  TriangleMesh m = evaluate_boolean(operands, extract::union_of(), EvaluateOptions{});
  // The prism's 16 corners only: the points where the faces' diagonals crossed the two concave
  // edges x = 2, y = 0.5 and x = 2, y = 1.5 lie on straight edges between two merged regions,
  // and both regions drop them (as OpenSCAD's Nef result has none). Two octagonal caps of 6
  // triangles, 8 sides of 2.
  EXPECT_EQ(m.vertices.size(), 16u);
  EXPECT_EQ(m.triangles.size(), 28u);
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_DOUBLE_EQ(signed_volume(m), 8.0 + 2.0);
  for (Vec3 p : m.vertices) EXPECT_NE(p.x, 1.0) << "a bar corner inside a box face survived";
  // Without the merge the bar's corners inside the box's top and bottom faces remain.
  EvaluateOptions unmerged;
  unmerged.merge_coplanar = false;
  TriangleMesh raw = evaluate_boolean(operands, extract::union_of(), unmerged);
  for (Vec3 corner : {Vec3{1, 0.5, 0}, Vec3{1, 1.5, 0}, Vec3{1, 0.5, 2}, Vec3{1, 1.5, 2}})
    EXPECT_NE(std::find(raw.vertices.begin(), raw.vertices.end(), corner), raw.vertices.end());
  EXPECT_GT(raw.triangles.size(), m.triangles.size());
  EXPECT_DOUBLE_EQ(signed_volume(raw), 10.0);
}

TEST(CoplanarMerge, CrossingBarsLeaveOnlyTheOutlinesCorners) {
  // A "#" of four bars 1 high: x bars at y in [1, 2] and [3, 4], y bars at x in [1, 2] and [3, 4].
  // Its outline has 8 arms (16 convex corners), 12 concave corners and a square hole: a prism
  // over 32 corners, caps of 32 triangles each (n + 2 holes - 2) and 32 sides of 2.
  std::vector<TriangleMesh> operands{testing::box({0, 1, 0}, {5, 2, 1}), testing::box({0, 3, 0}, {5, 4, 1}),
                                     testing::box({1, 0, 0}, {2, 5, 1}), testing::box({3, 0, 0}, {4, 5, 1})};
  TriangleMesh m = evaluate_boolean(operands, extract::union_of(), EvaluateOptions{});
  EXPECT_EQ(m.vertices.size(), 64u);
  EXPECT_EQ(m.triangles.size(), 128u);
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_DOUBLE_EQ(signed_volume(m), 4 * 5.0 - 4 * 1.0);
  // Every vertex is a corner of the outline: coordinates from the bars' own.
  for (Vec3 p : m.vertices)
    for (double c : {p.x, p.y}) EXPECT_EQ(c, std::round(c)) << "a vertex inside an edge survived";
  EvaluateOptions unmerged;
  unmerged.merge_coplanar = false;
  EXPECT_GT(evaluate_boolean(operands, extract::union_of(), unmerged).vertices.size(), 64u);
}

TEST(CoplanarMerge, InputVerticesOnStraightEdgesGoToo) {
  // A box whose top front edge has an input vertex at its middle, unioned with a box far away:
  // nothing cuts the first box's triangles, and its vertex on a straight edge still goes (as
  // OpenSCAD's Nef result has none; whether a triangle was cut must not matter: culling leaves
  // triangles whole that the full arrangement cuts).
  std::vector<TriangleMesh> operands{testing::box_with_a_vertex_on_an_edge(), testing::box({10, 0, 0}, {11, 1, 1})};
  TriangleMesh m = evaluate_boolean(operands, extract::union_of(), EvaluateOptions{});
  EXPECT_EQ(m.vertices.size(), 16u);
  EXPECT_EQ(m.triangles.size(), 24u);
  EXPECT_DOUBLE_EQ(signed_volume(m), 64.0 + 1.0);
  for (Vec3 p : m.vertices) EXPECT_FALSE(p.x == 2 && p.y == 0 && p.z == 4) << "the straight input vertex survived";
  EvaluateOptions unmerged;
  unmerged.merge_coplanar = false;
  EXPECT_EQ(evaluate_boolean(operands, extract::union_of(), unmerged).vertices.size(), 17u);
}

}  // namespace
}  // namespace csgeval

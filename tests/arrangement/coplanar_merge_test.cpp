// The coplanar merge removes the vertices that co-refinement left inside flat faces: a box
// with a bar across one side (the bar's corners fall inside the box's top and bottom faces)
// comes out without them, while the unmerged result keeps them.
#include <gtest/gtest.h>

#include <algorithm>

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
  // The prism's 16 corners, and 4 points where the faces' diagonals cross the two concave
  // edges x = 2, y = 0.5 and x = 2, y = 1.5: on a straight edge between two regions, which
  // the merge keeps (removing them needs both regions at once; OpenSCAD's Nef drops them).
  EXPECT_EQ(m.vertices.size(), 20u);
  EXPECT_EQ(m.triangles.size(), 36u);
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

}  // namespace
}  // namespace csgeval

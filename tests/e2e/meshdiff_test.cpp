// tools/meshdiff: the metrics of DESIGN.md's "How a result is judged" on meshes whose figures
// are known.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/e2e/meshes.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::tools {
namespace {

using e2e::append;
using e2e::box;

TEST(Meshdiff, FiguresOfABox) {
  const MeshFigures f = mesh_figures(box({0, 0, 0}, {1, 2, 3}));
  EXPECT_EQ(f.volume, 6);
  EXPECT_EQ(f.area, 22);
  EXPECT_EQ(f.bbox[1].z, 3);
  EXPECT_EQ(f.components, 1u);
  EXPECT_EQ(f.shells, 1u);
  EXPECT_EQ(f.euler, 2);
  EXPECT_TRUE(f.closed);
  EXPECT_TRUE(f.valid());
}

TEST(Meshdiff, TouchingBoxes) {
  // Along an edge: one component, one shell (the edge joins them), V - E + F = 14 - 35 + 24.
  const MeshFigures edge = mesh_figures(append(box({0, 0, 0}, {1, 1, 1}), box({1, 1, 0}, {2, 2, 1})));
  EXPECT_EQ(edge.components, 1u);
  EXPECT_EQ(edge.shells, 1u);
  EXPECT_EQ(edge.euler, 3);
  // At a vertex: one component, two shells, 15 - 36 + 24.
  const MeshFigures vertex = mesh_figures(append(box({0, 0, 0}, {1, 1, 1}), box({1, 1, 1}, {2, 2, 2})));
  EXPECT_EQ(vertex.components, 1u);
  EXPECT_EQ(vertex.shells, 2u);
  EXPECT_EQ(vertex.euler, 3);
  // Apart.
  EXPECT_EQ(mesh_figures(append(box({0, 0, 0}, {1, 1, 1}), box({3, 0, 0}, {4, 1, 1}))).components, 2u);
}

TEST(Meshdiff, AnOpenMeshIsNotValid) {
  TriangleMesh m = box({0, 0, 0}, {1, 1, 1});
  m.triangles.pop_back();
  const MeshFigures f = mesh_figures(m);
  EXPECT_FALSE(f.closed);
  EXPECT_FALSE(f.valid());
  const Comparison c = compare_meshes(m, box({0, 0, 0}, {1, 1, 1}));
  EXPECT_FALSE(c.match());
  EXPECT_EQ(c.differences.front(), "result not closed");
}

TEST(Meshdiff, ComparisonMeasuresTheDistance) {
  const TriangleMesh a = box({0, 0, 0}, {1, 1, 1});
  const Comparison same = compare_meshes(a, a);
  EXPECT_TRUE(same.match());
  EXPECT_EQ(same.hausdorff, 0);
  EXPECT_GT(same.hausdorff_samples, 8u);
  // Moved by 1e-3 along x: the volume is the same, the box and the surface are not.
  const Comparison moved = compare_meshes(box({1e-3, 0, 0}, {1 + 1e-3, 1, 1}), a);
  EXPECT_EQ(moved.volume_rel, 0);
  EXPECT_NEAR(moved.hausdorff, 1e-3, 1e-12);
  EXPECT_NEAR(moved.bbox_rel, 1e-3 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(moved.differences, (std::vector<std::string>{"bbox", "hausdorff"}));
  // Within the tolerances: 1e-7 of the diagonal.
  EXPECT_TRUE(compare_meshes(box({1e-7, 0, 0}, {1 + 1e-7, 1, 1}), a).match());
  // A bump in the middle of a face, away from every vertex, is found by the sampling.
  const Comparison bigger = compare_meshes(box({0, 0, 0}, {1, 1, 1.01}), a);
  EXPECT_NEAR(bigger.volume_rel, 0.01, 1e-12);
  EXPECT_NEAR(bigger.hausdorff, 0.01, 1e-12);
}

TEST(Meshdiff, FaceDistancesLocateWhereTheSurfacesPart) {
  // A taller box against the unit box: the unit box's top lies inside, 0.5 below the taller
  // top (the midpoint of its diagonal is 0.5 from every face); its bottom and sides lie on the
  // taller box's surface.
  const TriangleMesh tall = box({0, 0, 0}, {1, 1, 1.5}), unit = box({0, 0, 0}, {1, 1, 1});
  const std::vector<double> d = face_distances(unit, tall);
  ASSERT_EQ(d.size(), unit.triangles.size());
  size_t on_surface = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    const bool top = unit.vertices[unit.triangles[i][0]].z == 1 && unit.vertices[unit.triangles[i][1]].z == 1 &&
                     unit.vertices[unit.triangles[i][2]].z == 1;
    EXPECT_NEAR(d[i], top ? 0.5 : 0.0, 1e-12) << "triangle " << i;
    on_surface += !top;
  }
  EXPECT_EQ(on_surface, 10u);
  // The other way: every taller triangle reaching z = 1.5 is 0.5 from the unit box somewhere.
  for (double x : face_distances(tall, unit)) EXPECT_TRUE(std::fabs(x) < 1e-12 || std::fabs(x - 0.5) < 1e-12) << x;
  EXPECT_EQ(face_distances(unit, TriangleMesh{}), std::vector<double>(12, INFINITY));
}

}  // namespace
}  // namespace csgeval::tools

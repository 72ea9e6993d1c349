// Leaves that are the same solid (same_solid.hpp) and how the expression merges them: the same
// triangles in another order or split along the other diagonals of planar faces are one solid;
// a non-planar face split the other way, a mirror image, another color are not. Through a model:
// copies of a square turned by 180 degrees are one operand, the result OpenSCAD's.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/compile/same_solid.hpp"
#include "tests/e2e/support.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::compile {
namespace {

// A box from its eight corners (x fastest, then y, then z), each face split along the diagonal
// from its first corner (`other`: along the other diagonal).
TriangleMesh box(std::vector<Vec3> corners, bool other) {
  // Faces counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  TriangleMesh m;
  m.vertices = std::move(corners);
  for (const auto& f : faces) {
    if (!other) {
      m.triangles.push_back({uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2])});
      m.triangles.push_back({uint32_t(f[0]), uint32_t(f[2]), uint32_t(f[3])});
    } else {
      m.triangles.push_back({uint32_t(f[1]), uint32_t(f[2]), uint32_t(f[3])});
      m.triangles.push_back({uint32_t(f[1]), uint32_t(f[3]), uint32_t(f[0])});
    }
  }
  return m;
}

std::vector<Vec3> unit_corners() {
  std::vector<Vec3> c;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) c.push_back({double(x), double(y), double(z)});
  return c;
}

Compiled leaves(std::vector<TriangleMesh> meshes) {
  Compiled c;
  c.dimension = geometry::Dimension::k3;
  c.provenance.assign(meshes.size(), Provenance{"polyhedron", {}, std::nullopt});
  c.triangle_provenance.resize(meshes.size());
  c.meshes = std::move(meshes);
  return c;
}

TEST(SameSolid, OtherDiagonalsAndOrdersOfPlanarFacesAreTheSameSolid) {
  TriangleMesh a = box(unit_corners(), false), b = box(unit_corners(), true);
  // b's vertices in another order (and one repeated), its triangles reversed and rotated.
  std::vector<uint32_t> perm = {5, 2, 7, 0, 3, 6, 1, 4};
  TriangleMesh c;
  c.vertices.resize(9);
  for (uint32_t v = 0; v < 8; ++v) c.vertices[perm[v]] = b.vertices[v];
  c.vertices[8] = b.vertices[3];
  for (auto t : b.triangles) {
    for (uint32_t& v : t) v = v == 3 ? 8 : perm[v];
    c.triangles.push_back({t[1], t[2], t[0]});
  }
  std::reverse(c.triangles.begin(), c.triangles.end());
  const Compiled compiled = leaves({a, b, c, box(unit_corners(), false)});
  EXPECT_EQ(same_solid_leaves(compiled), (std::vector<uint32_t>{0, 0, 0, 0}));
}

TEST(SameSolid, NonPlanarFacesMirrorsAndColorsAreNot) {
  // One corner lifted: the faces at it are not planar, so the two splits are different solids.
  std::vector<Vec3> lifted = unit_corners();
  lifted[7].z = 1.25;
  // The mirror image (x -> -x) of the box with its triangles kept: inside out, not the same.
  TriangleMesh mirrored = box(unit_corners(), false);
  for (Vec3& p : mirrored.vertices) p.x = 1 - p.x;
  Compiled compiled = leaves({box(lifted, false), box(lifted, true), mirrored, box(unit_corners(), false),
                              box(unit_corners(), true)});
  compiled.provenance[4].color = Rgba{1, 0, 0, 1};
  EXPECT_EQ(same_solid_leaves(compiled), (std::vector<uint32_t>{0, 1, 2, 3, 4}));
  // The same box with a second color is the same solid as the first of that color.
  compiled.meshes.push_back(box(unit_corners(), false));
  compiled.provenance.push_back(compiled.provenance[4]);
  compiled.triangle_provenance.emplace_back();
  EXPECT_EQ(same_solid_leaves(compiled).back(), 4u);
}

// A ring of squares turned by multiples of 30 degrees, twelve of them: each square is the one
// turned 180 degrees further (OpenSCAD's rotation matrices, negated exactly), and with the
// other three diagonals of its side faces. Six operands remain; the solid is OpenSCAD's.
TEST(SameSolid, ARingOfSquaresTurnedPastHalfATurnIsHalfTheOperands) {
  const char* rows[12] = {"[[1, 0, 0, 0], [0, 1, 0, 0]",
                          "[[0.866025, -0.5, 0, 0], [0.5, 0.866025, 0, 0]",
                          "[[0.5, -0.866025, 0, 0], [0.866025, 0.5, 0, 0]",
                          "[[0, -1, 0, 0], [1, 0, 0, 0]",
                          "[[-0.5, -0.866025, 0, 0], [0.866025, -0.5, 0, 0]",
                          "[[-0.866025, -0.5, 0, 0], [0.5, -0.866025, 0, 0]",
                          "[[-1, 0, 0, 0], [0, -1, 0, 0]",
                          "[[-0.866025, 0.5, 0, 0], [-0.5, -0.866025, 0, 0]",
                          "[[-0.5, 0.866025, 0, 0], [-0.866025, -0.5, 0, 0]",
                          "[[0, 1, 0, 0], [-1, 0, 0, 0]",
                          "[[0.5, 0.866025, 0, 0], [-0.866025, 0.5, 0, 0]",
                          "[[0.866025, 0.5, 0, 0], [-0.5, 0.866025, 0, 0]"};
  std::string csg = "union() {";
  for (const char* r : rows)
    csg += std::string(" multmatrix(") + r + ", [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [2, 1, 1], center = true);";
  csg += " }";
  const e2e::Evaluated e = e2e::evaluate_text(csg);
  EXPECT_EQ(e.stats.same_operands, 6u);
  EXPECT_EQ(e.stats.leaves, 6u);
  EXPECT_EQ(e.stats.top.arrangement.input_triangles, 6u * 12);
  if (!e2e::have_openscad()) GTEST_SKIP() << "openscad is not on PATH (tools/install-deps.sh installs it)";
  e2e::TempDir dir;
  std::string log;
  const TriangleMesh ref = e2e::openscad_result(csg, dir.path(), &log);
  ASSERT_FALSE(ref.empty()) << log;
  const tools::Comparison c = tools::compare_meshes(e.model.mesh, ref);
  EXPECT_TRUE(c.match()) << " volume_rel " << c.volume_rel << " hausdorff_rel " << c.hausdorff_rel;
  EXPECT_EQ(e.model.mesh.vertices.size(), ref.vertices.size());
}

}  // namespace
}  // namespace csgeval::compile

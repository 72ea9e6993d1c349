// evaluate_model: exact results of small models, operands OpenSCAD would drop, barriers over
// booleans, and agreement with OpenSCAD 2021.01 itself (when openscad is on PATH).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <tuple>

#include "engine/compile/provenance.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "engine/round/self_intersections.hpp"
#include "tests/e2e/support.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::e2e {
namespace {

const std::string kTwoTetrahedraSharingAVertex =
    // One polyhedron, two tetrahedra meeting at the origin: a closed PWN mesh with a non-manifold
    // vertex, which CGAL 2021's polyhedron builder refuses.
    "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], "
    "faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2], [0, 5, 4], [0, 4, 6], [0, 6, 5], [4, 5, 6]]);";

compile::ModelOptions with_face_provenance() {
  compile::ModelOptions o;
  o.face_provenance = true;
  return o;
}

void expect_valid(const TriangleMesh& m) {
  EXPECT_TRUE(is_closed(m));
  EXPECT_EQ(count_degenerate_triangles(m), 0u);
  EXPECT_TRUE(round::find_self_intersections(m).empty());
}

TEST(EvaluateModel, UnionDifferenceIntersectionOfCubesAreExact) {
  const std::string shifted = "multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [1, 1, 1]);";
  Evaluated u = evaluate_text("union() { cube(size = [1, 1, 1]); " + shifted + " }");
  EXPECT_EQ(signed_volume(u.model.mesh), 1.5);
  EXPECT_EQ(surface_area(u.model.mesh), 8);
  EXPECT_EQ(euler_characteristic(u.model.mesh), 2);
  expect_valid(u.model.mesh);
  Evaluated i = evaluate_text("intersection() { cube(size = [1, 1, 1]); " + shifted + " }");
  EXPECT_EQ(signed_volume(i.model.mesh), 0.5);
  Evaluated d = evaluate_text("difference() { cube(size = [1, 1, 1]); " + shifted + " }");
  EXPECT_EQ(signed_volume(d.model.mesh), 0.5);
  // A cavity: two shells, one solid.
  Evaluated v = evaluate_text("difference() { cube(size = 2, center = true); cube(size = 1, center = true); }");
  EXPECT_EQ(signed_volume(v.model.mesh), 7);
  EXPECT_EQ(count_components(v.model.mesh), 2u);
  EXPECT_EQ(euler_characteristic(v.model.mesh), 4);
  expect_valid(v.model.mesh);
}

TEST(EvaluateModel, KeepsAClosedOperandThatOpenSCADDrops) {
  Evaluated e = evaluate_text("union() { " + kTwoTetrahedraSharingAVertex +
                              " multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(); }");
  EXPECT_TRUE(e.warned("OpenSCAD 2021.01 would drop this operand")) << e.warnings.messages().size();
  EXPECT_NEAR(signed_volume(e.model.mesh), 1 + 2.0 / 6, 1e-15);
  expect_valid(e.model.mesh);
  // The evidence that OpenSCAD's result misses it: only the cube is left there.
  if (!have_openscad()) GTEST_SKIP() << "openscad is not on PATH: OpenSCAD's side not checked";
  TempDir dir;
  std::string log;
  const TriangleMesh ref = openscad_result(
      "union() { " + kTwoTetrahedraSharingAVertex + " multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(); }",
      dir.path(), &log);
  EXPECT_EQ(signed_volume(ref), 1) << log;
}

TEST(EvaluateModel, AnInsideOutPolyhedronIsSolidAsInOpenSCAD) {
  // Faces counter-clockwise seen from outside: inside-out for OpenSCAD, whose CGAL path still
  // makes a solid of it (1 + 1/6, measured with openscad 2021.01).
  Evaluated e = evaluate_text(
      "union() { polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 2, 1], [0, 1, 3], "
      "[0, 3, 2], [1, 2, 3]]); multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(); }");
  EXPECT_NEAR(signed_volume(e.model.mesh), 1 + 1.0 / 6, 1e-15);
  expect_valid(e.model.mesh);
}

TEST(EvaluateModel, DropsAnOpenOperandWithAWarning) {
  // A tetrahedron without its base: no inside. OpenSCAD drops it ("The given mesh is not closed!").
  Evaluated e = evaluate_text(
      "union() { polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 3, 1], [0, 2, 3], "
      "[1, 3, 2]]); multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(); }");
  EXPECT_TRUE(e.warned("not closed")) << (e.warnings.messages().empty() ? "" : e.warnings.messages()[0]);
  EXPECT_TRUE(e.warned("dropped"));
  EXPECT_EQ(signed_volume(e.model.mesh), 1);
}

TEST(EvaluateModel, TheEngineDropsAnOpenTopLevelMeshAndRetries) {
  // No boolean: the mesh goes to the engine as it is; the engine finds it open
  // (arrangement::NotClosedError), it is dropped with a warning, and nothing is left.
  Evaluated e = evaluate_text(
      "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 3, 1], [0, 2, 3], [1, 3, 2]]);");
  EXPECT_TRUE(e.model.mesh.empty());
  EXPECT_TRUE(e.warned("its edges do not cancel"));
  EXPECT_EQ(e.stats.dropped_operands, 1u);
}

TEST(EvaluateModel, BarriersSeeTheirBooleanChildrenTransformed) {
  // hull() of a union under a translation: the nested boolean comes back in the hull's frame.
  Evaluated e = evaluate_text(
      "hull() { multmatrix([[1, 0, 0, 10], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { cube(); "
      "multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(); } }");
  const tools::MeshFigures f = tools::mesh_figures(e.model.mesh);
  EXPECT_EQ(f.bbox[0].x, 10);
  EXPECT_EQ(f.bbox[1].x, 11.5);
  EXPECT_EQ(f.volume, 1.5);
  EXPECT_EQ(e.stats.boolean_calls, 2u);  // the nested union, then the hull's self-union
}

TEST(EvaluateModel, FacesKeepTheirLeafNodeAndColor) {
  // Red cube [0,1]^3, blue cube [0.5,1.5]x[0,1]^2 rotated with it (a nested boolean), a green
  // sphere far away: every face tells where it comes from.
  Evaluated e = evaluate_text(
      "union() { multmatrix([[0.866025, -0.5, 0, 0], [0.5, 0.866025, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { "
      "color([1, 0, 0, 1]) cube(size = [1, 1, 1]); color([0, 0, 1, 1]) multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], "
      "[0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [1, 1, 1]); } color([0, 1, 0, 1]) multmatrix([[1, 0, 0, 10], "
      "[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere(r = 1); }",
      with_face_provenance());
  EXPECT_EQ(e.stats.boolean_calls, 2u);  // the rotated union on its own, then the whole
  const std::vector<const compile::Provenance*> from = compile::face_provenance(e.model.mesh, e.model.compiled);
  ASSERT_EQ(from.size(), e.model.mesh.triangles.size());
  size_t red = 0, blue = 0, green = 0;
  for (size_t t = 0; t < from.size(); ++t) {
    ASSERT_NE(from[t], nullptr) << t;
    ASSERT_TRUE(from[t]->color);
    const Triangle& tri = e.model.mesh.triangles[t];
    const Vec3 c = (1.0 / 3) * (e.model.mesh.vertices[tri[0]] + e.model.mesh.vertices[tri[1]] + e.model.mesh.vertices[tri[2]]);
    // Undo the rotation (cos 30, sin 30) to see which cube's part the face is in.
    const double x = 0.866025 * c.x + 0.5 * c.y;
    const compile::Rgba color = *from[t]->color;
    if (c.x > 5) {
      EXPECT_EQ(color, (compile::Rgba{0, 1, 0, 1}));
      EXPECT_EQ(from[t]->node, "sphere");
      ++green;
    } else if (x < 0.49) {
      EXPECT_EQ(color, (compile::Rgba{1, 0, 0, 1})) << x;
      EXPECT_EQ(from[t]->node, "cube");
      ++red;
    } else if (x > 1.01) {
      EXPECT_EQ(color, (compile::Rgba{0, 0, 1, 1})) << x;
      ++blue;
    }
  }
  EXPECT_GT(red, 0u);
  EXPECT_GT(blue, 0u);
  EXPECT_GT(green, 0u);
}

TEST(EvaluateModel, WithoutFaceProvenanceANestedResultsFacesAreItsMultmatrixs) {
  // The rotated union's faces are not searched for their leaves (no colors asked for): they are
  // the multmatrix's, the far sphere's its own; the mesh is the same either way.
  const std::string csg =
      "union() { multmatrix([[0.866025, -0.5, 0, 0], [0.5, 0.866025, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { "
      "color([1, 0, 0, 1]) cube(size = [1, 1, 1]); multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], "
      "[0, 0, 0, 1]]) cube(size = [1, 1, 1]); } multmatrix([[1, 0, 0, 10], [0, 1, 0, 0], [0, 0, 1, 0], "
      "[0, 0, 0, 1]]) sphere(r = 1); }";
  const Evaluated e = evaluate_text(csg);
  const Evaluated with = evaluate_text(csg, with_face_provenance());
  EXPECT_EQ(e.model.mesh.vertices, with.model.mesh.vertices);
  EXPECT_EQ(e.model.mesh.triangles, with.model.mesh.triangles);
  const std::vector<const compile::Provenance*> from = compile::face_provenance(e.model.mesh, e.model.compiled);
  size_t multmatrix = 0, sphere = 0;
  for (const compile::Provenance* p : from) {
    ASSERT_NE(p, nullptr);
    if (p->node == "multmatrix") ++multmatrix;
    else if (p->node == "sphere") ++sphere;
    else ADD_FAILURE() << p->node;
  }
  EXPECT_GT(multmatrix, 0u);
  EXPECT_GT(sphere, 0u);
}

// Nested booleans run side by side on two threads (nested_jobs.hpp): the same mesh as on one,
// and their messages where a sequential walk makes them, before the walk's later ones.
TEST(EvaluateModel, NestedBooleansOnTwoThreadsGiveTheSequentialResultAndMessages) {
  const std::string open_tetrahedron =  // one face missing: OpenSCAD drops it from the boolean
      "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);";
  std::string csg = "union() {";
  for (int i = 0; i < 6; ++i) {
    const double c = std::cos(0.3 * (i + 1)), s = std::sin(0.3 * (i + 1));
    csg += " multmatrix([[" + std::to_string(c) + ", " + std::to_string(-s) + ", 0, " + std::to_string(i) + "], [" +
           std::to_string(s) + ", " + std::to_string(c) + ", 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { "
           "sphere($fn = 24, r = " + std::to_string(0.8 + 0.01 * i) +  // (six different booleans)
           "); multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) "
           "cube(size = [1, 1, 1]);" + (i % 2 == 0 ? " " + open_tetrahedron : std::string()) + " }";
  }
  csg += " square(size = [1, 1]); }";  // the walk's own warning, after every nested boolean
  std::vector<std::string> messages[2];
  TriangleMesh meshes[2];
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const Evaluated e = evaluate_text(csg);
    EXPECT_EQ(e.stats.boolean_calls, 7u);
    messages[threads - 1] = e.warnings.messages();
    meshes[threads - 1] = e.model.mesh;
  }
  EXPECT_EQ(meshes[0].vertices, meshes[1].vertices);
  EXPECT_EQ(meshes[0].triangles, meshes[1].triangles);
  EXPECT_EQ(messages[0], messages[1]);
  ASSERT_EQ(messages[1].size(), 4u);
  for (int i = 0; i < 3; ++i) EXPECT_NE(messages[1][i].find("not closed"), std::string::npos) << messages[1][i];
  EXPECT_NE(messages[1][3].find("Ignoring 2D child"), std::string::npos) << messages[1][3];
  // In the order of the nested booleans: their columns are those of the polyhedra.
  const auto column = [](const std::string& m) { return std::stoi(m.substr(m.find("t.csg:1:") + 8)); };
  for (int i = 0; i + 1 < 3; ++i) EXPECT_LT(column(messages[1][i]), column(messages[1][i + 1]));
}

// Nested booleans that are the same in their own frames (a tree's repeated branches) are
// evaluated once (nested_jobs.hpp, same_boolean.hpp), on one thread and on two: six rotated
// copies of one union, apart from each other, make two boolean calls (the copy and the top
// level), and the result is six times the copy's volume, the same mesh on one and two threads.
TEST(EvaluateModel, RepeatedNestedBooleansAreEvaluatedOnce) {
  const std::string copy = "union() { sphere($fn = 24, r = 0.8); multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], "
                           "[0, 0, 0, 1]]) cube(size = [1, 1, 1]); }";
  const std::string rotated = "multmatrix([[0.6, -0.8, 0, 0], [0.8, 0.6, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) " + copy;
  std::string csg = "union() {";
  for (int i = 0; i < 6; ++i)
    csg += " multmatrix([[1, 0, 0, " + std::to_string(4 * i) + "], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) " + rotated;
  csg += " }";
  const double one = tools::mesh_figures(evaluate_text(rotated).model.mesh).volume;
  EXPECT_GT(one, 2.5);
  TriangleMesh meshes[2];
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const Evaluated e = evaluate_text(csg);
    EXPECT_EQ(e.stats.boolean_calls, 2u) << threads << " threads";
    EXPECT_TRUE(e.warnings.messages().empty());
    meshes[threads - 1] = e.model.mesh;
  }
  EXPECT_NEAR(tools::mesh_figures(meshes[0]).volume, 6 * one, 1e-9 * one);
  EXPECT_EQ(meshes[0].vertices, meshes[1].vertices);
  EXPECT_EQ(meshes[0].triangles, meshes[1].triangles);
}

// The leaves of one boolean are meshed side by side (tree_walk.cpp, operands_of): on two
// threads the same mesh as on one, and each leaf's warning in the order of the leaves, also when
// an early leaf takes long (a large open sheet) and a later one is quick.
TEST(EvaluateModel, LeavesMeshedOnTwoThreadsGiveTheSequentialResultAndMessages) {
  std::string sheet = "polyhedron(points = [";  // 150 x 150 squares in a plane: not closed
  const int n = 150;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) sheet += (i + j ? ", [" : "[") + std::to_string(i) + ", " + std::to_string(j) + ", 0]";
  sheet += "], faces = [";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1;
      sheet += std::string(i + j ? ", " : "") + "[" + std::to_string(a) + ", " + std::to_string(b) + ", " +
               std::to_string(b + 1) + ", " + std::to_string(a + 1) + "]";
    }
  sheet += "]);";
  const std::string open_tetrahedron =
      "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);";
  const std::string csg = "union() { " + sheet + " " + open_tetrahedron + " sphere($fn = 60, r = 2); " +
                          open_tetrahedron + " cube(size = [3, 1, 1]); }";
  std::vector<std::string> messages[2];
  TriangleMesh meshes[2];
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const Evaluated e = evaluate_text(csg);
    EXPECT_EQ(e.stats.leaves, 2u);  // the sphere and the cube
    messages[threads - 1] = e.warnings.messages();
    meshes[threads - 1] = e.model.mesh;
  }
  EXPECT_EQ(meshes[0].vertices, meshes[1].vertices);
  EXPECT_EQ(meshes[0].triangles, meshes[1].triangles);
  expect_valid(meshes[1]);
  EXPECT_EQ(messages[0], messages[1]);
  ASSERT_EQ(messages[1].size(), 3u);
  const auto column = [](const std::string& m) { return std::stoi(m.substr(m.find("t.csg:1:") + 8)); };
  for (int i = 0; i < 3; ++i) EXPECT_NE(messages[1][i].find("not closed"), std::string::npos) << messages[1][i];
  for (int i = 0; i + 1 < 3; ++i) EXPECT_LT(column(messages[1][i]), column(messages[1][i + 1]));
}

TEST(EvaluateModel, ADeepNestedBooleanOnTwoThreads) {
  // 300 nested differences under a rotation: too deep for a worker thread's stack, evaluated on
  // the walk's (nested_jobs.cpp); the same mesh as on one thread.
  std::string csg = "multmatrix([[0.8, -0.6, 0, 0], [0.6, 0.8, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) ";
  const int depth = 300;  // (concentric spheres: nested shells, nothing to intersect)
  for (int i = 0; i < depth; ++i)
    csg += "difference() { sphere($fn = 8, r = " + std::to_string(10 - 0.02 * i) + "); ";
  csg += "sphere($fn = 8, r = 1);";
  for (int i = 0; i < depth; ++i) csg += " }";
  TriangleMesh meshes[2];
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    meshes[threads - 1] = evaluate_text(csg).model.mesh;
  }
  EXPECT_FALSE(meshes[1].empty());
  EXPECT_EQ(meshes[0].vertices, meshes[1].vertices);
  EXPECT_EQ(meshes[0].triangles, meshes[1].triangles);
}

// Culling must not change the output, vertex for vertex. brio_13 (hulls of a minkowski with
// faces on one another) culled by force kept 15 vertices on straight edges that the unculled
// output dropped, while the coplanar merge left input triangles kept whole out of its regions
// (the full arrangement cut triangles there that the culled one kept whole).
TEST(EvaluateModel, ForcedCullingGivesACorpusModelsUnculledOutput) {
  const fs::path file = fs::path(CSGEVAL_CORPUS_DIR) / "MiscThingiverse" / "WithMinkowski" / "brio_13.csg";
  if (!fs::exists(file)) GTEST_SKIP() << "no corpus at " << CSGEVAL_CORPUS_DIR;
  const std::string csg = slurp(file);
  compile::ModelOptions forced;
  forced.engine.always_cull = true;
  const Evaluated culled = evaluate_text(csg, forced, file.parent_path());
  EXPECT_TRUE(culled.stats.top.arrangement.culled);
  const char* before = std::getenv("CSGEVAL_NO_CULL");
  setenv("CSGEVAL_NO_CULL", "1", 1);
  const Evaluated full = evaluate_text(csg, {}, file.parent_path());
  if (!before) unsetenv("CSGEVAL_NO_CULL");
  EXPECT_FALSE(full.stats.top.arrangement.culled);
  const auto less = [](Vec3 a, Vec3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  const auto sorted = [&](std::vector<Vec3> v) {
    std::sort(v.begin(), v.end(), less);
    return v;
  };
  ASSERT_FALSE(full.model.mesh.empty());
  EXPECT_EQ(culled.model.mesh.triangles.size(), full.model.mesh.triangles.size());
  const std::vector<Vec3> a = sorted(culled.model.mesh.vertices), b = sorted(full.model.mesh.vertices);
  std::vector<Vec3> only_one;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(only_one), less);
  EXPECT_EQ(only_one.size(), 0u) << "vertices in one output only (culled " << a.size() << ", unculled " << b.size() << ")";
  expect_valid(culled.model.mesh);
}

TEST(EvaluateModel, ATwoDimensionalModel) {
  Evaluated e = evaluate_text("difference() { square(size = [2, 2]); square(size = [1, 1]); }");
  EXPECT_EQ(e.model.dimension, geometry::Dimension::k2);
  EXPECT_FALSE(e.model.polygon.empty());
  EXPECT_TRUE(e.model.mesh.empty());
}

// Small models in the corpus's style against OpenSCAD's own CGAL result.
class AgainstOpenSCAD : public ::testing::TestWithParam<const char*> {};

TEST_P(AgainstOpenSCAD, Matches) {
  if (!have_openscad()) GTEST_SKIP() << "openscad is not on PATH";
  TempDir dir;
  std::string log;
  const TriangleMesh ref = openscad_result(GetParam(), dir.path(), &log);
  ASSERT_FALSE(ref.empty()) << log;
  const Evaluated e = evaluate_text(GetParam());
  const tools::Comparison c = tools::compare_meshes(e.model.mesh, ref);
  std::string diffs;
  for (const std::string& d : c.differences) diffs += d + " ";
  EXPECT_TRUE(c.match()) << diffs << " volume_rel " << c.volume_rel << " hausdorff_rel " << c.hausdorff_rel;
  EXPECT_LT(c.volume_rel, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    SmallModels, AgainstOpenSCAD,
    ::testing::Values(
        // a rotated boolean (an exact transform of a Nef in OpenSCAD) unioned with a sphere
        "union() { multmatrix([[0.866025, -0.5, 0, 1], [0.5, 0.866025, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) "
        "difference() { cube(size = [4, 4, 4], center = true); cylinder($fn = 24, h = 6, r = 1.5, center = true); } "
        "sphere($fn = 20, r = 2); }",
        // intersections with an empty-making operand and nested differences
        "difference() { intersection() { sphere($fn = 30, r = 3); cube(size = 4.5, center = true); } "
        "group() { multmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) cylinder($fn = 16, h = 8, r = 1, "
        "center = true); cylinder($fn = 16, h = 8, r = 1, center = true); } }",
        // touching along faces and edges: components and Euler characteristic
        "union() { cube(size = [1, 1, 1]); multmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]]) "
        "cube(size = [1, 1, 1]); multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]) cube(size = [1, 1, 1]); }",
        // an extrusion and a hull over a union
        "difference() { linear_extrude(height = 3, twist = 45, slices = 4) square(size = [4, 2], center = true); "
        "hull() { union() { sphere($fn = 12, r = 1); multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 3], [0, 0, 0, 1]]) "
        "sphere($fn = 12, r = 0.5); } } }",
        // rotated differences whose operands share faces (coplanar in their own frame only), nested
        "union() { multmatrix([[0.75, -0.216506, 0.625, 0], [0.433013, 0.875, -0.216506, 0], [-0.5, 0.433013, 0.75, 0], "
        "[0, 0, 0, 1]]) difference() { cube(size = [6, 6, 6], center = true); cube(size = [6, 4.9, 4.9], center = true); "
        "cube(size = [4.9, 6, 4.9], center = true); } multmatrix([[0.67101, -0.200354, 0.713865, 0], [0.469846, 0.859711, "
        "-0.200354, 0], [-0.573576, 0.469846, 0.67101, 0], [0, 0, 0, 1]]) difference() { cube(size = [7, 7, 7], center = "
        "true); cube(size = [7, 5.9, 5.9], center = true); cube(size = [5.9, 7, 5.9], center = true); } }",
        // two rotated unions meeting on the plane x = 0 (exact only if the transforms are exact)
        "union() { multmatrix([[0.866025, -0.5, 0, 0], [0.5, 0.866025, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { "
        "cube(size = [2, 2, 1]); cylinder($fn = 12, h = 2, r = 0.5); } multmatrix([[-0.866025, 0.5, 0, 0], [0.5, "
        "0.866025, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) union() { cube(size = [2, 2, 1]); cylinder($fn = 12, h = 2, r = 0.5); } }",
        // a mirrored, scaled boolean
        "multmatrix([[-1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 0.5, 0], [0, 0, 0, 1]]) union() { cube(size = [1, 2, 3]); "
        "multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0.5], [0, 0, 1, 0.5], [0, 0, 0, 1]]) sphere($fn = 16, r = 1); }",
        // minkowski of non-convex operands: convex decompositions, pairwise hulls, their union
        "minkowski(convexity = 0) { union() { cube(size = [2, 1, 1]); cube(size = [1, 2, 1]); } sphere($fn = 8, r = 0.3); }",
        "minkowski(convexity = 0) { difference() { cube(size = 3, center = true); cube(size = [1, 1, 4], center = true); } "
        "cube(size = 0.5); }",
        "minkowski(convexity = 0) { polyhedron(points = [[0, 0, 0], [4, 0, 0], [4, 4, 0], [2, 1, 0], [0, 4, 0], [0, 0, 2], "
        "[4, 0, 2], [4, 4, 2], [2, 1, 2], [0, 4, 2]], faces = [[0, 1, 2, 3, 4], [9, 8, 7, 6, 5], [0, 5, 6, 1], [1, 6, 7, 2], "
        "[2, 7, 8, 3], [3, 8, 9, 4], [4, 9, 5, 0]], convexity = 1); cylinder($fn = 6, h = 0.5, r = 0.4, center = true); }",
        "minkowski(convexity = 0) { linear_extrude(height = 1) polygon(points = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], "
        "[0, 2]]); cube(size = 0.1); }",
        // a minkowski union (a Nef in OpenSCAD: not snapped again) in a boolean and in a minkowski
        "union() { minkowski(convexity = 0) { union() { cube(size = [2, 1, 1]); cube(size = [1, 2, 1]); } "
        "sphere($fn = 8, r = 0.3); } multmatrix([[1, 0, 0, 0.7], [0, 1, 0, 0.7], [0, 0, 1, 0.5], [0, 0, 0, 1]]) "
        "cube(size = 1.3); }",
        "minkowski(convexity = 0) { minkowski(convexity = 0) { union() { cube(size = [2, 1, 1]); cube(size = [1, 2, 1]); } "
        "sphere($fn = 8, r = 0.3); } cube(size = 0.25); }",
        // a solid with a cavity: the cavity shrinks by the other operand (CGAL's decomposition of
        // the Nef keeps it), and a second cavity inside an island in the first
        "minkowski(convexity = 0) { difference() { cube(size = [4, 4, 4], center = true); cube(size = [2, 2, 2], center = true); } "
        "cube(size = [0.5, 0.5, 0.5], center = true); }",
        // non-planar faces of more than 3 points: OpenSCAD retries its Nef construction with the
        // tessellated faces, whose diagonals decide the volume (when CGAL's assertion is one it
        // recognises; on others, e.g. "ss_circle.has_on(sp_0)", it drops the polyhedron with
        // "CGAL error in CGAL_Nef_polyhedron3()", which csgeval does not reproduce yet)
        "polyhedron(points = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1.3], [1, 1, 1], [0, 1, 1.4]], "
        "faces = [[0, 1, 2, 3], [4, 7, 6, 5], [0, 4, 5, 1], [1, 5, 6, 2], [2, 6, 7, 3], [3, 7, 4, 0]], convexity = 1);",
        "minkowski(convexity = 0) { union() { difference() { cube(size = [6, 6, 6], center = true); cube(size = [4, 4, 4], "
        "center = true); } difference() { cube(size = [2, 2, 2], center = true); cube(size = [1, 1, 1], center = true); } } "
        "sphere($fn = 6, r = 0.2); }"));

}  // namespace
}  // namespace csgeval::e2e

// The public API (include/csgeval/csgeval.hpp) as a user sees it: only the installed header, no
// engine type. Volumes are exact for axis-aligned boxes on the 2^-20 grid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csgeval/csgeval.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

// An axis-aligned box [x0, x0 + size]^3 as a closed, outward-oriented mesh.
csgeval::Mesh box(double x0, double y0, double z0, double size) {
  csgeval::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({x0 + size * (i & 1), y0 + size * ((i >> 1) & 1), z0 + size * ((i >> 2) & 1)});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

struct Scratch {
  fs::path path = fs::temp_directory_path() / ("csgeval_api_" + std::to_string(getpid()));
  Scratch() { fs::create_directories(path); }
  ~Scratch() { fs::remove_all(path); }
};

TEST(Api, EvaluatesCsgTextToAMeshWithStats) {
  const csgeval::Result r = csgeval::evaluate_csg(
      "difference() { cube(size = [10, 10, 10]); multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 5], [0, 0, 0, 1]]) cube(size = [10, 10, 10]); }");
  ASSERT_EQ(r.dimension(), csgeval::Dimension::k3);
  EXPECT_DOUBLE_EQ(r.mesh().volume(), 1000.0 - 125.0);
  EXPECT_DOUBLE_EQ(r.mesh().area(), 600.0);
  EXPECT_TRUE(r.warnings().empty());
  EXPECT_EQ(r.stats().leaves, 2u);
  EXPECT_EQ(r.stats().boolean_calls, 1u);
  EXPECT_EQ(r.stats().same_operands, 0u);
  EXPECT_GT(r.stats().arrangement_faces, 0u);
  EXPECT_GE(r.stats().seconds, r.stats().seconds_booleans);
}

TEST(Api, CopiesOfASolidAreOneOperand) {
  // The second cube is the first turned by 180 degrees about z: the same solid.
  const csgeval::Result r = csgeval::evaluate_csg(
      "union() { cube(size = [2, 1, 1], center = true); multmatrix([[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, "
      "1]]) cube(size = [2, 1, 1], center = true); cube(size = [1, 2, 1], center = true); }");
  EXPECT_DOUBLE_EQ(r.mesh().volume(), 3.0);
  EXPECT_EQ(r.stats().leaves, 2u);
  EXPECT_EQ(r.stats().same_operands, 1u);
}

TEST(Api, TwoDimensionalResultIsPolygons) {
  const csgeval::Result r = csgeval::evaluate_csg("difference() { square(size = [4, 4]); square(size = [2, 2]); }");
  ASSERT_EQ(r.dimension(), csgeval::Dimension::k2);
  EXPECT_TRUE(r.mesh().empty());
  EXPECT_DOUBLE_EQ(r.polygons().area(), 12.0);
}

TEST(Api, BadInputIsAnErrorWithItsPlace) {
  try {
    csgeval::Options o;
    o.name = "bad.csg";
    csgeval::evaluate_csg("cube(size = 1);\n  sphere(r = );", o);
    FAIL() << "no error";
  } catch (const csgeval::Error& e) {
    EXPECT_EQ(e.file(), "bad.csg");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_GT(e.column(), 0u);
    EXPECT_EQ(std::string(e.what()).rfind("bad.csg:2:", 0), 0u) << e.what();
  }
}

TEST(Api, WarningsCarryTheirPlaceAndStrictMakesThemErrors) {
  const std::string text = "union() {\n  cube(size = 1);\n  import(file = \"missing.stl\");\n}";
  const csgeval::Result r = csgeval::evaluate_csg(text);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_EQ(r.warnings()[0].kind, csgeval::Warning::Kind::kWarning);
  EXPECT_EQ(r.warnings()[0].line, 3u);
  EXPECT_DOUBLE_EQ(r.mesh().volume(), 1.0);
  csgeval::Options strict;
  strict.strict = true;
  EXPECT_THROW(csgeval::evaluate_csg(text, strict), csgeval::Error);
}

TEST(Api, SnappingCanBeTurnedOff) {
  // 1e-9 apart: OpenSCAD's grid closes the gap (one solid), exact coordinates keep two.
  const std::string text = "union() { cube(size = 1); multmatrix([[1, 0, 0, 1.000000001], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = 1); }";
  csgeval::Options exact;
  exact.snap_to_grid = false;
  const csgeval::Result snapped = csgeval::evaluate_csg(text), unsnapped = csgeval::evaluate_csg(text, exact);
  double snapped_x = 0, unsnapped_x = 0;
  for (const auto& v : snapped.mesh().vertices) snapped_x = std::max(snapped_x, v[0]);
  for (const auto& v : unsnapped.mesh().vertices) unsnapped_x = std::max(unsnapped_x, v[0]);
  EXPECT_EQ(snapped_x, 2.0);
  EXPECT_EQ(unsnapped_x, 2.000000001);
  EXPECT_LT(snapped.mesh().vertices.size(), 16u);    // one 2x1x1 box
  EXPECT_EQ(unsnapped.mesh().vertices.size(), 16u);  // two boxes
}

TEST(Api, ProvenanceGivesEachTriangleItsNodeAndColor) {
  csgeval::Options o;
  o.provenance = true;
  const csgeval::Result r = csgeval::evaluate_csg(
      "union() {\ncolor([1, 0, 0, 1]) cube(size = 1);\nmultmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere(r = 1);\n}", o);
  ASSERT_EQ(r.sources().size(), r.mesh().triangles.size());
  size_t red = 0, spheres = 0;
  for (const csgeval::Source& s : r.sources()) {
    if (s.node == "cube") {
      EXPECT_EQ(s.line, 2u);
      ASSERT_TRUE(s.color.has_value());
      EXPECT_EQ((*s.color)[0], 1.0f);
      ++red;
    }
    spheres += s.node == "sphere";
  }
  EXPECT_EQ(red, 12u);
  EXPECT_EQ(spheres + red, r.sources().size());
}

TEST(Api, WritesEveryFormatOfItsDimension) {
  Scratch tmp;
  const csgeval::Result r = csgeval::evaluate_csg("cube(size = 2);");
  for (const char* ext : {"stl", "off", "obj", "amf", "3mf"}) {
    const fs::path file = tmp.path / (std::string("cube.") + ext);
    r.write(file);
    EXPECT_GT(fs::file_size(file), 100u) << ext;
  }
  EXPECT_EQ(r.encode("binstl").size(), 84u + 50u * 12u);  // header, count, 12 triangles
  EXPECT_EQ(r.encode("off").rfind("OFF", 0), 0u);
  EXPECT_THROW(r.encode("svg"), csgeval::Error);  // a 3D result is no 2D file
  EXPECT_THROW(r.write(tmp.path / "cube.xyz"), csgeval::Error);
  EXPECT_FALSE(fs::exists(tmp.path / "cube.xyz"));
  const csgeval::Result flat = csgeval::evaluate_csg("square(size = 2);");
  EXPECT_NE(flat.encode("svg").find("<svg"), std::string::npos);
  EXPECT_NE(flat.encode("dxf").find("LINE"), std::string::npos);
}

TEST(Api, EvaluatesAFileRelativeToItsFolder) {
  Scratch tmp;
  std::ofstream(tmp.path / "part.csg") << "difference() { cube(size = 3); cube(size = 1); }";
  const csgeval::Result r = csgeval::evaluate_file(tmp.path / "part.csg");
  EXPECT_DOUBLE_EQ(r.mesh().volume(), 26.0);
  try {
    csgeval::evaluate_file(tmp.path / "absent.csg");
    FAIL() << "no error";
  } catch (const csgeval::Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.csg"), std::string::npos) << e.what();
  }
}

// The messages of a .scad: ECHO as kEcho, a warning at the line it names.
void expect_scad_messages(const csgeval::Result& r) {
  bool echoed = false, warned = false;
  for (const csgeval::Warning& w : r.warnings()) {
    echoed |= w.kind == csgeval::Warning::Kind::kEcho && w.message.find("made") != std::string::npos;
    warned |= w.kind == csgeval::Warning::Kind::kWarning && w.line == 3 && w.message.find("'nothing'") != std::string::npos;
  }
  EXPECT_TRUE(echoed);
  EXPECT_TRUE(warned);
}

const char kScad[] = "size = 1;\ncube(size);\necho(\"made\", nothing);";

TEST(Api, EvaluatesScadNativelyWithDefines) {
  csgeval::Options o;
  o.defines = {{"size", "3"}};
  o.name = "model.scad";
  const csgeval::Result r = csgeval::evaluate_scad(kScad, o);
  EXPECT_DOUBLE_EQ(r.mesh().volume(), 27.0);
  expect_scad_messages(r);
  try {
    csgeval::evaluate_scad("cube(2);\ncube(;\ncube(1);", o);
    FAIL() << "no error";
  } catch (const csgeval::Error& e) {
    EXPECT_EQ(e.file(), "model.scad");
    EXPECT_EQ(e.line(), 2u);
  }
  o.strict = true;  // the unknown variable's warning stops it
  EXPECT_THROW(csgeval::evaluate_scad(kScad, o), csgeval::Error);
}

TEST(Api, ScadFindsItsFilesBesideIt) {
  Scratch tmp;
  std::ofstream(tmp.path / "part.scad") << "module part() { cube(2); }";
  std::ofstream(tmp.path / "model.scad") << "use <part.scad>\npart();";
  EXPECT_DOUBLE_EQ(csgeval::evaluate_file(tmp.path / "model.scad").mesh().volume(), 8.0);
  csgeval::Options o;
  o.folder = tmp.path;
  EXPECT_DOUBLE_EQ(csgeval::evaluate_scad("use <part.scad>\npart();", o).mesh().volume(), 8.0);
}

TEST(Api, EvaluatesScadThroughOpenscadWithDefines) {
  if (system("command -v openscad > /dev/null 2>&1") != 0) GTEST_SKIP() << "openscad is not on PATH";
  csgeval::Options o;
  o.frontend = csgeval::Options::Frontend::kOpenscad;
  o.defines = {{"size", "3"}};
  const csgeval::Result r = csgeval::evaluate_scad(kScad, o);
  EXPECT_DOUBLE_EQ(r.mesh().volume(), 27.0);
  expect_scad_messages(r);
  EXPECT_THROW(csgeval::evaluate_scad("cube(", o), csgeval::Error);
}

TEST(Api, VariadicBooleanOfThreeMeshes) {
  // Boxes of side 2 at x in [0,2], [1,3], [2,4]: along x they cover [0,1] once, [1,3] twice and
  // [3,4] once; a unit of x is 4 of volume.
  const std::vector<csgeval::Mesh> boxes = {box(0, 0, 0, 2), box(1, 0, 0, 2), box(2, 0, 0, 2)};
  using F = csgeval::WindingFunction;
  EXPECT_DOUBLE_EQ(csgeval::boolean(boxes, F::union_of()).volume(), 16.0);
  EXPECT_DOUBLE_EQ(csgeval::boolean(boxes, F::at_least(2)).volume(), 8.0);
  EXPECT_TRUE(csgeval::boolean(boxes, F::intersection_of()).empty());  // they meet only at x = 2
  EXPECT_DOUBLE_EQ(csgeval::boolean(boxes, F::difference_of()).volume(), 4.0);
  // A user predicate: inside an odd number of operands (x in [0,1] and [3,4]).
  const F odd = F::predicate([](std::span<const int32_t> w) {
    int n = 0;
    for (int32_t v : w) n += v != 0;
    return n % 2 == 1;
  });
  const csgeval::Mesh x = csgeval::boolean(boxes, odd, 2);
  EXPECT_DOUBLE_EQ(x.volume(), 8.0);
  EXPECT_DOUBLE_EQ(x.area(), 2 * 16.0);  // two separate 1x2x2 slabs
}

TEST(Api, BooleanNamesTheOperandsThatAreNotClosed) {
  csgeval::Mesh open = box(0, 0, 0, 1);
  open.triangles.pop_back();
  const std::vector<csgeval::Mesh> operands = {box(5, 0, 0, 1), open};
  try {
    csgeval::boolean(operands, csgeval::WindingFunction::union_of());
    FAIL() << "no error";
  } catch (const csgeval::Error& e) {
    EXPECT_NE(std::string(e.what()).find("operand(s) 1 not closed"), std::string::npos) << e.what();
  }
  csgeval::Mesh bad = box(0, 0, 0, 1);
  bad.triangles[0][0] = 99;
  const std::vector<csgeval::Mesh> out_of_range = {bad};
  EXPECT_THROW(csgeval::boolean(out_of_range, csgeval::WindingFunction::union_of()), csgeval::Error);
}

}  // namespace

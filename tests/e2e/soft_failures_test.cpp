// OpenSCAD 2021.01's soft failures, class by class, against `openscad` itself reading the same
// .csg: where it warns (or prints an ERROR) and goes on, csgeval prints the same message, treats
// the node as OpenSCAD does (empty or defaulted), renders the rest and exits 0; where it is
// silent, csgeval is silent. Each model is one node beside a unit cube at x = 10 (the rest).
// --strict (and --hardwarnings) turn the same cases into errors.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "engine/io/read_mesh.hpp"
#include "tests/e2e/support.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::e2e {
namespace {

const std::string kCli = CSGEVAL_CLI_PATH;

std::string model(const std::string& node) {
  return "group() {\n\t" + node +
         "\n\tmultmatrix(m = [[1, 0, 0, 10], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [1, 1, 1], "
         "center = false);\n}\n";
}

// The WARNING/ERROR/DEPRECATED lines without their positions: OpenSCAD's " in file F, line N"
// and csgeval's "F:L:C: ".
std::vector<std::string> messages(const std::string& text) {
  static const std::regex openscad_position(" in file [^,]*, line [0-9]+$"), csgeval_position("^(\\w+: )[^:]*:[0-9]+:[0-9]+: ");
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("WARNING: ") && !line.starts_with("ERROR: ") && !line.starts_with("DEPRECATED: ")) continue;
    line = std::regex_replace(line, openscad_position, "");
    out.push_back(std::regex_replace(line, csgeval_position, "$1"));
  }
  return out;
}

struct Case {
  std::string node;
  std::vector<std::string> expected;  // the messages, also checked against openscad's when present
  bool strict_error = false;          // --strict stops there
};

class SoftFailures : public ::testing::TestWithParam<Case> {
 protected:
  TempDir dir_;
};

TEST_P(SoftFailures, AsOpenscad) {
  const Case& c = GetParam();
  dir_.file("m.csg", model(c.node));
  const Outcome r = run_command("'" + kCli + "' m.csg -o out.stl", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> expected = c.expected;
  for (std::string& e : expected) e = std::regex_replace(e, std::regex("DIR"), dir_.path().string());
  EXPECT_EQ(messages(r.err), expected) << r.err;
  // --strict stops at the first soft failure (the cases with a message).
  const Outcome strict = run_command("'" + kCli + "' --strict m.csg -o strict.stl", dir_.path());
  EXPECT_EQ(strict.exit_code, c.strict_error ? 1 : 0) << strict.err;
  if (!have_openscad()) GTEST_SKIP() << "openscad is not on PATH";
  const Outcome ref = run_command("openscad m.csg -o ref.stl", dir_.path());
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  EXPECT_EQ(messages(r.err), messages(ref.err)) << ref.err;
  const auto cmp = tools::compare_meshes(io::read_mesh(dir_.path() / "out.stl"), io::read_mesh(dir_.path() / "ref.stl"));
  EXPECT_TRUE(cmp.match());
}

const std::string kTetraPoints = "[[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]";

INSTANTIATE_TEST_SUITE_P(
    EveryClass, SoftFailures,
    ::testing::Values(
        // Infinite and NaN numbers: in a .csg they are unknown variables, undef, the default.
        Case{"sphere(r = inf);", {"WARNING: Ignoring unknown variable 'inf'"}},
        Case{"cylinder(h = 1, r1 = nan, r2 = 1);", {"WARNING: Ignoring unknown variable 'nan'"}},
        Case{"multmatrix(m = [[1, 0, 0, -inf], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube();",
             {"WARNING: Ignoring unknown variable 'inf'", "WARNING: undefined operation (-undefined)"}},
        Case{"sphere(r = 1, $fn = nan);", {"WARNING: Ignoring unknown variable 'nan'"}},
        // Undefined and wrongly typed: the default, silently.
        Case{"sphere(r = undef);", {}}, Case{"cylinder(h = \"a\", r1 = 1, r2 = 1);", {}},
        Case{"multmatrix(m = 5) cube();", {}}, Case{"linear_extrude(height = 2, center = \"yes\") square();", {}},
        Case{"linear_extrude(height = 2, twist = \"a\", slices = undef) square();", {}},
        Case{"cube(size = \"a\");",
             {"WARNING: Unable to convert cube(size=\"a\", ...) parameter to a number or a vec3 of numbers"}},
        // Negative, zero, empty: empty nodes, silently (range warnings are --check-parameter-ranges').
        Case{"sphere(r = -1);", {}}, Case{"cube(size = -1);", {}}, Case{"cylinder(h = 1, r1 = 0, r2 = 0);", {}},
        Case{"linear_extrude(height = -1) square();", {}},
        Case{"cube(size = []);", {"WARNING: Unable to convert cube(size=[], ...) parameter to a number or a vec3 of numbers"}},
        // polyhedron() and polygon() whose lists are not lists, or whose points are not vectors.
        Case{"polyhedron(points = 5, faces = [[0, 1, 2]]);",
             {"WARNING: Point index 0 is out of bounds (from faces[0][0])",
              "WARNING: Point index 1 is out of bounds (from faces[0][1])",
              "WARNING: Point index 2 is out of bounds (from faces[0][2])"}},
        Case{"polyhedron(points = [[0, 0, 0], 1, [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2, 3]]);",
             {"ERROR: Unable to convert points[1] = 1 to a vec3 of numbers"}, true},
        Case{("polyhedron(points = " + kTetraPoints + ", faces = 7);"), {}},
        Case{("polyhedron(points = " + kTetraPoints + ", faces = [[0, 2, 1], 5, [0, 1, 3], [0, 3, 2], [1, 2, 3]]);"), {}},
        Case{"linear_extrude(height = 1) polygon(points = [[0, 0], [1, 0], 7]);",
             {"ERROR: Unable to convert points[2] = 7 to a vec2 of numbers"}, true},
        // Missing files and formats.
        Case{"import(file = \"nofile.stl\");", {"WARNING: Can't open import file 'DIR/nofile.stl', import() at line 2"}, true},
        Case{"import(file = \"x.xyz\");",
             {"ERROR: Unsupported file format while trying to import file '\"x.xyz\"', import() at line 2"}, true},
        Case{"linear_extrude(height = 1) import(file = \"nofile.dxf\");", {"WARNING: Can't open DXF file 'DIR/nofile.dxf'."}, true},
        Case{"surface();", {"WARNING: The file '' couldn't be opened."}, true},
        Case{"surface(file = \"nofile.dat\");", {"WARNING: The file 'DIR/nofile.dat' couldn't be opened."}, true},
        Case{"linear_extrude(height = 2, file = \"nofile.dxf\");",
             {"DEPRECATED: Support for reading files in linear_extrude will be removed in future releases. Use a child "
              "import() instead.",
              "WARNING: Can't open DXF file 'DIR/nofile.dxf'."}, true},
        Case{"rotate_extrude(file = \"nofile.dxf\");",
             {"DEPRECATED: Support for reading files in rotate_extrude will be removed in future releases. Use a child "
              "import() instead.",
              "WARNING: Can't open DXF file 'DIR/nofile.dxf'."}, true},
        Case{"rotate_extrude() square(size = [4, 1], center = true);",
             {"ERROR: all points for rotate_extrude() must have the same X coordinate sign (range is -2.00 -> 2.00)"}, true}));

TEST(RangeChecks, OnlyWithCheckParameterRanges) {
  TempDir dir;
  dir.file("m.csg", model("sphere(r = -1);"));
  const Outcome r = run_command("'" + kCli + "' --check-parameter-ranges=true m.csg -o out.stl", dir.path());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(messages(r.err), std::vector<std::string>{"WARNING: sphere(r=-1)"}) << r.err;
  if (!have_openscad()) GTEST_SKIP() << "openscad is not on PATH";
  const Outcome ref = run_command("openscad --check-parameter-ranges=true m.csg -o ref.stl", dir.path());
  EXPECT_EQ(messages(r.err), messages(ref.err)) << ref.err;
}

}  // namespace
}  // namespace csgeval::e2e

// The CLI's front end options: --frontend (native, the default, or openscad), --export-csg,
// --csg-digits, and for the native front end -D, --hardwarnings and -d; its messages on stderr;
// errors with file:line:col; the example017 rendered as openscad renders it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/io/read_mesh.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "tests/scad/scad_support.hpp"

namespace csgeval::scad::testing {
namespace {

namespace fs = std::filesystem;

struct Cli {
  int status;
  std::string out, err;
};

class CliFrontend : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "csgeval-cli-frontend-XXXXXX").string();
    folder_ = mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(folder_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(folder_ / name) << text; }

  // `environment`: assignments for the command ("PATH=/nonexistent ").
  Cli run(const std::string& arguments, const std::string& environment = "") {
    const std::string command = "cd '" + folder_.string() + "' && " + environment + CSGEVAL_CLI_PATH + " " + arguments +
                                " > out.txt 2> err.txt";
    const int raw = std::system(command.c_str());
    return {WEXITSTATUS(raw), read_text(folder_ / "out.txt"), read_text(folder_ / "err.txt")};
  }

  fs::path folder_;
};

TEST_F(CliFrontend, ExportsCsgAsOpenscadWritesIt) {
  write("m.scad", "echo(\"hi\"); rotate(120) cube(1/3);");
  const Cli r = run("--frontend=native --export-csg - --csg-digits 6 m.scad");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "multmatrix([[-0.5, -0.866025, 0, 0], [0.866025, -0.5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
            "\tcube(size = [0.333333, 0.333333, 0.333333], center = false);\n}\n\n");
  EXPECT_EQ(r.err, "ECHO: \"hi\"\n");
}

TEST_F(CliFrontend, ExportsCsgAtFullPrecision) {
  write("m.scad", "translate([1/3, 0, 0]) cube(1);");
  const Cli r = run("--frontend=native --export-csg m.csg m.scad");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_text(folder_ / "m.csg").find("0.3333333333333333"), std::string::npos);
}

// -o X.csg: written by csgeval itself from the native front end (no openscad needed), byte for
// byte as openscad writes it, $preview true as in OpenSCAD's .csg export.
TEST_F(CliFrontend, WritesCsgOutputsAsOpenscad) {
  write("m.scad", "echo($preview); rotate(120) cube(1/3);");
  const Cli r = run("-o m.csg m.scad", "PATH=/nonexistent ");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "ECHO: true\n");
  EXPECT_EQ(read_text(folder_ / "m.csg"),
            "multmatrix([[-0.5, -0.866025, 0, 0], [0.866025, -0.5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
            "\tcube(size = [0.333333, 0.333333, 0.333333], center = false);\n}\n\n");
  if (std::system("command -v openscad > /dev/null") != 0) GTEST_SKIP() << "openscad is not on PATH";
  const std::string ref = (folder_ / "ref.csg").string();
  ASSERT_EQ(std::system(("cd '" + folder_.string() + "' && openscad -q -o '" + ref + "' m.scad").c_str()), 0);
  EXPECT_EQ(read_text(folder_ / "m.csg"), read_text(ref));
}

TEST_F(CliFrontend, RendersAScadFile) {
  write("m.scad", "$fn = 8; difference() { cube(2, center = true); sphere(1.2); }");
  const Cli r = run("--frontend=native m.scad -o m.off -q");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(folder_ / "m.off").rfind("OFF", 0), 0u);
}

TEST_F(CliFrontend, DefinesAndHardWarnings) {
  write("m.scad", "size = 1; echo(size); cube(size);");
  Cli r = run("--frontend=native -D size=4 -D 'extra=[1, 2]' --export-csg - m.scad");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "ECHO: 4\n");
  EXPECT_NE(r.out.find("cube(size = [4, 4, 4]"), std::string::npos);
  write("w.scad", "x = nope; cube(1);");
  r = run("--frontend=native --hardwarnings --export-csg - --csg-digits 6 w.scad");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "\n");  // the evaluation stopped: an empty tree, as OpenSCAD writes it
  EXPECT_EQ(r.err, "WARNING: Ignoring unknown variable 'nope' in file w.scad, line 1\n");
}

TEST_F(CliFrontend, SyntaxErrorsNameTheirPlace) {
  write("bad.scad", "a = 1;\nb = [1 2];\n");
  const Cli r = run("--frontend=native bad.scad -o x.stl");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("ERROR: Parser error: syntax error in file bad.scad, line 2\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("csgeval: bad.scad:2:8: Parser error: syntax error\n"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder_ / "x.stl"));
}

TEST_F(CliFrontend, BadUsage) {
  write("m.scad", "cube(1);");
  EXPECT_EQ(run("--frontend=nope m.scad -o x.stl").status, 2);
  EXPECT_EQ(run("--csg-digits 3 --frontend=native m.scad -o x.stl").status, 2);
  EXPECT_EQ(run("--export-csg - m.scad --export-format off -o -").status, 2);  // two outputs to stdout
  EXPECT_EQ(run("--export-csg '' m.scad").status, 2);
}

// The example: OpenSCAD's bundled example017 (the tripod, its 120° and 240° legs in the
// disc's slots). openscad renders it with Euler characteristic -14 and area 70066.19; through
// openscad's 6-digit .csg the legs miss the slots' faces by ~1e-7 (-18, 70114.15). The default
// front end keeps every number, as openscad's own render does.
TEST_F(CliFrontend, TheDefaultFrontEndRendersExample017AsOpenscad) {
  const fs::path example = "/usr/share/openscad/examples/Old/example017.scad";
  if (!fs::exists(example)) GTEST_SKIP() << example << " is missing (Debian's openscad package)";
  Cli r = run("-q '" + example.string() + "' -o native.off");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriangleMesh native = io::read_mesh(folder_ / "native.off");
  EXPECT_EQ(euler_characteristic(native), -14);
  EXPECT_NEAR(surface_area(native), 70066.19, 0.01);
  if (std::system("command -v openscad > /dev/null") != 0) GTEST_SKIP() << "openscad is not on PATH";
  r = run("-q --frontend=openscad '" + example.string() + "' -o converted.off");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriangleMesh converted = io::read_mesh(folder_ / "converted.off");
  EXPECT_EQ(euler_characteristic(converted), -18);
  EXPECT_NEAR(surface_area(converted), 70114.15, 0.01);
}

// -d: the files the model read, as OpenSCAD's handle_dep records them: the model as named, its
// included files (also those an included file includes), used libraries, imports and surfaces.
TEST_F(CliFrontend, DependenciesNameEveryFileTheModelRead) {
  fs::create_directory(folder_ / "lib");
  write("lib/outer.scad", "include <inner.scad>\nmodule outer() { inner(); }\n");
  write("lib/inner.scad", "module inner() { cube(1); }\n");
  write("lib/used.scad", "function f() = 2;\n");
  write("h.dat", "1 2\n3 4\n");
  write("m.scad", "include <lib/outer.scad>\nuse <lib/used.scad>\nouter();\nsurface(\"h.dat\");\n");
  const Cli r = run("m.scad -o m.stl -d m.deps");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string folder = fs::canonical(folder_).string();
  EXPECT_EQ(read_text(folder_ / "m.deps"), "m.stl: \\\n\tm.scad \\\n\t" + folder + "/lib/outer.scad \\\n\t" + folder +
                                               "/lib/inner.scad \\\n\t" + folder + "/lib/used.scad \\\n\t" + folder +
                                               "/h.dat\n");
}

}  // namespace
}  // namespace csgeval::scad::testing

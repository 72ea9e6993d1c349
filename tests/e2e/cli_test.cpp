// The csgeval executable end to end: formats, options, warnings, and bad input (a clear message,
// exit status 1, no output file left behind).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "engine/io/read_mesh.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "tests/e2e/support.hpp"

namespace csgeval::e2e {
namespace {

const std::string kCli = CSGEVAL_CLI_PATH;

// Two overlapping cubes: volume 1.5.
const std::string kTwoCubes =
    "union() {\n\tcube(size = [1, 1, 1]);\n\tmultmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) "
    "cube(size = [1, 1, 1]);\n}\n";

class CsgevalCli : public ::testing::Test {
 protected:
  Outcome run(const std::string& args) { return run_command("'" + kCli + "' " + args, dir_.path()); }
  fs::path file(const std::string& name, const std::string& text) { return dir_.file(name, text); }
  fs::path path(const std::string& name) const { return dir_.path() / name; }
  // `args` fails with status 1, the message on stderr, and leaves only `keep` in the folder.
  void expect_failure(const std::string& args, const std::string& message, std::vector<std::string> keep) {
    SCOPED_TRACE(args);
    const Outcome r = run(args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_TRUE(r.err.starts_with("csgeval: ") || r.err.starts_with("WARNING")) << r.err;
    std::sort(keep.begin(), keep.end());
    EXPECT_EQ(files_in(dir_.path()), keep);
  }
  TempDir dir_;
};

TEST_F(CsgevalCli, FormatsByExtension) {
  file("m.csg", kTwoCubes);
  for (const std::string ext : {"stl", "off", "obj", "amf", "3mf"}) {
    const Outcome r = run("m.csg -o out." + ext);
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(signed_volume(io::read_mesh(path("out." + ext))), 1.5) << ext;
  }
  EXPECT_TRUE(slurp(path("out.stl")).starts_with("solid OpenSCAD_Model\n"));  // ASCII, as OpenSCAD's .stl
  ASSERT_EQ(run("m.csg --binary -o bin.stl").exit_code, 0);
  const std::string bin = slurp(path("bin.stl"));
  EXPECT_FALSE(bin.starts_with("solid"));
  EXPECT_EQ(bin.size(), 84 + 50 * io::read_mesh(path("bin.stl")).triangles.size());
  // --export-format overrides the extension; -o - writes to stdout.
  ASSERT_EQ(run("m.csg --export-format off -o out.txt").exit_code, 0);
  EXPECT_TRUE(slurp(path("out.txt")).starts_with("OFF "));
  const Outcome piped = run("m.csg --export-format binstl -o -");
  ASSERT_EQ(piped.exit_code, 0);
  EXPECT_EQ(piped.out, bin);
}

TEST_F(CsgevalCli, Colors) {
  file("c.csg", "union() { color([1, 0, 0, 1]) cube(size = [1, 1, 1]); color([0, 0, 1, 0.5]) "
                "multmatrix([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(size = [1, 1, 1]); }\n");
  ASSERT_EQ(run("c.csg --colors -o c.off").exit_code, 0);
  const std::string off = slurp(path("c.off"));
  EXPECT_NE(off.find(" 1 0 0 1\n"), std::string::npos);
  EXPECT_NE(off.find(" 0 0 1 0.5\n"), std::string::npos);
  EXPECT_EQ(run("c.csg --colors -o c.stl").exit_code, 2);  // STL has no colors
}

TEST_F(CsgevalCli, TwoDimensionalResults) {
  file("flat.csg", "difference() { square(size = [2, 2]); square(size = [1, 1]); }\n");
  ASSERT_EQ(run("flat.csg -o flat.svg").exit_code, 0);
  EXPECT_NE(slurp(path("flat.svg")).find("<path d=\""), std::string::npos);
  ASSERT_EQ(run("flat.csg -o flat.dxf").exit_code, 0);
  EXPECT_NE(slurp(path("flat.dxf")).find("ENTITIES"), std::string::npos);
  // OpenSCAD's "Current top level object is not a 3D object." / "... not a 2D object."
  file("solid.csg", kTwoCubes);
  expect_failure("flat.csg -o flat.stl", "not a 3D object", {"flat.csg", "flat.dxf", "flat.svg", "solid.csg"});
  expect_failure("solid.csg -o solid.svg", "not a 2D object", {"flat.csg", "flat.dxf", "flat.svg", "solid.csg"});
}

TEST_F(CsgevalCli, StatsAreJson) {
  file("m.csg", kTwoCubes);
  const Outcome r = run("m.csg --stats --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"seconds\": {\"parse\": ", "\"arrangement\": ", "\"round\": ", "\"leaves\": 2",
                          "\"input_triangles\": 24", "\"volume\": 1.5", "\"area\": 8", "\"triangles\": "})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  EXPECT_TRUE(r.out.starts_with("{") && r.out.ends_with("}\n"));
  // The peak resident set: at least the megabyte any process linked with the engine holds.
  const size_t peak = r.out.find("\"peak_memory_bytes\": ");
  ASSERT_NE(peak, std::string::npos) << r.out;
  EXPECT_GT(std::stoll(r.out.substr(peak + 21)), int64_t(1) << 20);
  // With -o - the statistics go to stderr.
  const Outcome piped = run("m.csg --stats --export-format off -o -");
  EXPECT_TRUE(piped.out.starts_with("OFF "));
  EXPECT_NE(piped.err.find("\"volume\": 1.5"), std::string::npos);
  EXPECT_EQ(run("m.csg --threads 0 -o x.stl").exit_code, 2);
}

TEST_F(CsgevalCli, SnappingIsTheDefault) {
  // A 3e-7 shift is below OpenSCAD's 2^-20 grid: snapped away by default, kept with --no-snap.
  file("m.csg",
       "union() { cube(size = [1, 1, 1]); multmatrix([[1, 0, 0, 3e-07], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) "
       "cube(size = [1, 1, 1]); }\n");
  ASSERT_EQ(run("m.csg -o snapped.off").exit_code, 0);
  EXPECT_EQ(signed_volume(io::read_mesh(path("snapped.off"))), 1);
  ASSERT_EQ(run("--no-snap m.csg -o exact.off").exit_code, 0);
  EXPECT_NEAR(signed_volume(io::read_mesh(path("exact.off"))), 1 + 3e-7, 1e-15);
}

TEST_F(CsgevalCli, WarningsLikeOpenSCADsAndQuiet) {
  file("mixed.csg", "union() {\n\tcube(size = [1, 1, 1]);\n\tsquare(size = [1, 1]);\n}\n");
  const Outcome r = run("mixed.csg -o out.off");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "WARNING: mixed.csg:3:2: Ignoring 2D child object for 3D operation\n");
  const Outcome quiet = run("-q mixed.csg -o out.off");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST_F(CsgevalCli, EmptyTopLevel) {
  file("empty.csg", "group() { %cube(); difference() { cube(); cube(size = 2, center = true); } }\n");
  expect_failure("empty.csg -o out.stl", "empty.csg: the top level object is empty", {"empty.csg"});
}

TEST_F(CsgevalCli, MissingInput) {
  expect_failure("missing.csg -o out.stl", "csgeval: missing.csg: cannot read the file: No such file or directory", {});
}

TEST_F(CsgevalCli, UnwritableOutput) {
  file("m.csg", kTwoCubes);
  expect_failure("m.csg -o no/such/dir/out.stl", "cannot write 'no/such/dir/out.stl'", {"m.csg"});
  fs::create_directory(path("locked"));
  fs::permissions(path("locked"), fs::perms::owner_read | fs::perms::owner_exec);
  // Root writes anywhere (CAP_DAC_OVERRIDE): as root (as CI runs), csgeval runs without the
  // capabilities that pass over permissions, so that the folder's mode decides as for a user.
  const std::string unprivileged = geteuid() == 0 ? "setpriv --bounding-set -dac_override,-dac_read_search " : "";
  const Outcome r = run_command(unprivileged + "'" + kCli + "' m.csg -o locked/out.stl", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "csgeval: cannot write 'locked/out.stl': Permission denied\n");
  EXPECT_TRUE(fs::is_empty(path("locked")));
  fs::permissions(path("locked"), fs::perms::owner_all);
  fs::create_directory(path("dir.stl"));
  expect_failure("m.csg -o dir.stl", "cannot write 'dir.stl': it is a directory", {"dir.stl", "locked", "m.csg"});
}

TEST_F(CsgevalCli, UnsupportedNode) {
  file("u.csg", "union() {\n\tcube();\n\troof(method = \"straight\") square();\n}\n");
  expect_failure("u.csg -o out.stl", "csgeval: u.csg:3:2: roof(): unsupported node", {"u.csg"});
  // A file that cannot be read is OpenSCAD's soft failure: a warning, and the rest is rendered.
  file("h.png", std::string("\x89PNG\r\n\x1a\n", 8));
  file("p.csg", "union() {\n\tcube();\n\tsurface(file = \"h.png\");\n}\n");
  const Outcome r = run("p.csg -o out.stl");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "WARNING: p.csg:3:10: Can't read PNG image '" + fs::absolute(path("h.png")).lexically_normal().string() + "'\n");
  expect_failure("--strict p.csg -o strict.stl", "p.csg:3:10: ", {"h.png", "out.stl", "p.csg", "u.csg"});
}

TEST_F(CsgevalCli, ScadInputIsNativeUnlessOpenscadIsAsked) {
  file("m.scad", "cube(1); translate([0.5, 0, 0]) cube(1);\n");
  // The native front end needs no openscad.
  const Outcome native = run_command("PATH=/nonexistent '" + kCli + "' m.scad -o out.off", dir_.path());
  ASSERT_EQ(native.exit_code, 0) << native.err;
  EXPECT_EQ(signed_volume(io::read_mesh(path("out.off"))), 1.5);
  file("bad.scad", "cube(;\n");
  const Outcome syntax = run("bad.scad -o bad.off");
  EXPECT_EQ(syntax.exit_code, 1);
  EXPECT_NE(syntax.err.find("csgeval: bad.scad:1:6: Parser error: syntax error"), std::string::npos) << syntax.err;
  EXPECT_FALSE(fs::exists(path("bad.off")));
  // --frontend=openscad without openscad on PATH: a clear error, and nothing written.
  const Outcome r = run_command("PATH=/nonexistent '" + kCli + "' --frontend=openscad m.scad -o out.stl", dir_.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("m.scad: reading a .scad file needs OpenSCAD 2021.01 ('openscad' on PATH, --openscad PATH or OPENSCAD=PATH)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("out.stl")));
  if (!have_openscad()) GTEST_SKIP() << "openscad is not on PATH";
  const Outcome ok = run("--frontend=openscad m.scad -o out2.off");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(signed_volume(io::read_mesh(path("out2.off"))), 1.5);
  // OpenSCAD's own errors come through.
  const Outcome bad = run("--frontend=openscad bad.scad -o bad.off");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("openscad could not convert it to .csg"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("bad.off")));
}

// A model that takes a few seconds: many finely tessellated overlapping spheres.
// Ten overlapping spheres of 360 fragments: several seconds on one thread (the progress line
// shows only after a second, so this must stay slow however fast the engine gets).
std::string slow_model() {
  std::string s = "union() {\n";
  for (int i = 0; i < 10; ++i)
    s += "\tmultmatrix([[1, 0, 0, " + std::to_string(0.3 * i) + "], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere($fn = 360, r = 1);\n";
  return s + "}\n";
}

TEST_F(CsgevalCli, AKilledRunLeavesNoOutput) {
  file("slow.csg", slow_model());
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(dir_.path().c_str()) != 0) _exit(99);
    execl(kCli.c_str(), kCli.c_str(), "-q", "slow.csg", "-o", "slow.stl", static_cast<char*>(nullptr));
    _exit(98);
  }
  // Wait until the temporary output file exists, then stop the run: csgeval names the file for
  // its signal handler before it creates it, so the kill can come at once.
  for (int i = 0; i < 3000 && files_in(dir_.path()).size() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(files_in(dir_.path()).size(), 2u);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was stopped";
  EXPECT_EQ(files_in(dir_.path()), std::vector<std::string>{"slow.csg"});
}

TEST_F(CsgevalCli, ProgressLineOnATerminal) {
  file("slow.csg", slow_model());
  // `script` gives csgeval a terminal; its stderr then shows the phase after a second.
  const Outcome r = run_command("script -qec \"'" + kCli + "' slow.csg -o slow.stl --threads 1\" /dev/null", dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\r\033[Kcsgeval: boolean of 10 operands"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with("\r\033[K")) << "the line is cleared at the end";
  EXPECT_TRUE(fs::exists(path("slow.stl")));
}

}  // namespace
}  // namespace csgeval::e2e

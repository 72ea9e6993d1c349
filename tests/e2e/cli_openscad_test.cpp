// OpenSCAD 2021.01's command line on csgeval: each flag of `openscad --help`, the messages of a
// .scad model as openscad prints them (from the native front end, the default, and passed through
// from openscad's conversion with --frontend=openscad), --hardwarnings, stdin, and the outputs
// handed to openscad. The runs of openscad itself are few and small.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "engine/io/read_mesh.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "tests/e2e/support.hpp"

namespace csgeval::e2e {
namespace {

const std::string kCli = CSGEVAL_CLI_PATH;
const std::string kCube = "cube(size = [2, 2, 2], center = false);\n";  // volume 8

class OpenscadCommandLine : public ::testing::Test {
 protected:
  Outcome run(const std::string& args) { return run_command("'" + kCli + "' " + args, dir_.path()); }
  Outcome openscad(const std::string& args) { return run_command("openscad " + args, dir_.path()); }
  fs::path file(const std::string& name, const std::string& text) { return dir_.file(name, text); }
  fs::path path(const std::string& name) const { return dir_.path() / name; }
  double volume(const std::string& name) const { return signed_volume(io::read_mesh(path(name))); }
  void need_openscad() const {
    if (!have_openscad()) GTEST_SKIP() << "openscad is not on PATH";
  }
  TempDir dir_;
};

// The lines of `text` that start with one of OpenSCAD's message groups.
std::vector<std::string> messages(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    for (const char* g : {"ECHO: ", "WARNING: ", "ERROR: ", "TRACE: ", "DEPRECATED: "})
      if (line.starts_with(g)) out.push_back(line);
  return out;
}

// The .scad front ends: csgeval's own (the default) and openscad's conversion.
const std::vector<std::string> kFrontends = {"", "--frontend=openscad "};

// The files a make dependency file lists after its target, sorted.
std::pair<std::string, std::set<std::string>> dependencies(const fs::path& deps) {
  std::istringstream in(slurp(deps));
  std::string target;
  in >> target;
  std::set<std::string> files;
  for (std::string w; in >> w;)
    if (w != "\\") files.insert(w);
  return {target, files};
}

TEST_F(OpenscadCommandLine, SeveralOutputsFromOneEvaluationInEveryOptionForm) {
  file("m.csg", kCube);
  const Outcome r = run("-o a.stl m.csg --o b.off --o=c.obj -od.amf -s e.stl -x f.3mf");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("DEPRECATED: The -s option is deprecated. Use -o instead."), std::string::npos) << r.err;
  for (const char* f : {"a.stl", "b.off", "c.obj", "d.amf", "f.3mf"}) EXPECT_EQ(volume(f), 8) << f;
  EXPECT_EQ(volume("e.stl"), 8);
  // --export-format names every output's format, whatever its extension.
  ASSERT_EQ(run("m.csg --export-format binstl -o g.bin").exit_code, 0);
  EXPECT_EQ(slurp(path("g.bin")).size(), 84u + 12 * 50);
  const Outcome out = run("m.csg --export-format=off -o -");
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_TRUE(out.out.starts_with("OFF")) << out.out;
  // Two outputs to stdout, an unknown format, a doubled -d are bad usage.
  EXPECT_EQ(run("m.csg -o - -o - --export-format off").exit_code, 2);
  EXPECT_EQ(run("m.csg --export-format foo -o x.stl").exit_code, 2);
  EXPECT_EQ(run("m.csg -o x.stl -d a.d -d b.d").exit_code, 2);
}

TEST_F(OpenscadCommandLine, AcceptedFlagsDoNotChangeTheResult) {
  file("m.csg", kCube);
  const Outcome r = run("--render -o a.stl --preview=throwntogether --enable=lazy-union --render=cgal "
                        "--check-parameters true --check-parameter-ranges=false m.csg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(volume("a.stl"), 8);
  // boost's implicit value: `--render m.csg` takes the file as the value, as openscad does.
  EXPECT_EQ(run("-o b.stl --render m.csg").exit_code, 2);
  EXPECT_EQ(run("--check-parameters maybe -o b.stl m.csg").exit_code, 2);
  // An unambiguous prefix of a long option, as boost's guessing allows.
  EXPECT_EQ(run("--hardwarn -o c.stl m.csg").exit_code, 0);
}

TEST_F(OpenscadCommandLine, VersionAndInfo) {
  for (const char* v : {"-v", "--version"}) {
    const Outcome r = run(v);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(r.out.starts_with("csgeval ")) << r.out;
  }
  const Outcome info = run("--info");
  EXPECT_EQ(info.exit_code, 0);
  EXPECT_NE(info.out.find("CGAL version: "), std::string::npos) << info.out;
}

TEST_F(OpenscadCommandLine, StdinAsCsgAndAsScad) {
  file("m.csg", kCube);
  const Outcome r = run_command("'" + kCli + "' - -o a.stl < m.csg", dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(volume("a.stl"), 8);
  // A .scad on stdin, named <stdin> in messages as openscad names it.
  file("m.scad", "s = 3; cube(s); echo(nope);\n");
  const Outcome scad = run_command("'" + kCli + "' - -o b.stl < m.scad", dir_.path());
  ASSERT_EQ(scad.exit_code, 0) << scad.err;
  EXPECT_EQ(volume("b.stl"), 27);
  EXPECT_NE(scad.err.find("WARNING: Ignoring unknown variable 'nope' in file <stdin>, line 1"), std::string::npos)
      << scad.err;
  need_openscad();
  const Outcome converted = run_command("'" + kCli + "' --frontend=openscad - -o c.stl < m.scad", dir_.path());
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  EXPECT_EQ(volume("c.stl"), 27);
  EXPECT_EQ(messages(converted.err), messages(scad.err));
}

TEST_F(OpenscadCommandLine, DefinesAndParameterSetsAsOpenscad) {
  file("m.scad", "w = 1; name = \"a\";\necho(name);\ncube([w, 1, 1]);\n");
  file("p.json", R"({"fileFormatVersion": "1", "parameterSets": {"wide": {"w": "5", "name": "b c"}}})");
  file("m.csg", kCube);
  for (const std::string& frontend : kFrontends) {
    if (!frontend.empty()) need_openscad();
    const Outcome d = run(frontend + "-D 'w=3' -D 'name=\"x y\"' -o a.stl m.scad");
    ASSERT_EQ(d.exit_code, 0) << frontend << d.err;
    EXPECT_EQ(volume("a.stl"), 3);
    EXPECT_NE(d.err.find("ECHO: \"x y\""), std::string::npos) << d.err;
    const Outcome p = run(frontend + "-p p.json -P wide -o b.stl m.scad");
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_EQ(volume("b.stl"), 5);
    EXPECT_NE(p.err.find("ECHO: \"b c\""), std::string::npos) << p.err;
    // A .csg with -D is evaluated as OpenSCAD's language too, so that -D's text is evaluated.
    ASSERT_EQ(run(frontend + "-D 'cube(5);' -o c.stl m.csg").exit_code, 0);
    EXPECT_EQ(volume("c.stl"), 125);
  }
}

TEST_F(OpenscadCommandLine, DependencyFilesNameTheOutputAndEveryFileRead) {
  file("part.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  file("m.csg", "union() {\n\t" + kCube + "\timport(file = \"part.off\");\n}\n");
  ASSERT_EQ(run("m.csg -o a.stl -d a.deps").exit_code, 0);
  const auto [target, files] = dependencies(path("a.deps"));
  EXPECT_EQ(target, "a.stl:");
  EXPECT_EQ(files, (std::set<std::string>{"m.csg", (fs::absolute(path("part.off"))).string()}));
  // -m: the make command is run for each missing file before the model is evaluated.
  file("n.csg", "import(file = \"made.off\");\n");
  ASSERT_EQ(run("n.csg -o b.stl -m 'cp part.off'").exit_code, 0);
  EXPECT_TRUE(fs::exists(path("made.off")));
  EXPECT_NEAR(volume("b.stl"), 1.0 / 6, 1e-12);
  // For a .scad, the same list as openscad's own -d: the model, its use<>/include<> files, imports.
  file("lib.scad", "module m() { cube(2); }\n");
  file("inc.scad", "q = 1;\n");
  file("s.scad", "use <lib.scad>\ninclude <inc.scad>\nm();\nimport(\"part.off\");\n");
  const auto absolute = [&](const char* f) { return fs::absolute(path(f)).string(); };
  const std::set<std::string> read = {"s.scad", absolute("lib.scad"), absolute("inc.scad"), absolute("part.off")};
  for (const std::string& frontend : kFrontends) {
    if (!frontend.empty()) need_openscad();
    ASSERT_EQ(run(frontend + "s.scad -o c.stl -o c.off -d c.deps").exit_code, 0);
    const auto mine = dependencies(path("c.deps"));
    EXPECT_EQ(mine.first, "c.off:");  // the last output, as openscad's once-per-output file leaves it
    EXPECT_EQ(mine.second, read) << frontend;
    // --export-csg alone: its file is the target.
    ASSERT_EQ(run(frontend + "s.scad --export-csg s.csg -d s.deps").exit_code, 0);
    EXPECT_EQ(dependencies(path("s.deps")), std::make_pair(std::string("s.csg:"), read));
  }
  // The native front end runs -m's make for a missing import as the model asks for it.
  file("t.scad", "include <inc.scad>\nimport(\"made2.off\");\n");
  ASSERT_EQ(run("t.scad -o d.stl -m 'cp part.off'").exit_code, 0);
  EXPECT_NEAR(volume("d.stl"), 1.0 / 6, 1e-12);
  need_openscad();
  ASSERT_EQ(openscad("s.scad -o c.off -d ref.deps").exit_code, 0);
  EXPECT_EQ(dependencies(path("ref.deps")).second, read);
}

TEST_F(OpenscadCommandLine, ScadMessagesComeAsOpenscadPrintsThem) {
  need_openscad();
  file("m.scad", "echo(\"hello\", 1 + 2);\ncube(q);\nassert(1 > 2, \"too small\");\nsphere(1);\n");
  // The failed assert() ends the evaluation: the top level is empty, for openscad as for csgeval.
  const Outcome ref = openscad("-o ref.stl m.scad");
  const Outcome qref = openscad("-q -o ref.stl m.scad");
  EXPECT_EQ(ref.exit_code, 1);
  for (const std::string& frontend : kFrontends) {
    const Outcome r = run(frontend + "-o a.stl m.scad");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_FALSE(fs::exists(path("a.stl")));
    EXPECT_NE(r.err.find("csgeval: m.scad: the top level object is empty"), std::string::npos) << r.err;
    EXPECT_EQ(messages(r.err), messages(ref.err)) << frontend;
    EXPECT_NE(r.err.find("ECHO: \"hello\", 3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("WARNING: Ignoring unknown variable 'q' in file m.scad, line 2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ERROR: Assertion '(1 > 2)' failed: \"too small\" in file m.scad, line 3"),
              std::string::npos)
        << r.err;
    // -q as OpenSCAD filters: errors only.
    const Outcome q = run(frontend + "-q -o b.stl m.scad");
    EXPECT_EQ(messages(q.err), messages(qref.err));
    EXPECT_EQ(messages(q.err).size(), 1u) << q.err;
  }
  // csgeval's own warnings about a .scad name its file and line; from openscad's conversion, they
  // say the position is in the converted .csg.
  file("w.scad", "cube(1);\nsquare(1);\n");
  const Outcome w = run("-o w.stl w.scad");
  EXPECT_NE(w.err.find("WARNING: w.scad:2:1: Ignoring 2D child object for 3D operation"), std::string::npos) << w.err;
  const Outcome c = run("--frontend=openscad -o w.stl w.scad");
  EXPECT_NE(c.err.find("WARNING: w.scad (converted .csg):2:1: Ignoring 2D child object for 3D operation"),
            std::string::npos)
      << c.err;
}

TEST_F(OpenscadCommandLine, CheckParametersFalseSilencesUserModulesUnknownArguments) {
  file("m.scad", "module m(a) { cube(a); }\nm(1, b = 2);\n");
  const std::string warning = "WARNING: variable b not specified as parameter in file m.scad, line 2\n";
  EXPECT_EQ(run("-o a.stl m.scad").err, warning);
  EXPECT_EQ(run("--check-parameters=false -o a.stl m.scad").err, "");
  need_openscad();
  EXPECT_EQ(messages(openscad("--check-parameters=false -o ref.stl m.scad").err), std::vector<std::string>{});
  EXPECT_EQ(messages(openscad("-o ref.stl m.scad").err), std::vector<std::string>{warning.substr(0, warning.size() - 1)});
}

TEST_F(OpenscadCommandLine, HardwarningsStopAtTheFirstWarningOfEitherStage) {
  file("mixed.csg", "union() {\n\tcube(size = [1, 1, 1]);\n\tsquare(size = [1, 1]);\n}\n");
  const Outcome r = run("--hardwarnings -o a.stl mixed.csg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("WARNING: mixed.csg:3:2: Ignoring 2D child object"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("a.stl")));
  EXPECT_EQ(run("-o a.stl mixed.csg").exit_code, 0);
  file("m.scad", "cube(q);\necho(\"after\");\n");
  for (const std::string& frontend : kFrontends) {
    if (!frontend.empty()) need_openscad();
    const Outcome s = run(frontend + "--hardwarnings -q -o b.stl m.scad");
    EXPECT_EQ(s.exit_code, 1);
    EXPECT_NE(s.err.find("--hardwarnings"), std::string::npos) << s.err;
    EXPECT_FALSE(fs::exists(path("b.stl")));
    const Outcome t = run(frontend + "--hardwarnings -o b.stl m.scad");
    EXPECT_EQ(t.exit_code, 1);
    EXPECT_NE(t.err.find("WARNING: Ignoring unknown variable 'q'"), std::string::npos) << t.err;
    EXPECT_EQ(t.err.find("ECHO"), std::string::npos) << t.err;  // the evaluation stopped there
  }
}

TEST_F(OpenscadCommandLine, QuietKeepsErrorsAndHardwarningsIgnoresThem) {
  // An ERROR after which OpenSCAD goes on (an unknown import format) and a WARNING (a 2D child).
  file("e.csg", "union() {\n\tcube(size = [1, 1, 1]);\n\timport(file = \"x.xyz\");\n}\n");
  const Outcome q = run("-q e.csg -o a.stl");
  EXPECT_EQ(q.exit_code, 0);
  EXPECT_EQ(q.err, "ERROR: e.csg:3:9: Unsupported file format while trying to import file '\"x.xyz\"', import() at line 3\n");
  // --hardwarnings stops at warnings, not at OpenSCAD's ERRORs that it goes on after.
  EXPECT_EQ(run("--hardwarnings e.csg -o b.stl").exit_code, 0);
  file("w.csg", "union() {\n\tcube(size = [1, 1, 1]);\n\timport(file = \"x.xyz\");\n\tsquare(size = [1, 1]);\n}\n");
  const Outcome w = run("-q --hardwarnings w.csg -o c.stl");
  EXPECT_EQ(w.exit_code, 1);
  EXPECT_NE(w.err.find("--hardwarnings"), std::string::npos) << w.err;
  EXPECT_FALSE(fs::exists(path("c.stl")));
}

TEST_F(OpenscadCommandLine, OutputsCsgevalDoesNotMakeAreHandedToOpenscad) {
  file("m.csg", kCube);
  // A stand-in openscad (--openscad, then $OPENSCAD) that records its arguments.
  file("fake.sh", "#!/bin/sh\necho \"$@\" >> \"$(dirname \"$0\")/calls\"\n");
  fs::permissions(path("fake.sh"), fs::perms::owner_all);
  const std::string fake = path("fake.sh").string();
  ASSERT_EQ(run("--openscad '" + fake + "' --imgsize 8,8 --camera=1,2,3,0,0,0,10 -o a.png -o a.stl m.csg").exit_code, 0);
  ASSERT_EQ(run_command("OPENSCAD='" + fake + "' '" + kCli + "' -q -o b.echo m.csg", dir_.path()).exit_code, 0);
  EXPECT_EQ(slurp(path("calls")), "--imgsize=8,8 --camera=1,2,3,0,0,0,10 -o a.png m.csg\n-q -o b.echo m.csg\n");
  EXPECT_EQ(volume("a.stl"), 8);
  const Outcome missing = run("--openscad /nonexistent/openscad -o c.png m.csg");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("c.png: csgeval hands this to openscad (OpenSCAD 2021.01), which was not found"),
            std::string::npos)
      << missing.err;
  need_openscad();
  const Outcome echo = run("-o d.echo -o d.stl m.csg");
  ASSERT_EQ(echo.exit_code, 0) << echo.err;
  EXPECT_TRUE(fs::exists(path("d.echo")));
  EXPECT_EQ(volume("d.stl"), 8);
}

}  // namespace
}  // namespace csgeval::e2e

// The csgeval executable: exit codes, messages, and no output file unless it succeeds.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "csgeval-cli-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path file(const std::string& name, const std::string& contents) {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  // Runs csgeval with `args` (shell words) in the temporary folder.
  Outcome run(const std::string& args) {
    std::string command = "cd '" + dir_.string() + "' && '" CSGEVAL_CLI_PATH "' " + args +
                          " >stdout.txt 2>stderr.txt";
    int status = std::system(command.c_str());
    Outcome r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout.txt"), slurp(dir_ / "stderr.txt")};
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
    return r;
  }

  // `input -o out.stl` fails with exit status 1 and "csgeval: <message>", and writes nothing.
  void expect_failure(const std::string& input, const std::string& message) {
    SCOPED_TRACE(input);
    Outcome r = run(input + " -o out.stl");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "csgeval: " + message + "\n");
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(dir_ / "out.stl"));
  }

  fs::path dir_;
};

TEST_F(Cli, Help) {
  Outcome r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("usage: csgeval"), std::string::npos);
  EXPECT_NE(r.out.find("--dump-ast"), std::string::npos);
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, Version) {
  Outcome r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.out.starts_with("csgeval ")) << r.out;
}

TEST_F(Cli, BadUsage) {
  file("m.csg", "cube();");
  for (std::string args : {"", "m.csg", "--frobnicate m.csg -o out.stl", "m.csg -o", "m.csg n.csg -o out.stl",
                           "m.csg -o - -o - --export-format off", "m.csg --output="}) {
    Outcome r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(r.err.starts_with("csgeval: ")) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--help"), std::string::npos) << args;
  }
  EXPECT_EQ(run("").err, "csgeval: no input file\nTry 'csgeval --help'.\n");
  EXPECT_EQ(run("--frobnicate m.csg").err, "csgeval: unknown option '--frobnicate'\nTry 'csgeval --help'.\n");
  EXPECT_FALSE(fs::exists(dir_ / "out.stl"));
}

TEST_F(Cli, ParseErrorExitsOneWithTheMessageAndWritesNothing) {
  file("bad.csg", "group() {\n\tcube(size = [1, 2);\n}\n");
  expect_failure("bad.csg", "bad.csg:2:19: expected ',' or ']' to close the vector opened at 2:14, found ')'");
}

TEST_F(Cli, BinaryInput) {
  file("bin.csg", std::string("\x7F" "ELF\x02\x01\x01\0\0\0", 10));
  expect_failure("bin.csg", "bin.csg:1:8: expected text, found a NUL byte (a binary file?)");
}

TEST_F(Cli, UnreadableInput) {
  expect_failure("missing.csg", "missing.csg: cannot read the file: No such file or directory");
}

TEST_F(Cli, EmptyTopLevel) {
  // An empty file is a valid, empty program (OpenSCAD: "Current top level object is empty.").
  file("empty.csg", "");
  expect_failure("empty.csg", "empty.csg: the top level object is empty");
  file("groups.csg", "group() { group(); %cube(); *sphere(); }\n");
  expect_failure("groups.csg", "groups.csg: the top level object is empty");
}

TEST_F(Cli, DumpAst) {
  file("m.csg", "group(){cube(size=[1,2,3]);}");
  Outcome r = run("--dump-ast m.csg");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "group() {\n\tcube(size = [1, 2, 3]);\n}\n");
  EXPECT_EQ(r.err, "");
}

}  // namespace

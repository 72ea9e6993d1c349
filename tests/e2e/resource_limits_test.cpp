// The memory budget end to end: a node whose mesh would not fit is refused before it is meshed,
// with its position, the arguments that make it big, its size and the budget (--max-memory);
// running out of memory anyway is a message naming the phase; nothing is written either way.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "tests/e2e/support.hpp"

namespace csgeval::e2e {
namespace {

const std::string kCli = CSGEVAL_CLI_PATH;

class ResourceLimits : public ::testing::Test {
 protected:
  // `csg` run with `options`: exit status 1, stderr exactly `message` (a prefix when it ends
  // with "..."), and nothing left in the folder but the inputs.
  void expect_refused(const std::string& csg, const std::string& options, const std::string& message) {
    SCOPED_TRACE(csg);
    dir_.file("m.csg", csg);
    std::vector<std::string> inputs = files_in(dir_.path());
    const Outcome r = run_command("'" + kCli + "' m.csg -o out.stl " + options, dir_.path());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    if (message.ends_with("..."))
      EXPECT_TRUE(r.err.starts_with(message.substr(0, message.size() - 3))) << r.err;
    else
      EXPECT_EQ(r.err, message + "\n");
    EXPECT_EQ(files_in(dir_.path()), inputs);
  }
  TempDir dir_;
};

TEST_F(ResourceLimits, HugeFragmentCounts) {
  // The model: 10^9 fragments x 5x10^8 rings. The default budget is the machine's memory.
  expect_refused("sphere(r = 10, $fn = 1000000000);\n", "",
                 "csgeval: m.csg:1:1: sphere($fn = 1e+09): would make 10^18 triangles (about 4.8x10^11 GiB), over "
                 "the memory budget (...");
  expect_refused("group() {\n\tcylinder(h = 1, r = 2, $fn = 2e9);\n}\n", "--max-memory 8G",
                 "csgeval: m.csg:2:2: cylinder($fn = 2e+09): would make 8.0x10^9 triangles (about 3815 GiB), over the "
                 "memory budget (8 GiB; --max-memory)");
  expect_refused("circle(r = 1, $fn = 1e10);\n", "--max-memory 8G",
                 "csgeval: m.csg:1:1: circle($fn = 1e+10): would make 10^10 vertices (about 596 GiB), over the memory "
                 "budget (8 GiB; --max-memory)");
  // Within the budget but beyond what a mesh can index.
  expect_refused("sphere($fn = 70000);\n", "--max-memory 100T",
                 "csgeval: m.csg:1:1: sphere($fn = 70000): would make 4.9x10^9 triangles (about 2337 GiB), more than a "
                 "mesh can hold (2^31)");
}

TEST_F(ResourceLimits, HugeSliceCounts) {
  expect_refused("linear_extrude(height = 10, slices = 100000000, twist = 360) square(1);\n", "--max-memory 8G",
                 "csgeval: m.csg:1:1: linear_extrude(height = 10, slices = 1e+08, twist = 360): would make 8.0x10^8 "
                 "triangles (about 381 GiB), over the memory budget (8 GiB; --max-memory)");
  // Slices from the twist and $fn: 10^6 turns at $fn = 1000.
  expect_refused("linear_extrude(height = 10, twist = 3.6e8, $fn = 1000) square(1);\n", "--max-memory 8G",
                 "csgeval: m.csg:1:1: linear_extrude(height = 10, twist = 3.6e+08, $fn = 1000): would make 8.0x10^9 "
                 "triangles (about 3815 GiB), over the memory budget (8 GiB; --max-memory)");
  expect_refused("rotate_extrude($fn = 1e9) multmatrix([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) square(1);\n", "--max-memory 8G",
                 "csgeval: m.csg:1:1: rotate_extrude($fn = 1e+09): would make 8.0x10^9 triangles (about 3815 GiB), "
                 "over the memory budget (8 GiB; --max-memory)");
}

// A binary STL of `n` (degenerate) triangles.
std::string binary_stl(uint32_t n) {
  std::string s(84 + 50 * size_t(n), '\0');
  std::memcpy(&s[80], &n, 4);
  return s;
}

TEST_F(ResourceLimits, HugeImports) {
  dir_.file("big.stl", binary_stl(200000));
  expect_refused("import(file = \"big.stl\");\n", "--max-memory 64M",
                 "csgeval: m.csg:1:1: import(file = \"big.stl\"): would make 200000 triangles (about 0.095 GiB), over "
                 "the memory budget (0.062 GiB; --max-memory)");
  // A PNG whose header declares 10^5 x 10^5 pixels (a small file can): refused before decoding.
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR", 8) + std::string("\0\x01\x86\xa0\0\x01\x86\xa0", 8) + std::string("\x08\0\0\0\0", 5);
  dir_.file("bomb.png", png);
  expect_refused("surface(file = \"bomb.png\");\n", "--max-memory 8G",
                 "csgeval: m.csg:1:1: surface(file = \"bomb.png\"): would make 4.0x10^10 triangles (about 19073 GiB), "
                 "over the memory budget (8 GiB; --max-memory)");
  // An OFF header that claims more vertices than its file can hold is a bad file (OpenSCAD's
  // soft failure), not an allocation of 2.4 TB.
  dir_.file("liar.off", "OFF\n100000000000 1 0\n0 0 0\n");
  expect_refused("import(file = \"liar.off\");\n", "--strict",
                 "csgeval: m.csg:1:8: bad OFF header: 100000000000 vertices cannot fit in 27 characters (importing '...");
}

TEST_F(ResourceLimits, HugeMinkowski) {
  // 500 fragments x 250 rings: 1.25x10^5 points each, 1.6x10^10 point sums.
  expect_refused("minkowski() {\n\tsphere($fn = 500);\n\tsphere($fn = 500);\n}\n", "--max-memory 8G",
                 "csgeval: m.csg:1:1: minkowski(): would make 1.6x10^10 point sums (about 3726 GiB), over the memory "
                 "budget (8 GiB; --max-memory)");
}

TEST_F(ResourceLimits, HugeHull) {
  // Each sphere fits (300 fragments x 150 rings: 9x10^4 triangles, 44 MB); the hull of their ten
  // triangle soups' 2.7x10^6 corners does not.
  std::string csg = "hull() {\n";
  for (int k = 0; k < 10; ++k)
    csg += "\tmultmatrix([[1, 0, 0, " + std::to_string(k) + "], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere($fn = 300);\n";
  expect_refused(csg + "}\n", "--max-memory 64M",
                 "csgeval: m.csg:1:1: hull(): would make 2.7x10^6 points (about 0.64 GiB), over the memory budget "
                 "(0.062 GiB; --max-memory)");
}

TEST_F(ResourceLimits, HugeBoolean) {
  // Each sphere fits (3.2x10^4 triangles, 16 MB); the arrangement of both does not.
  expect_refused("union() {\n\tsphere($fn = 160);\n\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere($fn = 160);\n}\n", "--max-memory 24M",
                 "csgeval: m.csg: the boolean of 2 operands (51192 triangles) would need about 0.024 GiB, over the "
                 "memory budget (0.023 GiB; --max-memory)");
}

TEST_F(ResourceLimits, WithinTheBudget) {
  dir_.file("m.csg", "sphere(r = 10, $fn = 100);\n");
  const Outcome r = run_command("'" + kCli + "' m.csg -o out.stl --max-memory 64M", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(dir_.path() / "out.stl"));
  for (const char* bad : {"0", "-1G", "8X", "G", "1.5.5G"}) {
    const Outcome b = run_command("'" + kCli + "' m.csg -o bad.stl --max-memory " + std::string(bad), dir_.path());
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_NE(b.err.find("--max-memory needs a size such as 8G, 512M or 1.5GiB, not '" + std::string(bad) + "'"),
              std::string::npos)
        << b.err;
  }
}

TEST_F(ResourceLimits, RunningOutOfMemoryNamesThePhase) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than ulimit -v leaves";
#else
  // A budget above what ulimit -v allows: the sphere passes the estimate and runs out for real.
  dir_.file("m.csg", "sphere(r = 10, $fn = 3000);\n");
  const Outcome r = run_command("ulimit -v 1000000 && '" + kCli + "' m.csg -o out.stl --max-memory 100G", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("ran out of memory"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("std::bad_alloc"), std::string::npos) << r.err;
  EXPECT_TRUE(r.err.starts_with("csgeval: m.csg:1:1: sphere(): ran out of memory while meshing it") ||
              r.err.starts_with("csgeval: m.csg: ran out of memory in the boolean of 1 operand"))
      << r.err;
  EXPECT_EQ(files_in(dir_.path()), std::vector<std::string>{"m.csg"});
  // Without --max-memory the budget is what ulimit -v leaves: refused before meshing.
  const Outcome refused = run_command("ulimit -v 1000000 && '" + kCli + "' m.csg -o out.stl", dir_.path());
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("over the memory budget (0.95 GiB; --max-memory)"), std::string::npos) << refused.err;
#endif
}

}  // namespace
}  // namespace csgeval::e2e

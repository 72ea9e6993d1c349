// The ThingiCSG corpus: every file parses, and survives parse -> to_csg -> parse unchanged.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tests/parser/test_support.hpp"

namespace csgeval::parser::testing {
namespace {

namespace fs = std::filesystem;

// The corpus folder: CSGEVAL_CORPUS_DIR from the environment, else the one configured in CMake.
fs::path corpus_dir() {
  const char* from_environment = std::getenv("CSGEVAL_CORPUS_DIR");
  return from_environment ? from_environment : CSGEVAL_CORPUS_DIR;
}

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  fs::path root = corpus_dir();
  std::error_code error;
  if (!fs::is_directory(root, error)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".csg") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t statement_depth(const std::vector<Node>& nodes) {
  std::size_t deepest = 0;
  std::vector<std::pair<const Node*, std::size_t>> todo;
  for (const Node& n : nodes) todo.emplace_back(&n, 1);
  while (!todo.empty()) {
    auto [n, d] = todo.back();
    todo.pop_back();
    deepest = std::max(deepest, d);
    for (const Node& c : n->children) todo.emplace_back(&c, d + 1);
  }
  return deepest;
}

// Skips (reported as skipped, not passed) when the corpus is absent.
class Corpus : public ::testing::Test {
 protected:
  void SetUp() override {
    files = corpus_files();
    if (files.empty()) GTEST_SKIP() << "no corpus at " << corpus_dir();
  }
  std::vector<fs::path> files;
};

TEST_F(Corpus, EveryFileParses) {
  std::size_t deepest = 0;
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    Ast ast;
    ASSERT_NO_THROW(ast = parse_file(path.string()));
    EXPECT_EQ(ast.file, path.string());
    EXPECT_FALSE(ast.roots.empty());
    deepest = std::max(deepest, statement_depth(ast.roots));
  }
  std::cout << files.size() << " files, deepest nesting " << deepest << " statements\n";
  EXPECT_GE(files.size(), 261u);
  EXPECT_LE(deepest, kMaxStatementDepth);
}

TEST_F(Corpus, RoundTripThroughToCsg) {
  std::size_t identical_to_openscad = 0;
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    std::string original = read_file(path);
    Ast ast = parse(original, "model.csg");
    std::string written = to_csg(ast);
    Ast again = parse(written, "model.csg");
    ASSERT_TRUE(equal_ignoring_locations(again, ast));
    ASSERT_EQ(to_csg(again), written);  // canonical: writing is a fixed point
    expect_locations_point_into(written, again);
    // Both write OpenSCAD's layout; only numbers OpenSCAD rounds to 6 digits may be spelled
    // differently (1e+06 for 1000000 is the same in both).
    if (written + "\n" == original) ++identical_to_openscad;
  }
  std::cout << identical_to_openscad << " of " << files.size()
            << " files are written back byte for byte as OpenSCAD wrote them\n";
}

}  // namespace
}  // namespace csgeval::parser::testing

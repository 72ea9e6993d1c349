// ASCII STL lines are matched as OpenSCAD 2021.01's import_stl.cc matches them with regular
// expressions: the importer's hand-written matching against those expressions themselves, on
// random lines of the words, numbers, spaces and junk an STL file may hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {
namespace {

// The importer's ASCII branch as OpenSCAD writes it, with std::regex (slow, but the reference).
struct Reference {
  std::vector<Vec3> points;
  std::string error;
};

Reference reference_read(const std::string& text) {
  static const std::regex sfe("solid|facet|endloop"), outer("outer loop");
  static const std::regex vertex(R"(\s*vertex\s+([^\s]+)\s+([^\s]+)\s+([^\s]+))");
  Reference r;
  std::istringstream f(text);
  std::string line;
  std::getline(f, line);
  int i = 0, lineno = 1;
  double v[3][3];
  while (std::getline(f, line)) {
    ++lineno;
    const size_t b = line.find_first_not_of(" \t\r\n\f\v");
    line = b == std::string::npos ? "" : line.substr(b, line.find_last_not_of(" \t\r\n\f\v") - b + 1);
    if (line.empty() || std::regex_search(line, sfe)) continue;
    if (std::regex_search(line, outer)) {
      i = 0;
      continue;
    }
    if (i >= 3) {
      r.error = "STL line " + std::to_string(lineno) + ", extra vertex line '" + line + "'";
      return r;
    }
    std::smatch m;
    if (!std::regex_search(line, m, vertex)) continue;
    for (int k = 0; k < 3; ++k) {
      std::istringstream in(m[k + 1].str());
      in.imbue(std::locale::classic());
      in >> v[i][k];
      if (in.fail() || in.peek() != std::char_traits<char>::eof()) {
        r.error = "STL line " + std::to_string(lineno) + ", can't parse vertex line '" + line + "'";
        return r;
      }
    }
    if (++i == 3)
      for (auto& w : v) r.points.push_back({w[0], w[1], w[2]});
  }
  return r;
}

std::string random_line(std::mt19937& rng) {
  static const std::vector<std::string> words = {
      "vertex", "vertex", "vertex", "vertexvertex", "xvertex", "vertex1", "outer loop", "outer", "loop", "endloop",
      "facet normal 0 0 1", "endfacet", "endsolid x", "1", "-2.5", "+3", ".5", "1e3", "2.", "1e", "0x10", "inf", "nan",
      "zero", "1,5", "3-", "--1", "7.25e-2", "4E+1", "solidly", "#", "v"};
  static const std::vector<std::string> spaces = {" ", " ", "  ", "\t", " \t ", "\v", "\f", "\r", ""};
  std::string line = spaces[rng() % spaces.size()];
  const int n = int(rng() % 6);
  for (int k = 0; k < n; ++k) line += words[rng() % words.size()] + spaces[rng() % spaces.size()];
  return line;
}

TEST(ImportStl, AsciiLinesMatchOpenscadsRegularExpressions) {
  std::mt19937 rng(20261224);
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("csgeval_import_stl_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".stl");
  int errors = 0, with_points = 0;
  for (int round = 0; round < 600; ++round) {
    std::string text = "solid test\n";
    const int lines = 4 + int(rng() % 24);
    for (int l = 0; l < lines; ++l) {
      // Mostly well-formed facets, so that points come out; random lines between them.
      if (rng() % 3 == 0) text += random_line(rng) + "\n";
      else if (rng() % 2) text += " outer loop\n";
      else text += "  vertex " + std::to_string(int(rng() % 9)) + " " + std::to_string(int(rng() % 9) - 4) + ".5 1e" +
                   std::to_string(int(rng() % 3)) + "\n";
    }
    const Reference want = reference_read(text);
    std::ofstream(file, std::ios::binary) << text;
    std::string error;
    PolySet got;
    try {
      got = import_stl(file);
    } catch (const ImportFailure& e) {
      error = e.what();
    }
    ASSERT_EQ(error, want.error) << text;
    if (!want.error.empty()) {
      ++errors;
      continue;
    }
    ASSERT_EQ(got.points.size(), want.points.size()) << text;
    for (size_t p = 0; p < got.points.size(); ++p)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(got.points[p][k], want.points[p][k]) << text;
    with_points += !got.points.empty();
  }
  std::filesystem::remove(file);
  // Both outcomes were exercised.
  EXPECT_GT(errors, 50);
  EXPECT_GT(with_points, 50);
}

}  // namespace
}  // namespace csgeval::geometry

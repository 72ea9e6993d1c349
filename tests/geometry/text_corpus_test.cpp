// Every distinct text() call of the ThingiCSG corpus (the models with a reference and those that
// timed out in OpenSCAD alike), extruded, against the real OpenSCAD 2021.01. Skips without the
// corpus.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "parser/parse.hpp"
#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

namespace fs = std::filesystem;

void collect_text(const Node& n, std::vector<Node>& out) {
  if (n.name == "text") out.push_back(n);
  for (const Node& c : n.children) collect_text(c, out);
}

TEST(TextCorpusVsOpenscad, EveryTextCallOfTheCorpus) {
  const fs::path corpus = CSGEVAL_CORPUS_DIR;
  if (!fs::exists(corpus / "manifest.json")) GTEST_SKIP() << "no corpus at " << corpus;
  std::vector<Node> calls;
  std::set<std::string> seen;
  int models = 0;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    if (entry.path().extension() != ".csg") continue;
    std::ifstream f(entry.path());
    std::stringstream text;
    text << f.rdbuf();
    if (text.str().find("text(") == std::string::npos) continue;
    ++models;
    std::vector<Node> found;
    for (const Node& root : parser::parse(text.str(), entry.path().string()).roots) collect_text(root, found);
    for (Node& n : found) {
      n.modifiers = parser::kNoModifier;
      if (seen.insert(to_csg(n)).second) calls.push_back(std::move(n));
    }
  }
  EXPECT_EQ(models, 16);  // the count of corpus models with text()
  EXPECT_GE(calls.size(), 40u);
  Harness h;
  for (const Node& t : calls) {
    const Node extruded = call("linear_extrude", {arg("height", num(1))}, {t});
    if (evaluate_2d(t, h.ctx).empty()) {  // text = "": nothing on either side
      EXPECT_TRUE(h.reference(extruded).empty()) << to_csg(t);
      continue;
    }
    EXPECT_SAME_VERTICES(h, extruded);
  }
}

}  // namespace
}  // namespace csgeval::geometry::test

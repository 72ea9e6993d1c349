// Benchmark (not a test): meshing time of every leaf of the ThingiCSG corpus, without booleans.
// A leaf = a node whose geometry comes from engine/geometry (cube ... resize), or a top-level 2D
// node of a 2D model; each is meshed, transformed by its multmatrix ancestors (one after the
// other, as OpenSCAD) and taken through the path into a boolean (snapping, convexity test,
// hull or triangulation) -- the work that precedes the first CGAL boolean in OpenSCAD 2021.01.
//
// The peer, measured in the same run: tests/geometry/bench_peer_leaves.py, which walks the same
// leaves with the Manifold peer's OpenSCAD-2021-faithful meshing (/work/shared/peers/manifold)
// up to its boolean operands (Manifold objects). It is the only peer that does this work and
// nothing else; OpenSCAD's own .csg -> .csg export meshes nothing, and its full render is
// dominated by CGAL booleans.
//
// usage: bench_meshing [corpus_dir] [--no-peer] [-v] [--only <substring of the model path>]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

#include "engine/geometry/geometry.hpp"
#include "engine/geometry/node_support.hpp"
#include "parser/parse.hpp"

using namespace csgeval;
using namespace csgeval::geometry;

namespace {

struct ModelResult {
  std::string csg;
  double seconds = 0;
  size_t leaves = 0, failed = 0, triangles = 0;
  std::string first_error;
};

struct Walker {
  const Context& ctx;
  ModelResult& r;
  std::vector<Matrix4> stack;

  void leaf_3d(const parser::Node& n) {
    ++r.leaves;
    try {
      PolySet ps = evaluate_polyset(n, ctx);
      for (size_t i = stack.size(); i-- > 0;) transform(ps, stack[i]);
      r.triangles += to_boolean_operand(ps, true).mesh.triangles.size();
    } catch (const std::exception& e) {
      ++r.failed;
      if (r.first_error.empty()) r.first_error = e.what();
    }
  }
  void walk(const parser::Node& n) {
    if (!participates(n)) return;
    if (is_geometry_node(n) && dimension_of(n) == Dimension::k3) return leaf_3d(n);
    if (dimension_of(n) == Dimension::k2) return;  // 2D under a 3D operation: ignored by OpenSCAD
    if (n.name == "multmatrix") {
      stack.push_back(multmatrix_of(n, ctx));
      for (const auto& c : n.children) walk(c);
      stack.pop_back();
      return;
    }
    for (const auto& c : n.children) walk(c);
  }
};

ModelResult run_model(const std::filesystem::path& corpus, const std::string& csg) {
  ModelResult r;
  r.csg = csg;
  const auto path = corpus / csg;
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  parser::Ast ast;
  try {
    ast = parser::parse(text.str(), path.string());
  } catch (const std::exception& e) {
    r.first_error = e.what();
    r.failed = 1;
    return r;
  }
  Warnings warnings;
  Context ctx{path.string(), path.parent_path(), warnings};
  Walker w{ctx, r, {}};
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& root : ast.roots) {
    if (dimension_of(root) == Dimension::k2 && participates(root)) {
      ++r.leaves;
      try {
        evaluate_2d(root, ctx);
      } catch (const std::exception& e) {
        ++r.failed;
        if (r.first_error.empty()) r.first_error = e.what();
      }
    } else {
      w.walk(root);
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::map<std::string, double> run_peer(const std::filesystem::path& corpus) {
  std::map<std::string, double> out;
  const std::string cmd = "python3 '" CSGEVAL_SOURCE_DIR "/tests/geometry/bench_peer_leaves.py' '" + corpus.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char line[4096];
  std::regex re(R"(^(\S+)\t(\S+)\t(\d+)$)");
  while (fgets(line, sizeof line, p)) {
    std::string s(line);
    if (!s.empty() && s.back() == '\n') s.pop_back();
    std::smatch m;
    if (std::regex_match(s, m, re) && m[3] == "0") out[m[1]] = std::stod(m[2]);
  }
  pclose(p);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path corpus = CSGEVAL_CORPUS_DIR;
  bool peer = true, verbose = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--no-peer") peer = false;
    else if (std::string(argv[i]) == "-v") verbose = true;
    else if (std::string(argv[i]) == "--only" && i + 1 < argc) only = argv[++i];
    else corpus = argv[i];
  }
  std::ifstream mf(corpus / "manifest.json");
  if (!mf) {
    std::cerr << "no manifest.json in " << corpus << "\n";
    return 2;
  }
  std::stringstream ms;
  ms << mf.rdbuf();
  const std::string manifest = ms.str();
  std::vector<std::string> models;
  std::regex csg_re(R"re("csg": "([^"]+)")re");
  for (auto it = std::sregex_iterator(manifest.begin(), manifest.end(), csg_re); it != std::sregex_iterator(); ++it)
    if (only.empty() || (*it)[1].str().find(only) != std::string::npos) models.push_back((*it)[1]);

  std::vector<ModelResult> results;
  double total = 0;
  size_t leaves = 0, failed = 0, failed_models = 0;
  for (const auto& m : models) {
    results.push_back(run_model(corpus, m));
    const auto& r = results.back();
    if (verbose) std::fprintf(stderr, "%8.3f s  %s%s\n", r.seconds, m.c_str(), r.failed ? "  (failures)" : "");
    total += r.seconds;
    leaves += r.leaves;
    failed += r.failed;
    if (r.failed) ++failed_models;
  }
  std::printf("csgeval geometry: %zu models, %zu leaves (%zu failed in %zu models), meshing %.3f s\n", results.size(),
              leaves, failed, failed_models, total);
  std::map<std::string, size_t> reasons;
  for (const auto& r : results)
    if (r.failed) {
      std::string why = r.first_error;
      const size_t c = why.find("): ");
      why = c == std::string::npos ? why.substr(0, 80) : why.substr(why.rfind(' ', c) + 1, 80);
      reasons[why]++;
    }
  for (const auto& [why, n] : reasons) std::printf("  failing: %zu model(s): %s\n", n, why.c_str());
  auto by_time = results;
  std::sort(by_time.begin(), by_time.end(), [](auto& a, auto& b) { return a.seconds > b.seconds; });
  std::printf("5 slowest:\n");
  for (size_t i = 0; i < std::min<size_t>(5, by_time.size()); ++i)
    std::printf("  %8.3f s  %6zu leaves  %9zu triangles  %s\n", by_time[i].seconds, by_time[i].leaves, by_time[i].triangles,
                by_time[i].csg.c_str());
  if (!peer) return 0;
  const auto peer_times = run_peer(corpus);
  double ours = 0, theirs = 0, ours_small = 0, theirs_small = 0;
  size_t common = 0, small = 0;
  std::vector<double> ratios;
  for (const auto& r : results) {
    auto it = peer_times.find(r.csg);
    if (r.failed || it == peer_times.end()) continue;
    ours += r.seconds, theirs += it->second, ++common;
    if (r.seconds < 10 && it->second < 10) ours_small += r.seconds, theirs_small += it->second, ++small;
    if (r.seconds > 0) ratios.push_back(it->second / r.seconds);
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("peer (Manifold peer's leaf meshing, same leaves): %zu models where both meshed every leaf\n", common);
  std::printf("  csgeval %.3f s, peer %.3f s, ratio peer/csgeval = %.2fx\n", ours, theirs, ours > 0 ? theirs / ours : 0.0);
  std::printf("  without the models over 10 s (%zu left): csgeval %.3f s, peer %.3f s, ratio %.2fx\n", small, ours_small,
              theirs_small, ours_small > 0 ? theirs_small / ours_small : 0.0);
  if (!ratios.empty()) std::printf("  median per-model ratio peer/csgeval = %.2fx\n", ratios[ratios.size() / 2]);
  for (size_t i = 0; i < std::min<size_t>(5, by_time.size()); ++i) {
    auto it = peer_times.find(by_time[i].csg);
    if (it != peer_times.end())
      std::printf("  %-55s csgeval %.3f s  peer %.3f s\n", by_time[i].csg.c_str(), by_time[i].seconds, it->second);
  }
  return 0;
}

#include "tests/geometry_fuzz/check_case.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/model/evaluate_model.hpp"
#include "base/diagnostics.hpp"
#include "parser/parse.hpp"
#include "tests/arrangement/exact_result.hpp"
#include "tests/arrangement/nef_oracle.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::fuzz {
namespace {

using testing::ExactSolid;

struct Reference {
  ExactSolid solid;
  bool exact = true;  // every result on the way is on the snapping grid (nothing moved)
};

mpq_class engine_volume(const TreeNode& t);
TriangleMesh engine_mesh(const TreeNode& t);
bool on_grid(const TriangleMesh& mesh);

// Whether the engine hulls exactly the reference's points: a boolean's result may keep vertices
// inside its flat faces (where the exact solid has none) at rounded rational points, and the
// hull takes them as they are -- one rounded outwards moves the hull (seeds 415497, 410919:
// 92/3 + 3e-7, 7/4 + 8e-7). Then only the bound holds.
bool hull_operands_on_grid(const TreeNode& t) {
  for (const TreeNode& c : t.children) {
    if (c.kind == TreeNode::Kind::kLeaf) continue;
    try {
      if (!on_grid(engine_mesh(c))) return false;
    } catch (const std::exception&) {
      return false;  // the whole tree's evaluation reports it
    }
  }
  return true;
}

// CSGEVAL_FUZZ_TRACE=1: every node's reference and engine volumes (to find where they part).
void trace(const TreeNode& t, const ExactSolid& s) {
  static const bool on = std::getenv("CSGEVAL_FUZZ_TRACE") != nullptr;
  if (!on) return;
  std::fprintf(stderr, "node: reference %.12g (on grid %d), engine %.12g\n%s\n", s.volume().get_d(),
               int(s.vertices_on_grid(20)), engine_volume(t).get_d(), to_csg(t).c_str());
}

Reference reference_of(const TreeNode& t) {
  if (t.kind == TreeNode::Kind::kLeaf) {
    ExactSolid leaf(t.leaf);
    trace(t, leaf);
    return {leaf, true};
  }
  std::vector<ExactSolid> children;
  bool exact = true;
  for (const TreeNode& c : t.children) {
    Reference r = reference_of(c);
    exact = exact && r.exact;
    children.push_back(std::move(r.solid));
  }
  if (t.kind == TreeNode::Kind::kHull) exact = exact && hull_operands_on_grid(t);
  ExactSolid s = children[0];
  switch (t.kind) {
    case TreeNode::Kind::kHull: s = ExactSolid::hull(children); break;
    case TreeNode::Kind::kIntersection:
      for (size_t i = 1; i < children.size(); ++i) s = s.intersected(children[i]);
      break;
    case TreeNode::Kind::kDifference:
      for (size_t i = 1; i < children.size(); ++i) s = s.subtracted(children[i]);
      break;
    default:  // union, group
      for (size_t i = 1; i < children.size(); ++i) s = s.joined(children[i]);
  }
  trace(t, s);
  return {s, exact && s.vertices_on_grid(20)};
}

TriangleMesh engine_mesh(const TreeNode& t) {
  Warnings warnings;
  const parser::Ast ast = parser::parse(to_csg(t), "fuzz.csg");
  return compile::evaluate_model(ast, std::filesystem::temp_directory_path(), warnings).mesh;
}

mpq_class engine_volume(const TreeNode& t) { return testing::exact_volume(engine_mesh(t)); }

// Whether every coordinate is a multiple of 2^-20 (nothing rounded).
bool on_grid(const TriangleMesh& mesh) {
  for (const Vec3& v : mesh.vertices)
    for (double c : {v.x, v.y, v.z})
      if (std::ldexp(c, 20) != std::floor(std::ldexp(c, 20))) return false;
  return true;
}

}  // namespace

CaseOutcome check_tree(const TreeNode& tree) {
  const std::string csg = to_csg(tree);
  CaseOutcome out;
  const Reference ref = reference_of(tree);
  out.empty = ref.solid.empty();
  TriangleMesh mesh;
  try {
    Warnings warnings;
    const parser::Ast ast = parser::parse(csg, "fuzz.csg");
    mesh = compile::evaluate_model(ast, std::filesystem::temp_directory_path(), warnings).mesh;
  } catch (const std::exception& e) {
    out.failure = std::string("the engine failed: ") + e.what();
    return out;
  }
  std::ostringstream why;
  const tools::MeshFigures f = tools::mesh_figures(mesh);
  if (!mesh.empty() && !f.valid())
    why << "invalid result: closed " << f.closed << ", " << f.degenerate_triangles << " degenerate, "
        << f.self_intersections << " self-intersecting pairs, " << f.misoriented_shells << " misoriented shells; ";
  const mpq_class expected = ref.solid.volume();
  const mpq_class got = testing::exact_volume(mesh);
  // The engine's surface may keep vertices inside flat faces (where the exact solid has none)
  // at rational points it rounds: then only the bound holds.
  out.exact = ref.exact && on_grid(mesh);
  if (out.exact) {
    if (got != expected) why << "volume " << got.get_str() << ", exactly " << expected.get_str() << "; ";
  } else {
    // An operand's snapping to the 2^-20 grid moves a vertex by at most 2^-21 per coordinate
    // (rounding to doubles far less); the volume by at most the area times that, per level.
    const double bound = (f.area + 1) * 3 * std::ldexp(1.0, -20);
    const double difference = std::fabs(mpq_class(got - expected).get_d());
    if (difference > bound) why << "volume " << got.get_d() << ", expected " << expected.get_d() << " (rounded); ";
  }
  out.failure = why.str();
  return out;
}

}  // namespace csgeval::fuzz

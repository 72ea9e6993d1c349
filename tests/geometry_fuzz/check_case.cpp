#include "tests/geometry_fuzz/check_case.hpp"

#include <cmath>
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

Reference reference_of(const TreeNode& t) {
  if (t.kind == TreeNode::Kind::kLeaf) return {ExactSolid(t.leaf), true};
  std::vector<ExactSolid> children;
  bool exact = true;
  for (const TreeNode& c : t.children) {
    Reference r = reference_of(c);
    exact = exact && r.exact;
    children.push_back(std::move(r.solid));
  }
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
  return {s, exact && s.vertices_on_grid(20)};
}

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

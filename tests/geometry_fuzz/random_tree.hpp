// The geometry fuzzer's structure-aware generator: random CSG trees of boxes (cubes moved by
// signed axis permutations and translations), tetrahedra (polyhedron()) and prisms
// (linear_extrude() of a convex polygon), under union, difference, intersection, hull and group,
// all on a small integer grid, so that coplanar faces, touching and duplicate solids and nested
// solids are common. Each tree is both .csg text for the engine and exact meshes for the oracle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::fuzz {

struct TreeNode {
  enum class Kind { kLeaf, kUnion, kDifference, kIntersection, kHull, kGroup } kind = Kind::kLeaf;
  std::string leaf_csg;   // kLeaf: the leaf's .csg statement (with its multmatrix)
  TriangleMesh leaf;      // kLeaf: the same solid as an outward, closed mesh of exact coordinates
  std::vector<TreeNode> children;
};

// A tree from `seed` (the same tree for the same seed on every machine).
TreeNode random_tree(uint64_t seed);

// The tree as .csg text, one statement per line, indented by depth.
std::string to_csg(const TreeNode& tree);

}  // namespace csgeval::fuzz

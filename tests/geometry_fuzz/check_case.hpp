// One geometry fuzz case: the tree evaluated by the whole engine (from its .csg text) and by
// CGAL Nef over exact rationals, compared. The result must be closed, without degenerate or
// self-intersecting triangles, and of the reference's volume: exactly when every intermediate
// exact result and the result's mesh are on OpenSCAD's 2^-20 snapping grid (nothing was snapped
// or rounded), else within what snapping the intermediate results can move (a bound on the
// volume, not a predicate).
#pragma once

#include <cstdint>
#include <string>

#include "tests/geometry_fuzz/random_tree.hpp"

namespace csgeval::fuzz {

struct CaseOutcome {
  std::string failure;  // empty: the case passed
  bool exact = false;   // compared exactly (nothing snapped or rounded anywhere)
  bool empty = false;   // the reference is empty
};

CaseOutcome check_tree(const TreeNode& tree);

}  // namespace csgeval::fuzz

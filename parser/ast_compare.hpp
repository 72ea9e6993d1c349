// Comparing syntax trees without their source locations: the same text laid out differently
// (or written by to_csg) gives trees that compare equal here.
#pragma once

#include "parser/ast.hpp"

namespace csgeval::parser {

// Names, modifiers, arguments (names and values, numbers compared as by Value's ==) and children
// equal; locations and Ast::file ignored. Walks the trees with an explicit stack (any depth).
bool equal_ignoring_locations(const std::vector<Node>& a, const std::vector<Node>& b);

inline bool equal_ignoring_locations(const Ast& a, const Ast& b) {
  return equal_ignoring_locations(a.roots, b.roots);
}

}  // namespace csgeval::parser

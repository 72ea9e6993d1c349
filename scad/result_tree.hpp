// The evaluated tree as the .csg holds it: the subtree of the first `!` node if there is one
// (openscad.cc: find_root_tag, with its warning for a second one), the `%` and `#` marks of the
// instantiations that made each node.
#pragma once

#include <string>

#include "parser/ast.hpp"
#include "scad/interpreter.hpp"
#include "scad/session.hpp"

namespace csgeval::scad {

// The root's children, or the `!` node alone.
NodeList root_of(Session& session, NodeList top_level);
parser::Ast to_ast(const Session& session, NodeList nodes, const std::string& file);

}  // namespace csgeval::scad

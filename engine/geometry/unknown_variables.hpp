// OpenSCAD reads a .csg file as its own language, in which `inf` and `nan` are not literals but
// names no one defined: each is undef, with the warning "Ignoring unknown variable 'inf'" (and
// `-inf` is -undef, undef again). What OpenSCAD writes for an infinite or NaN number thus reads
// back as undef, and every node then takes its default for it. csgeval does the same for a .csg
// it reads directly (not for the .csg its openscad front end converts a .scad to: there the
// number was a real one). The parser keeps `inf`/`nan` as numbers; a literal like 1e999 would be
// inf for OpenSCAD, but OpenSCAD never writes one.
#pragma once

#include "parser/ast.hpp"
#include "parser/diagnostics.hpp"

namespace csgeval::geometry {

// Replaces every non-finite number in the arguments by undef, warning once per occurrence at its
// argument's position.
void undefine_unknown_variables(parser::Ast& ast, Warnings& warnings);

}  // namespace csgeval::geometry

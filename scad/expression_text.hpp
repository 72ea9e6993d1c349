// Expressions as OpenSCAD 2021.01 prints them (expr.cc's print methods): in assertion messages
// ("Assertion '(x > 0)' failed"), in the names of calls through expressions, and when a function
// value is echoed. Also OpenSCAD's isLiteral, which decides some warnings.
#pragma once

#include <string>

#include "scad/symbols.hpp"
#include "scad/syntax.hpp"

namespace csgeval::scad {

std::string print_expression(const Symbols& symbols, const Expression& e);
// "name = expr, expr, ..." as in a call.
std::string print_arguments(const Symbols& symbols, const AssignmentList& arguments);
// "a, b = 2" as in a definition.
std::string print_parameters(const Symbols& symbols, const AssignmentList& parameters);

// Expression::isLiteral: literals, and unary operators, ranges and vectors of literals.
bool is_literal(const Expression& e);

}  // namespace csgeval::scad

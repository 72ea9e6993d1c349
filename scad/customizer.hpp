// Customizer parameter sets (-p FILE -P SET; parameterset.cpp, comment_parser.y): the set's values
// replace the main file's top-level assignments of the same names, when the value's type is the
// type of the assignment's default.
#pragma once

#include <string>

#include "scad/session.hpp"
#include "scad/syntax.hpp"

namespace csgeval::scad {

void apply_parameter_set(Session& session, FileModule& main, const std::string& file, const std::string& set);

// CommentParser::parser: a parameter value written as the customizer writes it ("5", "[1, 2]",
// "[0:10]", "text", "\"quoted\"", "1:one"); null when it is none of these.
ExpressionPtr parse_parameter_value(const std::string& text);

}  // namespace csgeval::scad

// A .scad input: OpenSCAD itself turns it into the .csg csgeval reads (`openscad -o X.csg
// X.scad`), so that the language is exactly OpenSCAD's. Mind DESIGN.md's note: OpenSCAD's .csg
// keeps 6 significant digits, so results differ from a native OpenSCAD render by ~1e-6.
#pragma once

#include <string>

#include "parser/ast.hpp"

namespace csgeval::tools {

bool is_scad_file(const std::string& path);

// The full path of `program` on PATH, or "".
std::string find_on_path(const std::string& program);

// Converts with the `openscad` on PATH and parses the result; messages name the .scad file.
// Throws csgeval::Error when openscad is missing or fails (with the end of its output).
parser::Ast parse_scad(const std::string& path);

}  // namespace csgeval::tools

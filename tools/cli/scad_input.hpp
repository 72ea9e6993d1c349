// The openscad front end: OpenSCAD 2021.01 itself turns a .scad model into the .csg csgeval
// reads (`openscad -o X.csg X.scad`), so the language is exactly OpenSCAD's, with the command
// line's -D, -p/-P, -m, --check-parameters, --check-parameter-ranges, --enable and
// --hardwarnings passed on, its messages passed through (-q filtered as OpenSCAD filters), and
// the files it read (its -d list) returned. Mind DESIGN.md's note: OpenSCAD's .csg keeps 6
// significant digits, so results differ from a native OpenSCAD render by ~1e-6.
// (A native .scad front end can replace this piece; --frontend=openscad would keep it.)
#pragma once

#include <string>
#include <vector>

#include "parser/ast.hpp"
#include "tools/cli/command_line.hpp"

namespace csgeval::tools {

bool is_scad_file(const std::string& path);

struct ScadModel {
  parser::Ast ast;
  std::vector<std::string> dependencies;  // as openscad's -d names them: the model first
};

// The openscad csgeval runs: --openscad, $OPENSCAD, else `openscad` on PATH ("" when none).
std::string openscad_program(const CommandLine& cl);

// Converts `input` (a file, or "-" with the model in `stdin_file`) with openscad and parses
// the result; csgeval's messages about it name `display_name` and say the position is in the
// converted .csg. Throws csgeval::Error when openscad is missing, fails, or warns under
// --hardwarnings.
ScadModel read_through_openscad(const CommandLine& cl, const std::string& input, const std::string& stdin_file,
                                const std::string& display_name);

}  // namespace csgeval::tools

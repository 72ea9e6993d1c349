// The openscad front end (--frontend=openscad; the default is native_input.hpp): the CLI's use
// of frontend/openscad_conversion.hpp, with the command line's -D, -p/-P, -m,
// --check-parameters, --check-parameter-ranges, --enable and --hardwarnings passed on to
// openscad, its messages passed through (-q filtered as OpenSCAD filters), and the files it read
// (its -d list) returned.
#pragma once

#include <string>
#include <vector>

#include "parser/ast.hpp"
#include "tools/cli/command_line.hpp"

namespace csgeval::tools {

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

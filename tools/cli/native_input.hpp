// The native front end: csgeval's own interpreter of the OpenSCAD 2021.01 language (scad/)
// evaluates a .scad model (or a .csg with -D or -p: .csg is part of that language) into the tree,
// numbers at full precision, no openscad needed. The command line's -D, -p/-P, -m,
// --check-parameters and --hardwarnings apply as openscad applies them, the messages come as
// OpenSCAD prints them (-q filtered as OpenSCAD filters), and the files the model read are its
// -d list. (--frontend=openscad keeps the conversion through openscad: scad_input.hpp.)
#pragma once

#include <string>

#include "parser/ast.hpp"
#include "tools/cli/command_line.hpp"
#include "tools/cli/scad_input.hpp"

namespace csgeval::tools {

// Evaluates `input` (a file, or "-" with the model in `stdin_file`); `preview` is $preview
// (OpenSCAD's .csg export comes from its preview, a mesh from its render). Throws
// csgeval::Error on a syntax error ("file:line:col: ..."), and under --hardwarnings at a warning
// when geometry is asked for (not $preview).
ScadModel read_natively(const CommandLine& cl, const std::string& input, const std::string& stdin_file,
                        const std::string& display_name, bool preview);

// --export-csg: the tree as .csg text (at --csg-digits), written atomically ('-': stdout);
// throws csgeval::Error.
void write_exported_csg(const CommandLine& cl, const parser::Ast& ast);

}  // namespace csgeval::tools

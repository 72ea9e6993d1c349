// The outputs csgeval does not make itself (png, echo, csg, ast, term, pdf, nef3, nefdbg, and
// --animate's frames) are made by openscad, run with the same options.
#pragma once

#include <string>

#include "tools/cli/command_line.hpp"

namespace csgeval::tools {

// Runs openscad for one output, with the command line's OpenSCAD options (without -d when
// csgeval writes the dependency file itself); `stdin_copy` is the saved model when the input is
// "-". Returns openscad's exit status; throws csgeval::Error when there is no openscad to run.
int make_with_openscad(const CommandLine& cl, const Output& out, const std::string& stdin_copy, bool keep_deps);

// The whole command line handed to openscad (every output is one csgeval does not make).
int run_all_with_openscad(const CommandLine& cl);

}  // namespace csgeval::tools

// The CLI's hook for csgeval's own .scad front end (scad/): --frontend=native|openscad,
// --export-csg FILE, --csg-digits N, and for the native front end OpenSCAD's -D, -p, -P and
// --hardwarnings. The options are taken out of the argument list before the rest is parsed.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parser/ast.hpp"

namespace csgeval::tools {

struct Frontend {
  bool native = false;                    // --frontend=native (default: openscad converts .scad)
  std::optional<std::string> export_csg;  // --export-csg FILE ('-': stdout)
  int csg_digits = 0;                     // --csg-digits: 0 full precision, 6 as OpenSCAD 2021.01
  std::vector<std::string> defines;       // -D name=value
  std::string parameter_file, parameter_set;  // -p FILE, -P NAME
  bool hard_warnings = false;
  // When --export-csg is all that is asked (no -o, --dump-ast or --stats): the input file.
  std::optional<std::string> export_only_input;
};

extern const char* const kFrontendHelp;

// Removes the front end's options from `args`; throws UsageError.
Frontend take_frontend_options(std::vector<std::string_view>& args);

// The input's tree: a .scad through the chosen front end (native: its messages go to stderr as
// they come, unless `quiet`), anything else through the .csg parser.
parser::Ast read_model(const std::string& input, const Frontend& frontend, bool quiet);

// Writes --export-csg's file (atomically).
void write_exported_csg(const parser::Ast& ast, const Frontend& frontend);

// The whole run for --export-csg alone; returns the exit status.
int export_csg_only(const Frontend& frontend);

}  // namespace csgeval::tools

// Reading the model a command line names: a .csg directly, a .scad (or a .csg with -D or -p,
// whose text openscad must see) through the openscad front end, "-" from stdin (as .csg, else
// as .scad through openscad); with the files it read, for -d, and -m's make run for the
// missing ones.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "parser/ast.hpp"
#include "parser/diagnostics.hpp"
#include "tools/cli/command_line.hpp"

namespace csgeval::tools {

struct ModelInput {
  parser::Ast ast;
  std::string name;               // the input as messages name it ("<stdin>" for "-")
  std::filesystem::path folder;   // imports are relative to it
  std::vector<std::string> dependencies;  // the model and every file it reads
  std::string stdin_copy;         // where stdin was saved ("" unless the input is "-")
  bool through_openscad = false;  // converted by the openscad front end
};

// `scratch` is a folder for stdin's copy; warnings about reading the model go to `warnings`.
// Throws csgeval::Error.
ModelInput read_model(const CommandLine& cl, const std::string& scratch, Warnings& warnings);

}  // namespace csgeval::tools

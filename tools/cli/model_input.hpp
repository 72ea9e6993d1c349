// Reading the model a command line names: a .csg directly, a .scad (or a .csg with -D or -p,
// whose text must be evaluated as OpenSCAD's language) through the native front end (or, with
// --frontend=openscad, through openscad), "-" from stdin (as .csg, else as .scad); with the files
// it read, for -d, and -m's make run for the missing ones.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "parser/ast.hpp"
#include "base/diagnostics.hpp"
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

// True when the model file is evaluated by the native front end (a .scad, or a .csg with -D or
// -p): csgeval then writes `-o X.csg` itself, as OpenSCAD 2021.01 writes it.
bool writes_csg_itself(const CommandLine& cl);

// `scratch` is a folder for stdin's copy; warnings about reading the model go to `warnings`.
// Throws csgeval::Error.
ModelInput read_model(const CommandLine& cl, const std::string& scratch, Warnings& warnings);

}  // namespace csgeval::tools

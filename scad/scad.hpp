// csgeval's own front end for OpenSCAD 2021.01's language: a .scad file in, the flat tree
// `openscad -o model.csg model.scad` would write out, with full-precision numbers (OpenSCAD's
// .csg export keeps 6 significant digits), plus the messages OpenSCAD would print.
//
//   scad::Result r = scad::evaluate_file("model.scad");
//   // r.ast goes to engine/compile like a parsed .csg; r.messages are ECHO:/WARNING:/... lines.
//   std::string csg = scad::write_csg(r.ast, 6);  // what OpenSCAD 2021.01 writes, byte for byte
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "parser/ast.hpp"

namespace csgeval::scad {

struct Options {
  std::vector<std::string> defines;  // -D name=value, in order (each parsed as "name=value;")
  std::string parameter_file;        // -p: a customizer parameter set file (JSON) ...
  std::string parameter_set;         // -P: ... and the set in it to apply
  bool hard_warnings = false;        // --hardwarnings: the first warning stops the evaluation
  // --check-parameters: OpenSCAD::parameterCheck; false silences a user module's warnings about
  // arguments it does not declare.
  bool parameter_check = true;
  // $preview: OpenSCAD sets it for its preview and for exports that come from the preview (.csg,
  // .echo, .ast); its render (STL, OFF, ...) has it false.
  bool preview = false;
  // Folders searched for include <> and use <> after the file's own; empty: OPENSCADPATH's, then
  // $HOME/.local/share/OpenSCAD/libraries, then /usr/share/openscad/libraries.
  std::vector<std::string> library_folders;
  // Called with each message line as OpenSCAD would print it, as it comes.
  std::function<void(const std::string&)> on_message;
  // Called with each file the model reads, once, when OpenSCAD's handle_dep records it for -d
  // (and runs -m's make for a missing one): the main file as named, used and included files,
  // import(), surface(), the extrusions' file= and dxf_dim()/dxf_cross() files, absolute.
  std::function<void(const std::string&)> on_dependency;
};

struct Result {
  parser::Ast ast;                    // empty when an error stopped the evaluation (as OpenSCAD)
  std::vector<std::string> messages;  // "ECHO: ...", "WARNING: ... in file F, line N", ...
  std::vector<std::string> dependencies;  // each file on_dependency was called with, in order
};

// Throws csgeval::Error when the file cannot be read or does not parse ("file:line:col: Parser
// error: syntax error"; the message lines have OpenSCAD's wording of it).
Result evaluate_file(const std::string& path, const Options& options = {});

// The same for a model that is not a file: `text` named `name` (OpenSCAD names its stdin
// "<stdin>"), in the current folder, not itself a dependency.
Result evaluate_text(const std::string& name, std::string text, const Options& options = {});

// The tree as .csg text. digits 0: every number in the shortest form that reads back exactly;
// digits 6: exactly as OpenSCAD 2021.01's .csg export writes it (6 significant digits, its
// number formats, its layout).
std::string write_csg(const parser::Ast& ast, int digits);

}  // namespace csgeval::scad

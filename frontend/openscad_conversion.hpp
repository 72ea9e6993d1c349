// The openscad front end: OpenSCAD 2021.01 itself turns a .scad model into the .csg csgeval
// reads (`openscad -o X.csg X.scad`), so the language is exactly OpenSCAD's. Its messages go to
// a callback as it prints them; the files it read (its -d list) to a file when asked. OpenSCAD's
// .csg keeps 6 significant digits, so results differ from a native OpenSCAD render by ~1e-6
// (docs/ARCHITECTURE.md, "OpenSCAD fidelity").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "parser/ast.hpp"

namespace csgeval::frontend {

bool is_scad_file(const std::string& path);

struct OpenscadConversion {
  std::string openscad;              // the program: a name on PATH or a path
  std::vector<std::string> options;  // openscad's own options (-D name=value, ...), before -o
  std::string input;                 // a .scad file, or "-": the model is in `stdin_file`
  std::string stdin_file;
  std::string display_name;          // how csgeval's messages name the input
  std::function<void(const std::string&)> on_line{};  // each line openscad prints
  std::string dependency_file;       // where openscad writes its -d list ("": nowhere)
  // Called once openscad has finished (its messages all seen), before its status is checked:
  // --hardwarnings throws there.
  std::function<void()> after_run{};
};

// The model as openscad converts it, parsed; csgeval's messages about it name `display_name`
// and say that the position is in the converted .csg. Throws csgeval::Error when openscad is
// missing or fails.
parser::Ast convert_with_openscad(const OpenscadConversion& c);

}  // namespace csgeval::frontend

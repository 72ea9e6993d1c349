#include "tools/cli/model_input.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>

#include "base/diagnostics.hpp"
#include "engine/geometry/unknown_variables.hpp"
#include "frontend/openscad_conversion.hpp"
#include "parser/parse.hpp"
#include "tools/cli/dependencies.hpp"
#include "tools/cli/native_input.hpp"
#include "tools/cli/scad_input.hpp"

namespace csgeval::tools {

namespace fs = std::filesystem;

namespace {

std::string save_stdin(const std::string& scratch) {
  const std::string path = scratch + "/stdin";
  std::ofstream out(path, std::ios::binary);
  out << std::cin.rdbuf();
  out.close();
  if (!out && std::cin.bad()) throw Error("cannot read the model from stdin");
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A .scad, or a .csg whose text -D or -p changes: evaluated as OpenSCAD's language.
bool needs_the_language(const CommandLine& cl) {
  return frontend::is_scad_file(cl.input) || !cl.defines.empty() || !cl.parameter_file.empty();
}

// $preview: OpenSCAD's .csg export comes from its preview, a mesh from its render; true when no
// geometry is asked for (-o X.csg, --export-csg, --dump-ast, openscad's outputs).
bool preview_only(const CommandLine& cl) {
  return !cl.stats && std::none_of(cl.outputs.begin(), cl.outputs.end(), [](const Output& o) { return bool(o.format); });
}

}  // namespace

bool writes_csg_itself(const CommandLine& cl) { return cl.native_frontend && cl.input != "-" && needs_the_language(cl); }

ModelInput read_model(const CommandLine& cl, const std::string& scratch, Warnings& warnings) {
  ModelInput m;
  const bool from_stdin = cl.input == "-";
  m.name = from_stdin ? "<stdin>" : cl.input;
  m.folder = from_stdin ? fs::path(".") : fs::path(cl.input).parent_path();
  if (m.folder.empty()) m.folder = ".";
  if (from_stdin) m.stdin_copy = save_stdin(scratch);
  bool through_language = needs_the_language(cl);
  if (from_stdin && !through_language) {
    // OpenSCAD reads any input as its language, of which .csg is a part: a .csg is read here, and
    // anything the .csg parser rejects is evaluated as .scad.
    try {
      m.ast = parser::parse(read_file(m.stdin_copy), m.name);
    } catch (const Error&) {
      through_language = true;
    }
  }
  if (through_language) {
    m.through_openscad = !cl.native_frontend;
    ScadModel scad = cl.native_frontend ? read_natively(cl, cl.input, m.stdin_copy, m.name, preview_only(cl))
                                        : read_through_openscad(cl, cl.input, m.stdin_copy, m.name);
    m.ast = std::move(scad.ast);
    m.dependencies = std::move(scad.dependencies);
    return m;
  }
  if (!from_stdin) m.ast = parser::parse_file(cl.input);
  // As OpenSCAD reads a .csg: `inf` and `nan` are unknown variables.
  geometry::undefine_unknown_variables(m.ast, warnings);
  // OpenSCAD's dependencies of a .csg input: the file itself (unless stdin), then what it imports.
  if (!from_stdin) m.dependencies.push_back(cl.input);
  const std::vector<std::string> read = files_read_by(m.ast, m.folder);
  if (cl.make_command) make_missing(*cl.make_command, read);
  m.dependencies.insert(m.dependencies.end(), read.begin(), read.end());
  return m;
}

}  // namespace csgeval::tools

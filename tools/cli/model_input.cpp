#include "tools/cli/model_input.hpp"

#include <fstream>
#include <iostream>
#include <iterator>

#include "engine/geometry/unknown_variables.hpp"
#include "parser/diagnostics.hpp"
#include "parser/parse.hpp"
#include "tools/cli/dependencies.hpp"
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

bool needs_openscad(const CommandLine& cl) {
  return is_scad_file(cl.input) || !cl.defines.empty() || !cl.parameter_file.empty();
}

}  // namespace

ModelInput read_model(const CommandLine& cl, const std::string& scratch, Warnings& warnings) {
  ModelInput m;
  const bool from_stdin = cl.input == "-";
  m.name = from_stdin ? "<stdin>" : cl.input;
  m.folder = from_stdin ? fs::path(".") : fs::path(cl.input).parent_path();
  if (m.folder.empty()) m.folder = ".";
  if (from_stdin) m.stdin_copy = save_stdin(scratch);
  bool through_openscad = needs_openscad(cl);
  if (from_stdin && !through_openscad) {
    // OpenSCAD reads any input as its language, of which .csg is a part: a .csg is read here, and
    // anything the .csg parser rejects goes to openscad as .scad.
    try {
      m.ast = parser::parse(read_file(m.stdin_copy), m.name);
    } catch (const Error&) {
      through_openscad = true;
    }
  }
  m.through_openscad = through_openscad;
  if (through_openscad) {
    ScadModel scad = read_through_openscad(cl, cl.input, m.stdin_copy, m.name);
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

#include "api/scad_source.hpp"

#include <cstdlib>
#include <fstream>

#include "frontend/openscad_conversion.hpp"
#include "frontend/openscad_messages.hpp"
#include "frontend/subprocess.hpp"
#include "scad/scad.hpp"

namespace csgeval::api {

namespace {

std::string openscad_of(const Options& options) {
  if (!options.openscad.empty()) return options.openscad;
  const char* env = std::getenv("OPENSCAD");
  return env && *env ? env : "openscad";
}

// As `csgeval model.scad -o model.stl` (tools/cli/native_input.cpp): $preview false (a render).
parser::Ast native_ast(const ScadInput& input, const Options& options, frontend::OpenscadMessages& messages) {
  scad::Options o;
  for (const auto& [name, value] : options.defines) o.defines.push_back(name + "=" + value);
  o.hard_warnings = options.strict;
  o.on_message = [&messages](const std::string& line) { messages.line(line); };
  scad::Result r = input.file.empty() ? scad::evaluate_text(input.name, input.text, o) : scad::evaluate_file(input.file, o);
  return std::move(r.ast);
}

parser::Ast openscad_ast(const ScadInput& input, const Options& options, frontend::OpenscadMessages& messages) {
  frontend::TemporaryFolder tmp;
  frontend::OpenscadConversion c;
  c.openscad = openscad_of(options);
  for (const auto& [name, value] : options.defines) c.options.insert(c.options.end(), {"-D", name + "=" + value});
  if (options.strict) c.options.push_back("--hardwarnings");
  c.display_name = input.name;
  c.on_line = [&messages](const std::string& line) { messages.line(line); };
  if (input.file.empty()) {
    // From stdin, as `openscad -`: paths in the model are relative to the current directory.
    c.input = "-";
    c.stdin_file = tmp.path + "/model.scad";
    std::ofstream(c.stdin_file, std::ios::binary) << input.text;
  } else {
    c.input = input.file;
  }
  return frontend::convert_with_openscad(c);
}

}  // namespace

parser::Ast scad_to_ast(const ScadInput& input, const Options& options, Warnings& warnings) {
  frontend::OpenscadMessages messages(false, &warnings);
  parser::Ast ast = options.frontend == Options::Frontend::kNative ? native_ast(input, options, messages)
                                                                   : openscad_ast(input, options, messages);
  // Under --hardwarnings OpenSCAD leaves the tree empty at the first warning and a render fails:
  // strict stops there, with that warning.
  if (options.strict && messages.saw_warning()) {
    for (const Warning& w : warnings.entries())
      if (w.kind == Warning::Kind::kWarning) throw Error(w.file, w.line, w.column, w.message + " (Options::strict)");
  }
  return ast;
}

}  // namespace csgeval::api

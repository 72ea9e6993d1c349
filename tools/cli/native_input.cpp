#include "tools/cli/native_input.hpp"

#include "base/diagnostics.hpp"
#include "engine/io/output_file.hpp"
#include "frontend/openscad_messages.hpp"
#include "scad/scad.hpp"
#include "scad/session.hpp"
#include "tools/cli/dependencies.hpp"

namespace csgeval::tools {

ScadModel read_natively(const CommandLine& cl, const std::string& input, const std::string& stdin_file,
                        const std::string& display_name, bool preview) {
  scad::Options options;
  options.defines = cl.defines;
  options.parameter_file = cl.parameter_file;
  options.parameter_set = cl.parameter_set;
  options.hard_warnings = cl.hardwarnings;
  options.parameter_check = cl.check_parameters;
  options.preview = preview;
  frontend::OpenscadMessages messages(cl.quiet);
  options.on_message = [&messages](const std::string& line) { messages.line(line); };
  // handle_dep.cc: -m's make runs for a missing file when the model asks for it.
  if (cl.make_command)
    options.on_dependency = [&cl](const std::string& file) { make_missing(*cl.make_command, {file}); };
  scad::Result result = input == "-" ? scad::evaluate_text(display_name, scad::Session::read_file(stdin_file), options)
                                     : scad::evaluate_file(input, options);
  // openscad --hardwarnings -o X.csg writes the tree as the warning left it (empty) and exits 0;
  // a geometry export fails.
  if (cl.hardwarnings && messages.saw_warning() && !preview)
    throw Error(display_name + ": a warning, and --hardwarnings stops at the first warning");
  return {std::move(result.ast), std::move(result.dependencies)};
}

void write_exported_csg(const CommandLine& cl, const parser::Ast& ast) {
  const std::string text = scad::write_csg(ast, cl.csg_digits);
  io::OutputFile out(*cl.export_csg);
  out.commit([&](std::ostream& o) { o << text; });
}

}  // namespace csgeval::tools

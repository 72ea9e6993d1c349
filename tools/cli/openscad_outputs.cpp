#include "tools/cli/openscad_outputs.hpp"

#include <unistd.h>

#include "parser/diagnostics.hpp"
#include "tools/cli/scad_input.hpp"
#include "tools/cli/subprocess.hpp"

namespace csgeval::tools {

namespace {

std::string program_for(const CommandLine& cl, const std::string& what) {
  const std::string openscad = openscad_program(cl);
  if (openscad.empty() || access(openscad.c_str(), X_OK) != 0)
    throw Error(what + ": csgeval hands this to openscad (OpenSCAD 2021.01), which was not found ('openscad' on "
                       "PATH, --openscad PATH or OPENSCAD=PATH)");
  return openscad;
}

}  // namespace

int make_with_openscad(const CommandLine& cl, const Output& out, const std::string& stdin_copy, bool keep_deps) {
  Subprocess p;
  p.argv = {program_for(cl, out.file + " (" + (out.openscad_format.empty() ? "?" : out.openscad_format) + ")")};
  for (std::string& a : openscad_arguments(cl, keep_deps ? std::vector<std::string_view>{} : std::vector<std::string_view>{"d"}))
    p.argv.push_back(std::move(a));
  for (const std::string& a : {std::string("-o"), out.file, cl.input}) p.argv.push_back(a);
  if (cl.input == "-") p.stdin_file = stdin_copy;
  return run(p);
}

int run_all_with_openscad(const CommandLine& cl) {
  Subprocess p;
  p.argv = {program_for(cl, cl.animate ? std::string("--animate") : cl.outputs.front().file)};
  for (std::string& a : openscad_arguments(cl, {})) p.argv.push_back(std::move(a));
  for (const Output& o : cl.outputs) {
    p.argv.push_back("-o");
    p.argv.push_back(o.file);
  }
  p.argv.push_back(cl.input);
  if (cl.input == "-") p.stdin_file = "/dev/stdin";
  return run(p);
}

}  // namespace csgeval::tools

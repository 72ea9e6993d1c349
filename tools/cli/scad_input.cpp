#include "tools/cli/scad_input.hpp"

#include <algorithm>

#include "base/diagnostics.hpp"
#include "frontend/openscad_conversion.hpp"
#include "frontend/openscad_messages.hpp"
#include "frontend/subprocess.hpp"
#include "tools/cli/dependencies.hpp"

namespace csgeval::tools {

namespace {

// The options that change what openscad's .csg holds (or stop it), as the user gave them.
std::vector<std::string> conversion_options(const CommandLine& cl) {
  std::vector<std::string> keep = {"D", "p", "P", "m", "check-parameters", "check-parameter-ranges", "enable",
                                   "hardwarnings", "debug"};
  std::vector<std::string_view> except;
  for (const CommandLine::OpenscadOption& o : cl.openscad_options)
    if (std::find(keep.begin(), keep.end(), o.name) == keep.end()) except.push_back(o.name);
  return openscad_arguments(cl, except);
}

}  // namespace

std::string openscad_program(const CommandLine& cl) {
  return frontend::find_on_path(cl.openscad.empty() ? std::string("openscad") : cl.openscad);
}

ScadModel read_through_openscad(const CommandLine& cl, const std::string& input, const std::string& stdin_file,
                                const std::string& display_name) {
  frontend::TemporaryFolder tmp;
  frontend::OpenscadMessages messages(cl.quiet);
  frontend::OpenscadConversion c;
  c.openscad = cl.openscad.empty() ? std::string("openscad") : cl.openscad;
  c.options = conversion_options(cl);
  c.input = input;
  c.stdin_file = stdin_file;
  c.display_name = display_name;
  c.on_line = [&messages](const std::string& line) { messages.line(line); };
  c.dependency_file = tmp.path + "/model.deps";
  c.after_run = [&] {
    if (cl.hardwarnings && messages.saw_warning())
      throw Error(display_name + ": openscad warned, and --hardwarnings stops at the first warning");
  };
  ScadModel model{frontend::convert_with_openscad(c), {}};
  model.dependencies = read_dependency_list(c.dependency_file);
  return model;
}

}  // namespace csgeval::tools

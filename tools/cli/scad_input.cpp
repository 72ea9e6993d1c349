#include "tools/cli/scad_input.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "parser/diagnostics.hpp"
#include "parser/parse.hpp"
#include "tools/cli/dependencies.hpp"
#include "tools/cli/openscad_messages.hpp"
#include "tools/cli/subprocess.hpp"

namespace csgeval::tools {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

bool is_scad_file(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".scad";
}

std::string openscad_program(const CommandLine& cl) {
  return find_on_path(cl.openscad.empty() ? std::string("openscad") : cl.openscad);
}

ScadModel read_through_openscad(const CommandLine& cl, const std::string& input, const std::string& stdin_file,
                                const std::string& display_name) {
  if (input != "-" && access(input.c_str(), R_OK) != 0) {
    (void)parser::parse_file(input);  // its message for a missing or unreadable file
  }
  const std::string openscad = openscad_program(cl);
  if (openscad.empty() || access(openscad.c_str(), X_OK) != 0)
    throw Error(display_name + ": reading a .scad file needs OpenSCAD 2021.01 ('openscad' on PATH, --openscad PATH "
                               "or OPENSCAD=PATH) to convert it to .csg; openscad was not found (install it, or "
                               "convert with `openscad -o MODEL.csg MODEL.scad`)");
  TemporaryFolder tmp;
  const std::string csg = tmp.path + "/model.csg", deps = tmp.path + "/model.deps";
  Subprocess p;
  p.argv = {openscad};
  for (std::string& a : conversion_options(cl)) p.argv.push_back(std::move(a));
  for (const std::string& a : {std::string("-o"), csg, std::string("-d"), deps, input}) p.argv.push_back(a);
  if (input == "-") p.stdin_file = stdin_file;
  OpenscadMessages messages(cl.quiet);
  p.on_output_line = [&messages](const std::string& line) { messages.line(line); };
  const int status = run(p);
  if (cl.hardwarnings && messages.saw_warning())
    throw Error(display_name + ": openscad warned, and --hardwarnings stops at the first warning");
  if (status != 0 || !fs::exists(csg))
    throw Error(display_name + ": openscad could not convert it to .csg (exit status " + std::to_string(status) +
                "; its messages are above)");
  ScadModel model{parser::parse(read_text(csg), display_name + " (converted .csg)"), read_dependency_list(deps)};
  return model;
}

}  // namespace csgeval::tools

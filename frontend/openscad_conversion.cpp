#include "frontend/openscad_conversion.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/diagnostics.hpp"
#include "frontend/subprocess.hpp"
#include "parser/parse.hpp"

namespace csgeval::frontend {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool is_scad_file(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".scad";
}

parser::Ast convert_with_openscad(const OpenscadConversion& c) {
  if (c.input != "-" && access(c.input.c_str(), R_OK) != 0) {
    (void)parser::parse_file(c.input);  // its message for a missing or unreadable file
  }
  const std::string openscad = find_on_path(c.openscad.empty() ? std::string("openscad") : c.openscad);
  if (openscad.empty() || access(openscad.c_str(), X_OK) != 0)
    throw Error(c.display_name + ": reading a .scad file needs OpenSCAD 2021.01 ('openscad' on PATH, --openscad PATH "
                                 "or OPENSCAD=PATH) to convert it to .csg; openscad was not found (install it, or "
                                 "convert with `openscad -o MODEL.csg MODEL.scad`)");
  TemporaryFolder tmp;
  const std::string csg = tmp.path + "/model.csg";
  Subprocess p;
  p.argv = {openscad};
  p.argv.insert(p.argv.end(), c.options.begin(), c.options.end());
  p.argv.insert(p.argv.end(), {"-o", csg});
  if (!c.dependency_file.empty()) p.argv.insert(p.argv.end(), {"-d", c.dependency_file});
  p.argv.push_back(c.input);
  if (c.input == "-") p.stdin_file = c.stdin_file;
  p.on_output_line = c.on_line ? c.on_line : [](const std::string&) {};
  const int status = run(p);
  if (c.after_run) c.after_run();
  if (status != 0 || !fs::exists(csg))
    throw Error(c.display_name + ": openscad could not convert it to .csg (exit status " + std::to_string(status) +
                "; its messages are above)");
  return parser::parse(read_text(csg), c.display_name + " (converted .csg)");
}

}  // namespace csgeval::frontend

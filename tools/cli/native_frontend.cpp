#include "tools/cli/native_frontend.hpp"

#include <charconv>
#include <cstdio>
#include <exception>

#include "engine/io/output_file.hpp"
#include "parser/diagnostics.hpp"
#include "parser/parse.hpp"
#include "scad/scad.hpp"
#include "tools/cli/command_line.hpp"
#include "tools/cli/scad_input.hpp"

namespace csgeval::tools {

const char* const kFrontendHelp =
    "front end options (.scad input):\n"
    "  --frontend=openscad    convert .scad with `openscad -o X.csg` (the default; 6-digit numbers)\n"
    "  --frontend=native      evaluate .scad with csgeval's own OpenSCAD 2021.01 interpreter\n"
    "                         (full-precision numbers; no openscad needed)\n"
    "  --export-csg FILE      also write the evaluated tree as .csg ('-': stdout)\n"
    "  --csg-digits N         0: full precision (default); 6: as OpenSCAD 2021.01 writes .csg\n"
    "  -D NAME=VALUE          (native) set a top-level variable, as openscad -D\n"
    "  -p FILE -P SET         (native) apply the customizer parameter set SET of FILE\n"
    "  --hardwarnings         (native) stop at the first warning\n";

namespace {

bool is_option(std::string_view a, std::string_view name) {
  return a == name || (a.starts_with(name) && a.size() > name.size() && a[name.size()] == '=');
}

std::string value_of(std::vector<std::string_view>& args, std::size_t& i, std::string_view name) {
  const std::string_view a = args[i];
  if (a.size() > name.size() && a[name.size()] == '=') return std::string(a.substr(name.size() + 1));
  if (name.size() == 2 && a.size() > 2) return std::string(a.substr(2));  // -Dx=1
  if (i + 1 == args.size()) throw UsageError{"option " + std::string(name) + " needs a value"};
  args.erase(args.begin() + long(i));
  return std::string(args[i]);
}

}  // namespace

Frontend take_frontend_options(std::vector<std::string_view>& args) {
  Frontend f;
  bool asks_more = false;
  std::vector<std::string> inputs;
  for (std::size_t i = 0; i < args.size();) {
    const std::string_view a = args[i];
    bool taken = true;
    if (is_option(a, "--frontend")) {
      const std::string v = value_of(args, i, "--frontend");
      if (v != "native" && v != "openscad") throw UsageError{"--frontend is native or openscad, not '" + v + "'"};
      f.native = v == "native";
    } else if (is_option(a, "--export-csg")) {
      f.export_csg = value_of(args, i, "--export-csg");
    } else if (is_option(a, "--csg-digits")) {
      const std::string v = value_of(args, i, "--csg-digits");
      if (v != "0" && v != "6") throw UsageError{"--csg-digits is 0 or 6, not '" + v + "'"};
      f.csg_digits = v == "6" ? 6 : 0;
    } else if (a.starts_with("-D")) {
      f.defines.push_back(value_of(args, i, "-D"));
    } else if (a.starts_with("-p") && !a.starts_with("--")) {
      f.parameter_file = value_of(args, i, "-p");
    } else if (a.starts_with("-P")) {
      f.parameter_set = value_of(args, i, "-P");
    } else if (a == "--hardwarnings") {
      f.hard_warnings = true;
    } else {
      taken = false;
      if (a == "-o" || is_option(a, "--output") || a == "--dump-ast" || a == "--stats" || a == "--help" ||
          a == "-h" || a == "--version")
        asks_more = true;
      if (!a.empty() && (a[0] != '-' || a == "-")) inputs.emplace_back(a);
    }
    if (taken) args.erase(args.begin() + long(i));
    else ++i;
  }
  if (!f.native && (!f.defines.empty() || !f.parameter_file.empty() || f.hard_warnings))
    throw UsageError{"-D, -p, -P and --hardwarnings need --frontend=native here"};
  if (f.export_csg && !asks_more && inputs.size() == 1) f.export_only_input = inputs[0];
  return f;
}

parser::Ast read_model(const std::string& input, const Frontend& frontend, bool quiet) {
  // OpenSCAD's .csg export comes from its preview ($preview true), a mesh from its render.
  const bool preview = frontend.export_only_input.has_value();
  if (!is_scad_file(input)) return parser::parse_file(input);
  if (!frontend.native) return parse_scad(input);
  scad::Options options;
  options.defines = frontend.defines;
  options.parameter_file = frontend.parameter_file;
  options.parameter_set = frontend.parameter_set;
  options.hard_warnings = frontend.hard_warnings;
  options.preview = preview;
  if (!quiet) options.on_message = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  return scad::evaluate_file(input, options).ast;
}

void write_exported_csg(const parser::Ast& ast, const Frontend& frontend) {
  io::OutputFile out(*frontend.export_csg);
  const std::string text = scad::write_csg(ast, frontend.csg_digits);
  out.commit([&](std::ostream& o) { o << text; });
}

int export_csg_only(const Frontend& frontend) {
  try {
    write_exported_csg(read_model(*frontend.export_only_input, frontend, false), frontend);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csgeval: %s\n", e.what());
    return 1;
  }
}

}  // namespace csgeval::tools

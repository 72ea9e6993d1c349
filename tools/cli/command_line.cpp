#include "tools/cli/command_line.hpp"

#include <charconv>

namespace csgeval::tools {

const char* const kHelp =
    "usage: csgeval [options] MODEL.csg -o OUTPUT\n"
    "\n"
    "Evaluates an OpenSCAD .csg file (what `openscad -o MODEL.csg MODEL.scad` writes) exactly and\n"
    "writes the resulting solid, closed and without self-intersections. A .scad file is converted\n"
    "to .csg first by `openscad` (OpenSCAD 2021.01), which must then be on PATH.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE      write the result to FILE; '-' writes to stdout (needs --export-format)\n"
    "  --export-format FMT    the output format, else the output's extension decides:\n"
    "                         stl or asciistl (ASCII STL), binstl, off, obj, amf, 3mf for a 3D result,\n"
    "                         svg, dxf for a 2D result\n"
    "  --binary               write STL as binary (float32 coordinates)\n"
    "  --colors               write each face's color() (OFF, AMF): the color of the leaf it lies on\n"
    "  --no-snap              keep exact input coordinates (OpenSCAD snaps every boolean operand to\n"
    "                         a 2^-20 grid; snapping is the default, for compatibility)\n"
    "  --stats                print statistics as one JSON line: seconds per phase, counts, volume,\n"
    "                         area (on stdout, or on stderr when the result goes to stdout);\n"
    "                         with --stats, -o is optional\n"
    "  --threads N            use at most N threads (default: every core)\n"
    "  -q, --quiet            print no warnings and no progress line\n"
    "  --dump-ast             print the parsed tree as canonical .csg text on stdout\n"
    "  --help                 print this help and exit\n"
    "  --version              print the version and exit\n"
    "\n"
    "exit status: 0 success, 1 error (the message is on stderr), 2 bad usage\n";

namespace {

// The value of an option that takes one: `--name VALUE`, `--name=VALUE` or `-o VALUE`.
std::string option_value(std::string_view option, const std::vector<std::string_view>& args, std::size_t& i,
                         const char* what) {
  if (std::size_t eq = args[i].find('='); eq != std::string_view::npos && args[i].starts_with("--"))
    return std::string(args[i].substr(eq + 1));
  if (i + 1 == args.size()) throw UsageError{"option " + std::string(option) + " needs " + what};
  return std::string(args[++i]);
}

bool is(std::string_view arg, std::string_view name) {
  return arg == name || (arg.starts_with(name) && arg.size() > name.size() && arg[name.size()] == '=');
}

}  // namespace

CommandLine parse_command_line(const std::vector<std::string_view>& args) {
  CommandLine cl;
  bool only_files = false;
  std::vector<std::string> inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (only_files || a.empty() || a[0] != '-' || a == "-") {
      inputs.emplace_back(a);
    } else if (a == "--") {
      only_files = true;
    } else if (a == "--help" || a == "-h") {
      cl.help = true;
    } else if (a == "--version") {
      cl.version = true;
    } else if (a == "--dump-ast") {
      cl.dump_ast = true;
    } else if (a == "--stats") {
      cl.stats = true;
    } else if (a == "-q" || a == "--quiet") {
      cl.quiet = true;
    } else if (a == "--binary") {
      cl.binary = true;
    } else if (a == "--colors") {
      cl.colors = true;
    } else if (a == "--no-snap") {
      cl.no_snap = true;
    } else if (a == "-o" || is(a, "--output")) {
      if (cl.output) throw UsageError{"more than one output file"};
      cl.output = option_value("-o", args, i, "a file name");
      if (cl.output->empty()) throw UsageError{"empty output file name"};
    } else if (is(a, "--export-format")) {
      const std::string name = option_value("--export-format", args, i, "a format name");
      cl.format = io::format_from_name(name);
      if (!cl.format) throw UsageError{"unknown export format '" + name + "'"};
    } else if (is(a, "--threads")) {
      const std::string n = option_value("--threads", args, i, "a number");
      const auto r = std::from_chars(n.data(), n.data() + n.size(), cl.threads);
      if (r.ec != std::errc() || r.ptr != n.data() + n.size() || cl.threads < 1)
        throw UsageError{"--threads needs a positive number, not '" + n + "'"};
    } else {
      throw UsageError{"unknown option '" + std::string(a) + "'"};
    }
  }
  if (cl.help || cl.version) return cl;
  if (inputs.empty()) throw UsageError{"no input file"};
  if (inputs.size() > 1) throw UsageError{"more than one input file ('" + inputs[1] + "')"};
  cl.input = inputs[0];
  if (!cl.output && !cl.dump_ast && !cl.stats) throw UsageError{"no output file (-o FILE)"};
  if (cl.output) {
    if (!cl.format) {
      if (*cl.output == "-") throw UsageError{"writing to stdout needs --export-format"};
      cl.format = io::format_from_path(*cl.output);
      if (!cl.format)
        throw UsageError{"cannot tell the format of '" + *cl.output + "': use a known extension or --export-format"};
    }
    if (cl.binary) {
      if (*cl.format != io::Format::kAsciiStl && *cl.format != io::Format::kBinaryStl)
        throw UsageError{"--binary applies to STL output only"};
      cl.format = io::Format::kBinaryStl;
    }
    if (cl.colors && *cl.format != io::Format::kOff && *cl.format != io::Format::kAmf)
      throw UsageError{"--colors applies to OFF and AMF output only"};
    if (*cl.output == "-" && cl.dump_ast) throw UsageError{"--dump-ast and -o - both write to stdout"};
  }
  return cl;
}

}  // namespace csgeval::tools

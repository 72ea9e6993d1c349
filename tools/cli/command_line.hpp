// csgeval's command line: OpenSCAD 2021.01's (as `openscad --help` lists it, parsed as its
// boost::program_options parser does: `-o F`, `-oF`, `--o F`, `--o=F`, any order) plus csgeval's
// own options.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/format.hpp"

namespace csgeval::tools {

// One -o: the file ("-" is stdout) and, when csgeval writes that format itself, the format;
// nullopt for the formats only openscad makes (png, echo, csg, ast, term, pdf, nef3, nefdbg).
struct Output {
  std::string file;
  std::optional<io::Format> format;
  std::string openscad_format;  // OpenSCAD's name of the format ("png"), "" when unknown
};

struct CommandLine {
  bool help = false, version = false, info = false, dump_ast = false;
  bool stats = false, quiet = false, binary = false, no_snap = false, colors = false;
  bool hardwarnings = false;  // exit 1 at the first warning (openscad's, then csgeval's)
  bool check_parameter_ranges = false;  // --check-parameter-ranges=true
  bool check_parameters = true;         // --check-parameters=false: user modules take unknown arguments silently
  bool strict = false;        // OpenSCAD's soft failures (a warning, the node empty) are errors
  int threads = 0;            // 0 = every core
  double max_memory = 0;      // --max-memory, in bytes; 0 = the machine's memory
  std::string input;          // "-" is stdin
  std::vector<Output> outputs;
  std::optional<std::string> export_format;  // --export-format, as given
  std::vector<std::string> defines;          // -D var=val, in order
  std::string parameter_file, parameter_set;  // -p, -P
  std::optional<std::string> deps_file, make_command;  // -d, -m
  bool animate = false;  // --animate N: openscad makes the frames, the whole run is handed to it
  // The OpenSCAD options as given (everything but -o, the input and csgeval's own options), to
  // hand to openscad for the outputs it makes and for the .scad conversion.
  struct OpenscadOption {
    std::string name;  // "D", "camera", "render"
    std::optional<std::string> value;
  };
  std::vector<OpenscadOption> openscad_options;
  std::vector<std::string> notices;  // OpenSCAD's DEPRECATED messages about the options used
  std::string openscad;  // --openscad PATH (else $OPENSCAD, else `openscad` on PATH)
  // The .scad front end: csgeval's own OpenSCAD 2021.01 interpreter (scad/, the default) or, with
  // --frontend=openscad, openscad's conversion to .csg.
  bool native_frontend = true;
  std::optional<std::string> export_csg;  // --export-csg FILE ('-': stdout): the evaluated tree as .csg
  int csg_digits = 0;  // --csg-digits: 0 full precision, 6 as OpenSCAD 2021.01 writes .csg
};

// Bad usage: the CLI prints it with a pointer to --help and exits 2.
struct UsageError {
  std::string message;
};

extern const char* const kHelp;

// Throws UsageError.
CommandLine parse_command_line(const std::vector<std::string_view>& args);

// The OpenSCAD options as arguments ("-D" "w=3", "--render=cgal"), leaving out those named in
// `except`.
std::vector<std::string> openscad_arguments(const CommandLine& cl, const std::vector<std::string_view>& except);

}  // namespace csgeval::tools

// csgeval's command line, in OpenSCAD's conventions where they overlap (-o, --export-format and
// its names, "-" for stdout).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/format.hpp"

namespace csgeval::tools {

struct CommandLine {
  bool help = false, version = false, dump_ast = false;
  bool stats = false, quiet = false, binary = false, no_snap = false, colors = false;
  int threads = 0;  // 0 = every core
  std::string input;
  std::optional<std::string> output;
  std::optional<io::Format> format;  // from --export-format, else from the output's extension
};

// Bad usage: the CLI prints it with a pointer to --help and exits 2.
struct UsageError {
  std::string message;
};

extern const char* const kHelp;

// Throws UsageError.
CommandLine parse_command_line(const std::vector<std::string_view>& args);

}  // namespace csgeval::tools

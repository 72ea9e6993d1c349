// Running another program (openscad, a -m make command) without a shell: its arguments exactly
// as given, its messages read line by line or passed straight through.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace csgeval::tools {

struct Subprocess {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::string stdin_file = "/dev/null";
  // Called with each line (without its newline) the program writes to stdout or stderr; when
  // empty, both are the caller's own.
  std::function<void(const std::string&)> on_output_line{};
};

// The program's exit status (128 + N when killed by signal N); throws csgeval::Error when it
// cannot be started.
int run(const Subprocess& p);

// The full path of `program` on PATH ("" when absent); a name with a '/' is returned as it is.
std::string find_on_path(const std::string& program);

// A private temporary folder, removed with everything in it when done.
struct TemporaryFolder {
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  std::string path;
};

}  // namespace csgeval::tools

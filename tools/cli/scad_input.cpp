#include "tools/cli/scad_input.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "parser/diagnostics.hpp"
#include "parser/parse.hpp"

extern char** environ;

namespace csgeval::tools {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The last `n` lines of a program's output, for an error message.
std::string tail(const std::string& text, size_t n) {
  size_t pos = text.size();
  while (pos > 0 && (text[pos - 1] == '\n' || text[pos - 1] == '\r')) --pos;
  const size_t end = pos;
  for (size_t lines = 0; pos > 0 && lines < n; --pos)
    if (text[pos - 1] == '\n' && ++lines == n) break;
  return text.substr(pos, end - pos);
}

// A private temporary folder, removed when done.
struct TemporaryFolder {
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "csgeval-scad-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw Error("cannot create a temporary folder for openscad's output");
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

}  // namespace

bool is_scad_file(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".scad";
}

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate.string();
  }
  return "";
}

parser::Ast parse_scad(const std::string& path) {
  if (access(path.c_str(), R_OK) != 0) return parser::parse_file(path);  // its message for a missing file
  const std::string openscad = find_on_path("openscad");
  if (openscad.empty())
    throw Error(path + ": reading a .scad file needs OpenSCAD 2021.01 ('openscad' on PATH) to convert it to .csg; "
                       "openscad was not found (install it, or convert with `openscad -o MODEL.csg MODEL.scad`)");
  TemporaryFolder tmp;
  const std::string csg = (tmp.path / "model.csg").string();
  const std::string log = (tmp.path / "openscad.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args = {openscad, "-o", csg, path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, openscad.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw Error(path + ": cannot run '" + openscad + "'");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(csg);
  if (!ok)
    throw Error(path + ": openscad could not convert it to .csg (" +
                (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                "):\n" + tail(read_text(log), 5));
  parser::Ast ast = parser::parse(read_text(csg), path);
  return ast;
}

}  // namespace csgeval::tools

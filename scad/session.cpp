#include "scad/session.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "base/diagnostics.hpp"
#include "scad/library_paths.hpp"

namespace csgeval::scad {

Session::Session(const Options& o) : options(o) {
  library_folders = o.library_folders.empty() ? default_library_folders() : o.library_folders;
  for (const std::string& define : o.defines) command_line_text += define + ";\n";
  messages.set_hard_warnings(o.hard_warnings);
  messages.set_sink(o.on_message);
}

void Session::depend(const std::string& path) {
  if (!depended_.insert(path).second) return;
  dependencies.push_back(path);
  if (options.on_dependency) options.on_dependency(path);
}

std::string Session::read_file(const std::string& path) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path + ": cannot read the file: " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
  if (std::ferror(file.get())) throw Error(path + ": cannot read the file: " + std::strerror(errno));
  return text;
}

std::string Session::program_text(const std::string& path) const {
  return read_file(path) + "\n\x03\n" + command_line_text;
}

}  // namespace csgeval::scad

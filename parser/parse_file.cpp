#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "parser/parse.hpp"

namespace csgeval::parser {
namespace {

std::string read_error(const std::string& path, int error_number) {
  return path + ": cannot read the file: " + std::strerror(error_number);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string read_whole_file(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(read_error(path, errno));
  std::string text;
  char buffer[1 << 16];
  while (true) {
    std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get());
    text.append(buffer, n);
    if (n < sizeof buffer) break;
  }
  if (std::ferror(file.get())) throw Error(read_error(path, errno));
  return text;
}

}  // namespace

Ast parse_file(const std::string& path) { return parse(read_whole_file(path), path); }

}  // namespace csgeval::parser

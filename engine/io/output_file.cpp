#include "engine/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "base/diagnostics.hpp"

namespace csgeval::io {

namespace fs = std::filesystem;

namespace {

Error cannot_write(const std::string& path, const std::string& why) {
  return Error("cannot write '" + path + "': " + why);
}

}  // namespace

OutputFile::OutputFile(std::string path, const std::function<void(const std::string&)>& before_creating)
    : path_(std::move(path)) {
  if (path_ == "-") return;
  const fs::path target(path_);
  if (fs::is_directory(target)) throw cannot_write(path_, "it is a directory");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A name of this process' own (mkstemp's would be known only once the file exists), created
  // exclusively; a name left by an earlier process of the same id is passed over.
  for (unsigned n = 0;; ++n) {
    std::string name = ".";  // (appended piecewise: GCC 12 warns falsely on "." + string)
    name.append(target.filename().string()).append(".csgeval-").append(std::to_string(getpid()));
    name.append("-").append(std::to_string(n));
    const std::string candidate = (dir / name).string();
    if (before_creating) before_creating(candidate);
    const int fd = open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);  // 0666 & ~umask
    if (fd >= 0) {
      close(fd);
      temporary_ = candidate;
      return;
    }
    const int error = errno;
    if (error != EEXIST || n == 1000) {
      if (before_creating) before_creating("");
      throw cannot_write(path_, std::strerror(error));
    }
  }
}

OutputFile::~OutputFile() {
  if (!committed_ && !temporary_.empty()) std::remove(temporary_.c_str());
}

void OutputFile::commit(const std::function<void(std::ostream&)>& write) {
  if (temporary_.empty()) {
    // stdout: buffered, so that a failure prints nothing.
    std::ostringstream buffer(std::ios::out | std::ios::binary);
    write(buffer);
    const std::string s = std::move(buffer).str();
    if (std::fwrite(s.data(), 1, s.size(), stdout) != s.size() || std::fflush(stdout) != 0)
      throw cannot_write("stdout", std::strerror(errno));
    committed_ = true;
    return;
  }
  {
    std::ofstream out(temporary_, std::ios::out | std::ios::binary | std::ios::trunc);
    if (!out) throw cannot_write(path_, std::strerror(errno));
    write(out);
    out.flush();
    if (!out) throw cannot_write(path_, "write error (disk full?)");
  }
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec) throw cannot_write(path_, ec.message());
  committed_ = true;
}

}  // namespace csgeval::io

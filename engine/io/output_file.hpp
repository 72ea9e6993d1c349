// An output file written atomically (DESIGN.md, io): the content goes to a temporary file beside
// the target, renamed over it only once everything is written, so a failure (or a kill) never
// leaves a partial file under the target's name. "-" is stdout, written only at commit().
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace csgeval::io {

class OutputFile {
 public:
  // Creates the temporary file at once, so that an unwritable target fails before any work.
  // Throws csgeval::Error "cannot write 'PATH': reason". `before_creating` gets the temporary's
  // name before the file exists (a signal handler that unlinks it then never misses a file
  // that exists: a kill once the file is seen leaves nothing).
  explicit OutputFile(std::string path, const std::function<void(const std::string&)>& before_creating = {});
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Writes the content (`write` gets a seekable binary stream) and renames it into place.
  void commit(const std::function<void(std::ostream&)>& write);

  const std::string& path() const { return path_; }
  // The temporary file's name ("" for stdout): a signal handler may unlink it.
  const std::string& temporary() const { return temporary_; }

 private:
  std::string path_, temporary_;
  bool committed_ = false;
};

}  // namespace csgeval::io

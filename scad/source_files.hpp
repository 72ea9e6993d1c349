// The files of a session (the main file, included and used files) and how OpenSCAD names them in
// messages: "in file " + the path relative to the document folder + ", line N".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace csgeval::scad {

class SourceFiles {
 public:
  // Registers a file by its absolute path (as OpenSCAD stores it) and returns its index; a path
  // registered before gets its old index.
  uint32_t add(const std::string& absolute_path);
  const std::string& path(uint32_t file) const { return paths_.at(file); }
  std::size_t size() const { return paths_.size(); }

  // boostfs_uncomplete (boost-utils.cc): `path` relative to the folder `base`, "./" when equal.
  static std::string relative(const std::string& path, const std::string& base);

 private:
  std::vector<std::string> paths_;
};

}  // namespace csgeval::scad

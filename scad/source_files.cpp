#include "scad/source_files.hpp"

#include <filesystem>

namespace csgeval::scad {

namespace fs = std::filesystem;

uint32_t SourceFiles::add(const std::string& absolute_path) {
  for (std::size_t i = 0; i < paths_.size(); ++i)
    if (paths_[i] == absolute_path) return uint32_t(i);
  paths_.push_back(absolute_path);
  return uint32_t(paths_.size() - 1);
}

namespace {

// boostfs_normalize: the existing part of the path made canonical, then '.' and '..' removed.
fs::path normalized(const fs::path& p) {
  std::error_code ec;
  fs::path result = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : result;
}

}  // namespace

std::string SourceFiles::relative(const std::string& path, const std::string& base) {
  if (path == base) return "./";
  // An empty base is the current folder (boost's absolute("")).
  const fs::path p = normalized(path), b = normalized(base.empty() ? fs::current_path().string() : base);
  auto pi = p.begin(), bi = b.begin();
  while (pi != p.end() && bi != b.end() && *pi == *bi) ++pi, ++bi;
  std::string out;
  for (; bi != b.end(); ++bi) {
    if (*bi == "." || bi->empty() || *bi == "/") continue;
    out += "../";
  }
  std::string rest;
  for (; pi != p.end(); ++pi) {
    if (*pi == "." || pi->empty()) continue;
    if (!rest.empty()) rest += '/';
    rest += pi->string();
  }
  return out + rest;
}

}  // namespace csgeval::scad

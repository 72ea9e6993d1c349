#include "scad/library_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace csgeval::scad {

namespace fs = std::filesystem;

std::vector<std::string> default_library_folders() {
  std::vector<std::string> folders;
  if (const char* paths = std::getenv("OPENSCADPATH")) {
    std::string all(paths);
    std::size_t start = 0;
    while (true) {
      const std::size_t colon = all.find(':', start);
      const std::string entry = all.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      folders.push_back(fs::absolute(fs::path(entry)).generic_string());
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  if (const char* home = std::getenv("HOME")) {
    std::error_code ec;
    const fs::path share = fs::path(home) / ".local" / "share";
    if (fs::exists(share, ec)) folders.push_back((fs::canonical(share, ec) / "OpenSCAD" / "libraries").string());
  }
  folders.push_back("/usr/share/openscad/libraries");
  return folders;
}

namespace {

bool valid(const fs::path& p, const std::vector<std::string>* open) {
  std::error_code ec;
  if (p.empty() || !p.has_parent_path() || !fs::exists(p, ec) || fs::is_directory(p, ec)) return false;
  if (open)
    for (const std::string& s : *open)
      if (s == p.generic_string()) return false;
  return true;
}

}  // namespace

std::string find_valid_path(const std::string& folder, const std::string& local_path,
                            const std::vector<std::string>& library_folders, const std::vector<std::string>* open) {
  std::error_code ec;
  const fs::path local(local_path);
  if (local.is_absolute()) {
    if (valid(local, open)) return fs::canonical(local, ec).generic_string();
    return "";
  }
  fs::path full = fs::path(folder) / local;
  if (fs::exists(full, ec)) full = fs::canonical(full, ec);
  if (valid(full, open)) return full.generic_string();
  for (const std::string& dir : library_folders) {
    const fs::path candidate = fs::path(dir) / local;
    if (fs::exists(candidate, ec) && !fs::is_directory(candidate, ec) && valid(candidate, open))
      return candidate.generic_string();
  }
  return "";
}

}  // namespace csgeval::scad

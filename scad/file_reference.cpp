#include "scad/file_reference.hpp"

#include <sys/stat.h>

#include <filesystem>

namespace csgeval::scad {

namespace fs = std::filesystem;

std::string lookup_file(Interpreter& in, const std::string& name, const std::string& folder) {
  if (name.empty() || fs::path(name).is_absolute()) return name;
  std::error_code ec;
  const fs::path primary = folder.empty() ? fs::path() : fs::absolute(fs::path(folder) / name, ec);
  const fs::path fallback = fs::absolute(fs::path(in.session.main_folder) / name, ec);
  if (!fs::exists(primary, ec) && fs::exists(fallback, ec)) {
    in.message(MessageGroup::kDeprecated, Location{}, nullptr,
               "Imported file (" + name +
                   ") found in document root instead of relative to the importing module. This behavior is deprecated");
    return fallback.string();
  }
  return primary.string();
}

std::string document_relative(const Interpreter& in, const std::string& path) {
  if (path.empty()) return path;
  return SourceFiles::relative(path, in.session.main_folder);
}

double file_timestamp(const std::string& path) {
  struct stat st;
  if (path.empty() || stat(path.c_str(), &st) != 0) return 0;
  return double(st.st_mtime);
}

}  // namespace csgeval::scad

// Where OpenSCAD 2021.01 finds included and used files (parsersettings.cc): relative to the file's
// folder first, then in each library folder: the OPENSCADPATH entries, the user's library folder
// ($HOME/.local/share/OpenSCAD/libraries) and the installed one (/usr/share/openscad/libraries).
#pragma once

#include <string>
#include <vector>

namespace csgeval::scad {

// The library folders in search order, from the environment.
std::vector<std::string> default_library_folders();

// find_valid_path: the absolute path of an existing regular file, "" when there is none; a file
// listed in `open` (being included) is not valid (no circular includes).
std::string find_valid_path(const std::string& folder, const std::string& local_path,
                            const std::vector<std::string>& library_folders, const std::vector<std::string>* open);

}  // namespace csgeval::scad

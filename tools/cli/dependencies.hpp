// Make dependencies as OpenSCAD 2021.01 writes them (-d, handle_dep.cc) and runs them (-m): the
// model and every file it reads, written as `OUTPUT: \` then one `\tFILE \` line per file
// (spaces escaped with a backslash).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "parser/ast.hpp"

namespace csgeval::tools {

// The files of a dependency file openscad wrote (its target left out), unescaped.
std::vector<std::string> read_dependency_list(const std::string& path);

// The files a .csg model reads: import(), surface() and the extrusions' file=, each as
// OpenSCAD's lookup_file makes it (absolute: the model's folder joined with the name).
std::vector<std::string> files_read_by(const parser::Ast& ast, const std::filesystem::path& folder);

// Throws csgeval::Error when the file cannot be written.
void write_dependency_file(const std::string& path, const std::string& target, const std::vector<std::string>& files);

// OpenSCAD's -m: `MAKE 'FILE'` through the shell for each missing file, before evaluation.
void make_missing(const std::string& make_command, const std::vector<std::string>& files);

}  // namespace csgeval::tools

// Files named by import(), surface() and the deprecated file parameter of the extrusions
// (fileutils.cc: lookup_file), and how the .csg names them: relative to the document folder, with
// the file's modification time.
#pragma once

#include <string>

#include "scad/interpreter.hpp"

namespace csgeval::scad {

// lookup_file: `name` relative to the instantiation's folder, else (deprecated) the document's.
std::string lookup_file(Interpreter& in, const std::string& name, const std::string& folder);
// Filename's operator<<: the path relative to the document folder ("" stays "").
std::string document_relative(const Interpreter& in, const std::string& path);
// fs::last_write_time in seconds, 0 for a missing file.
double file_timestamp(const std::string& path);

}  // namespace csgeval::scad

// What one evaluation of a .scad file shares: the names, the files, the messages, the options and
// the libraries it has parsed (OpenSCAD's ModuleCache).
#pragma once

#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "scad/messages.hpp"
#include "scad/scad.hpp"
#include "scad/source_files.hpp"
#include "scad/symbols.hpp"
#include "scad/syntax.hpp"

namespace csgeval::scad {

class Session {
 public:
  explicit Session(const Options& options);

  Options options;
  Symbols symbols;
  SourceFiles files;
  Messages messages{files};
  std::vector<std::string> library_folders;
  std::string main_path;    // absolute, as OpenSCAD keeps it
  std::string main_folder;  // the document path: messages name files relative to it
  std::string command_line_text;  // the -D assignments, each "name=value;\n"

  // Where the main file's parse stopped (the file, flex's line, the token's column).
  Location syntax_error;
  std::string syntax_error_text;

  // Used libraries by absolute path; null when the file did not parse.
  std::unordered_map<std::string, std::unique_ptr<FileModule>> libraries;

  // handle_dep: records a file the model reads (once; Options::on_dependency is told).
  void depend(const std::string& path);
  std::vector<std::string> dependencies;

  // The file's bytes; throws csgeval::Error when it cannot be read.
  static std::string read_file(const std::string& path);
  // A file's text as OpenSCAD parses it: its bytes, "\n\x03\n", then the -D assignments.
  std::string program_text(const std::string& path) const;

 private:
  std::set<std::string> depended_;
};

}  // namespace csgeval::scad

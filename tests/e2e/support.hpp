// Helpers of the end-to-end tests: a private temporary folder, running a program with its exit
// status and output, evaluating .csg text with the library, and OpenSCAD's result for comparison.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "engine/model/evaluate_model.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::e2e {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir();
  ~TempDir();
  const fs::path& path() const { return path_; }
  fs::path file(const std::string& name, const std::string& contents) const;

 private:
  fs::path path_;
};

std::string slurp(const fs::path& p);

struct Outcome {
  int exit_code = -1;  // -1: killed by a signal
  std::string out, err;
};
// Runs `command` (a shell command line) in `dir`, capturing stdout and stderr.
Outcome run_command(const std::string& command, const fs::path& dir);

// The files in `dir` (names), sorted: what a failed run may have left behind.
std::vector<std::string> files_in(const fs::path& dir);

struct Evaluated {
  compile::Model model;
  Warnings warnings;
  compile::ModelStats stats;
  bool warned(const std::string& needle) const;
};
// Parses and evaluates `csg` (imports relative to `folder`).
Evaluated evaluate_text(const std::string& csg, const compile::ModelOptions& options = {},
                        const fs::path& folder = fs::temp_directory_path());

// OpenSCAD 2021.01's result for `csg` through CGAL (the text is wrapped in an intersection with a
// 10^7 cube, as the corpus references are), read back from its binary STL. Empty when openscad
// fails or is not on PATH (`log` receives its output).
TriangleMesh openscad_result(const std::string& csg, const fs::path& dir, std::string* log = nullptr);
bool have_openscad();

}  // namespace csgeval::e2e

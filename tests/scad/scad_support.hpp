// Helpers for the .scad front end's tests: evaluating text or files with scad::evaluate_file,
// and running the reference `openscad` on the same input.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scad/scad.hpp"

namespace csgeval::scad::testing {

struct ScadRun {
  std::string csg;       // write_csg(ast, 6), or "" after a syntax error
  std::string messages;  // the message lines, each followed by '\n'
  bool parsed = true;
};

// Evaluates `file` from its folder (as `openscad -o x.csg file` run there), $preview true.
ScadRun run_native(const std::filesystem::path& file, Options options = {});
// Writes `text` to a fresh temporary folder as t.scad (plus `extra` files) and evaluates it.
ScadRun run_text(const std::string& text, Options options = {},
             const std::vector<std::pair<std::string, std::string>>& extra = {});
// `openscad -o x.csg file` from the file's folder; nullopt when openscad is not on PATH.
std::optional<ScadRun> run_openscad(const std::filesystem::path& file, const std::vector<std::string>& arguments = {});
bool have_openscad();

std::string read_text(const std::filesystem::path& p);

}  // namespace csgeval::scad::testing

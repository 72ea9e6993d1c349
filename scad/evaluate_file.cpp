// scad::evaluate_file: OpenSCAD 2021.01's openscad.cc steps for `-o model.csg`: parse the main
// file (with the -D assignments after it), apply a parameter set, parse the used libraries,
// evaluate, keep the `!` root if there is one.
#include <filesystem>

#include "parser/diagnostics.hpp"
#include "scad/customizer.hpp"
#include "scad/interpreter.hpp"
#include "scad/library_paths.hpp"
#include "scad/parser.hpp"
#include "scad/result_tree.hpp"
#include "scad/scad.hpp"
#include "scad/session.hpp"

namespace csgeval::scad {

namespace fs = std::filesystem;

namespace {

// FileModule::handleDependencies with ModuleCache::evaluate: each used library parsed once
// (a library that does not parse stays unusable), then the libraries it uses.
void load_libraries(Session& session, FileModule& module) {
  for (std::string& path : module.used_libraries) {
    if (!fs::path(path).is_absolute()) {
      const std::string found = find_valid_path(module.folder, path, session.library_folders, nullptr);
      if (found.empty()) continue;
      path = found;
    }
    if (session.libraries.count(path)) continue;
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    std::string text;
    try {
      text = session.program_text(path);
    } catch (const Error&) {
      session.messages.log(MessageGroup::kWarning, Location{}, "", "Can't open library file '" + path + "'\n");
      continue;
    }
    auto& slot = session.libraries[path];
    slot = parse_program(session, path, std::move(text), session.main_path);
    if (slot) load_libraries(session, *slot);
  }
}

}  // namespace

Result evaluate_file(const std::string& path, const Options& options) {
  Session session(options);
  session.main_path = fs::absolute(fs::path(path)).string();
  session.main_folder = fs::path(session.main_path).parent_path().string();
  std::string text = session.program_text(session.main_path);
  std::unique_ptr<FileModule> main = parse_program(session, session.main_path, std::move(text), session.main_path);
  if (!main) {
    session.messages.log(MessageGroup::kPlain, Location{}, "", "Can't parse file '" + path + "'!\n");
    throw Error(path + ": " + "Parser error: syntax error (see the messages above)");
  }
  if (!options.parameter_file.empty() && !options.parameter_set.empty())
    apply_parameter_set(session, *main, options.parameter_file, options.parameter_set);
  load_libraries(session, *main);
  Interpreter interpreter(session);
  NodeList nodes = interpreter.run(*main);
  Result result;
  result.ast = to_ast(session, root_of(session, std::move(nodes)), path);
  result.messages = session.messages.lines();
  return result;
}

}  // namespace csgeval::scad

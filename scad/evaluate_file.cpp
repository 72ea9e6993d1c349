// scad::evaluate_file: OpenSCAD 2021.01's openscad.cc steps for `-o model.csg`: parse the main
// file (with the -D assignments after it), apply a parameter set, parse the used libraries,
// evaluate, keep the `!` root if there is one.
#include <pthread.h>

#include <exception>
#include <filesystem>

#include "base/diagnostics.hpp"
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

// `text` is the main program's text (nullptr: read the file `path`; else `path` only names it,
// as "<stdin>", in the current folder).
Result evaluate_on_this_thread(const std::string& path, const std::string* text, const Options& options) {
  Session session(options);
  session.main_path = fs::absolute(fs::path(path)).string();
  session.main_folder = fs::path(session.main_path).parent_path().string();
  // openscad.cc: the main file is a dependency as the command line names it; stdin is none.
  if (!text) session.depend(path);
  std::string program =
      text ? *text + "\n\x03\n" + session.command_line_text : session.program_text(session.main_path);
  std::unique_ptr<FileModule> main = parse_program(session, session.main_path, std::move(program), session.main_path);
  if (!main) {
    session.messages.log(MessageGroup::kPlain, Location{}, "", "Can't parse file '" + path + "'!\n");
    const Location at = session.syntax_error;
    const std::string file = at.none() ? path : SourceFiles::relative(session.files.path(at.file), "");
    throw located_error(file, parser::SourceLocation{at.line, at.column}, session.syntax_error_text);
  }
  if (!options.parameter_file.empty() && !options.parameter_set.empty())
    apply_parameter_set(session, *main, options.parameter_file, options.parameter_set);
  load_libraries(session, *main);
  Interpreter interpreter(session);
  NodeList nodes = interpreter.run(*main);
  Result result;
  result.ast = to_ast(session, root_of(session, std::move(nodes)), path);
  result.messages = session.messages.lines();
  result.dependencies = session.dependencies;
  return result;
}

// Deep recursion in a program is deep recursion here too: the evaluation runs on a thread with a
// stack far larger than OpenSCAD's 8 MiB, so that OpenSCAD's recursion limit (estimated, see
// Interpreter::stack_exhausted) is reached first, whoever calls.
constexpr std::size_t kStackBytes = std::size_t(1) << 30;

struct Job {
  const std::string* path;
  const std::string* text;
  const Options* options;
  Result result;
  std::exception_ptr error;
};

// Runs the evaluation on a thread with kStackBytes of stack (on this one when none can be made).
Result evaluate_on_a_large_stack(const std::string& path, const std::string* text, const Options& options) {
  Job job{&path, text, &options, {}, nullptr};
  auto body = [](void* p) -> void* {
    Job* j = static_cast<Job*>(p);
    try {
      j->result = evaluate_on_this_thread(*j->path, j->text, *j->options);
    } catch (const std::bad_alloc&) {
      j->error = std::make_exception_ptr(Error(*j->path + ": out of memory while evaluating it"));
    } catch (...) {
      j->error = std::current_exception();
    }
    return nullptr;
  };
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kStackBytes);
  pthread_t thread;
  const bool started = pthread_create(&thread, &attr, body, &job) == 0;
  pthread_attr_destroy(&attr);
  if (started) pthread_join(thread, nullptr);
  else body(&job);
  if (job.error) std::rethrow_exception(job.error);
  return std::move(job.result);
}

}  // namespace

Result evaluate_file(const std::string& path, const Options& options) {
  return evaluate_on_a_large_stack(path, nullptr, options);
}

Result evaluate_text(const std::string& name, std::string text, const Options& options) {
  return evaluate_on_a_large_stack(name, &text, options);
}

}  // namespace csgeval::scad

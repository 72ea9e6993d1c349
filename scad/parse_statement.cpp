// Statements, scopes and definitions (parser.y: input, statement, child_statement,
// module_instantiation, handle_assignment).
#include <filesystem>
#include <utility>

#include "scad/library_paths.hpp"
#include "scad/parser.hpp"
#include "scad/parser_state.hpp"
#include "scad/session.hpp"

namespace csgeval::scad {

namespace fs = std::filesystem;

ProgramParser::ProgramParser(Session& session, const std::string& path, std::string text, const std::string& main_path)
    : session_(session), path_(path), main_path_(main_path), file_(session.files.add(path)),
      lexer_(session.files, file_, std::move(text),
             LexerCallbacks{
                 [&session](const std::string& folder, const std::string& local, const std::vector<std::string>& open) {
                   return find_valid_path(folder, local, session.library_folders, &open);
                 },
                 [&session](const std::string& p) {
                   session.depend(p);  // lexer.l's includefile: handle_dep before it opens the file
                   return Session::read_file(p);
                 },
                 [&session](const std::string& local) {
                   session.messages.log(MessageGroup::kWarning, Location{}, "",
                                        "Can't open include file '" + local + "'.");
                 },
                 [&session](const std::string& what, uint32_t file, uint32_t line) {
                   session.messages.log(MessageGroup::kError, Location{file, line, 0}, "", "Parser error: " + what);
                   if (session.syntax_error_text.empty()) {
                     session.syntax_error = Location{file, line, 0};
                     session.syntax_error_text = "Parser error: " + what;
                   }
                 }}) {}

const Lexeme& ProgramParser::look(std::size_t k) {
  while (ahead_.size() <= k) ahead_.push_back(lexer_.next());
  return ahead_[k];
}

Lexeme ProgramParser::take() {
  look();
  Lexeme t = std::move(ahead_.front());
  ahead_.pop_front();
  return t;
}

void ProgramParser::expect(int token) {
  if (!at(token)) syntax_error();
  take();
}

ProgramParser::Nesting::Nesting(ProgramParser& p, uint32_t states) : p_(p), states_(states) {
  p.depth_ += states;
  if (p.depth_ <= 20000) return;
  const Lexeme& t = p.look();
  p.stop(Location{t.location.file, t.error_line, t.location.column}, "memory exhausted");
}

void ProgramParser::syntax_error() {
  const Lexeme& t = look();
  stop(Location{t.location.file, t.error_line, t.location.column}, "syntax error");
}

// yyerror: the file being read and yylineno, named relative to the current folder.
void ProgramParser::stop(Location where, const std::string& what) {
  session_.messages.log(MessageGroup::kError, where, "", "Parser error: " + what);
  if (session_.syntax_error_text.empty()) {
    session_.syntax_error = where;
    session_.syntax_error_text = "Parser error: " + what;
  }
  throw SyntaxErrorStop{};
}

std::unique_ptr<FileModule> ProgramParser::run() {
  auto module = std::make_unique<FileModule>();
  module->file = file_;
  module->folder = fs::path(path_).parent_path().generic_string();
  module_ = module.get();
  scopes_.push_back(&module->scope);
  try {
    while (!at(kEnd)) {
      if (at(kUse)) {
        use_statement(take());
      } else {
        statement();
      }
    }
  } catch (const SyntaxErrorStop&) {
    return nullptr;
  } catch (const HardWarning&) {
    // parse(): a warning under --hardwarnings stops the parser with this message.
    try {
      stop(Location{lexer_.current_file(), look().error_line, 0}, "stop on first warning");
    } catch (const SyntaxErrorStop&) {
    }
    return nullptr;
  }
  return module;
}

// FileModule::registerUse: the latest use goes first; a library used twice moves to the front.
void ProgramParser::use_statement(const Lexeme& use) {
  const std::string folder = fs::path(session_.files.path(lexer_.current_file())).parent_path().generic_string();
  std::string full = find_valid_path(folder, use.text, session_.library_folders, nullptr);
  if (full.empty()) {
    session_.messages.log(MessageGroup::kWarning, Location{}, "", "Can't open library '" + use.text + "'.");
    full = use.text;
  } else {
    session_.depend(full);  // lexer.l: a use<> found is a dependency (a font too)
  }
  const std::string extension = fs::path(full).extension().string();
  if (extension == ".ttf" || extension == ".otf" || extension == ".TTF" || extension == ".OTF") return;
  auto& used = module_->used_libraries;
  for (auto it = used.begin(); it != used.end(); ++it)
    if (*it == full) {
      used.erase(it);
      break;
    }
  used.insert(used.begin(), full);
}

void ProgramParser::statement() {
  switch (look().token) {
    case ';': take(); return;
    case '{': {
      const Nesting nesting(*this, 1);
      take();
      while (!at('}')) statement();  // inner_input: the enclosing scope's statements
      take();
      return;
    }
    case kModule: return module_definition();
    case kFunction: return function_definition();
    case kEot:
      take();
      file_ended_ = true;
      return;
    case kIdentifier:
      if (look(1).token == '=') return assignment();
      break;
    default: break;
  }
  if (auto inst = module_instantiation()) scopes_.back()->children.push_back(std::move(inst));
}

void ProgramParser::child_statement() {
  if (at(';')) {
    take();
  } else if (at('{')) {
    take();
    child_statements_until_brace();
  } else if (auto inst = module_instantiation()) {
    scopes_.back()->children.push_back(std::move(inst));
  }
}

void ProgramParser::child_statements_until_brace() {
  while (!at('}')) {
    if (at(kIdentifier) && look(1).token == '=') assignment();
    else child_statement();
  }
  take();
}

// Null for an instantiation disabled with '*' (the parser drops it).
std::unique_ptr<Instantiation> ProgramParser::module_instantiation() {
  const Nesting nesting(*this, 2);  // bison keeps about two states per nested instantiation
  const int t = look().token;
  if (t == '!' || t == '#' || t == '%' || t == '*') {
    take();
    auto inst = module_instantiation();
    if (t == '*') return nullptr;
    if (inst) inst->tags |= t == '!' ? kTagRoot : t == '#' ? kTagHighlight : kTagBackground;
    return inst;
  }
  auto inst = std::make_unique<Instantiation>();
  inst->folder = &module_->folder;
  if (t == kIf) {
    take();
    inst->is_if = true;
    inst->name = session_.symbols.intern("if");
    expect('(');
    Assignment condition;
    condition.location = look().location;
    condition.expr = expression();
    inst->arguments.push_back(std::move(condition));
    // The location of a mid-rule action: the end of the ')' before it.
    inst->location = look().end;
    inst->location.line = look().end.line;
    expect(')');
    scopes_.push_back(&inst->scope);
    child_statement();
    scopes_.pop_back();
    if (at(kElse)) {
      take();
      inst->else_scope = std::make_unique<Scope>();
      scopes_.push_back(inst->else_scope.get());
      child_statement();
      scopes_.pop_back();
    }
    return inst;
  }
  // module_id: an identifier, or for, let, assert, echo, each.
  static constexpr const char* kKeywordNames[] = {"for", "let", "assert", "echo", "each"};
  const int keyword_tokens[] = {kFor, kLet, kAssert, kEcho, kEach};
  std::string name;
  if (t == kIdentifier) name = look().text;
  for (int k = 0; k < 5; ++k)
    if (t == keyword_tokens[k]) name = kKeywordNames[k];
  if (name.empty()) syntax_error();
  inst->location = take().location;
  inst->name = session_.symbols.intern(name);
  expect('(');
  inst->arguments = call_arguments();
  expect(')');
  scopes_.push_back(&inst->scope);
  child_statement();
  scopes_.pop_back();
  return inst;
}

void ProgramParser::assignment() {
  const Lexeme name = take();
  take();  // '='
  ExpressionPtr value = expression();
  expect(';');
  hoist_assignment(session_.symbols.intern(name.text), std::move(value), name.location);
}

void ProgramParser::module_definition() {
  take();
  if (!at(kIdentifier)) syntax_error();
  auto module = std::make_unique<ModuleDefinition>();
  module->name = session_.symbols.intern(take().text);
  expect('(');
  module->parameters = declared_parameters();
  module->location = look().end;
  expect(')');
  scopes_.push_back(&module->body);
  statement();
  scopes_.pop_back();
  Scope& scope = *scopes_.back();
  scope.modules[module->name] = module.get();
  scope.module_storage.push_back(std::move(module));
}

void ProgramParser::function_definition() {
  const Location where = take().location;
  if (!at(kIdentifier)) syntax_error();
  auto function = std::make_unique<FunctionDefinition>();
  function->location = where;
  function->name = session_.symbols.intern(take().text);
  expect('(');
  function->parameters = declared_parameters();
  expect(')');
  expect('=');
  function->body = expression();
  expect(';');
  Scope& scope = *scopes_.back();
  scope.functions[function->name] = function.get();
  scope.function_storage.push_back(std::move(function));
}

// handle_assignment: a name assigned again in the same scope keeps its first place and takes the
// new value and location.
void ProgramParser::hoist_assignment(Symbol name, ExpressionPtr expr, Location where) {
  for (Assignment& a : scopes_.back()->assignments) {
    if (a.name != name) continue;
    if (!file_ended_) warn_reassignment(a, where);
    a.expr = std::move(expr);
    a.location = where;
    return;
  }
  scopes_.back()->assignments.push_back(Assignment{name, std::move(expr), where});
}

void ProgramParser::warn_reassignment(const Assignment& previous, Location where) {
  const std::string& previous_file = session_.files.path(previous.location.file);
  const std::string& current_file = session_.files.path(where.file);
  const std::string main_folder = fs::path(main_path_).parent_path().generic_string();
  const std::string relative_previous = SourceFiles::relative(previous_file, main_folder);
  const std::string relative_current = SourceFiles::relative(current_file, main_folder);
  const std::string& name = session_.symbols.name(previous.name);
  const std::string line = std::to_string(previous.location.line);
  // boost::filesystem::path's operator<< quotes the file name.
  const std::string in_file = " of \"" + relative_previous + "\"";
  std::string text;
  if (previous_file == main_path_ && current_file == main_path_)
    text = name + " was assigned on line " + line + " but was overwritten";
  else if (relative_current == relative_previous) {
    if (previous.location.line != where.line) text = name + " was assigned on line " + line + in_file + " but was overwritten";
  } else if (previous_file == main_path_)
    text = name + " was assigned on line " + line + in_file + " but was overwritten";
  if (!text.empty()) session_.messages.log(MessageGroup::kWarning, where, main_folder, text);
}

std::unique_ptr<FileModule> parse_program(Session& session, const std::string& path, std::string text,
                                          const std::string& main_path) {
  return ProgramParser(session, path, std::move(text), main_path).run();
}

}  // namespace csgeval::scad

// The recursive-descent parser's state, shared by parse_expression.cpp and parse_statement.cpp.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "scad/lexer.hpp"
#include "scad/syntax.hpp"

namespace csgeval::scad {

class Session;

// Thrown to stop at the first syntax error (after it is logged).
struct SyntaxErrorStop {};

class ProgramParser {
 public:
  ProgramParser(Session& session, const std::string& path, std::string text, const std::string& main_path);
  std::unique_ptr<FileModule> run();

  // Expressions (parse_expression.cpp). `first`, when given, is an already parsed primary that
  // the expression starts with.
  ExpressionPtr expression(ExpressionPtr first = nullptr);
  AssignmentList call_arguments();         // arguments_call, up to (not including) the closer
  AssignmentList declared_parameters();    // arguments_decl optional_commas

 private:
  // Tokens.
  const Lexeme& look(std::size_t k = 0);
  Lexeme take();
  bool at(int token) { return look().token == token; }
  void expect(int token);
  [[noreturn]] void syntax_error();
  [[noreturn]] void stop(Location where, const std::string& what);

  // parse_expression.cpp
  ExpressionPtr logic_or(ExpressionPtr first);
  ExpressionPtr logic_and(ExpressionPtr first);
  ExpressionPtr equality(ExpressionPtr first);
  ExpressionPtr comparison(ExpressionPtr first);
  ExpressionPtr addition(ExpressionPtr first);
  ExpressionPtr multiplication(ExpressionPtr first);
  ExpressionPtr unary(ExpressionPtr first);
  ExpressionPtr exponent(ExpressionPtr first);
  ExpressionPtr call(ExpressionPtr first);
  ExpressionPtr primary();
  ExpressionPtr vector_or_range();
  ExpressionPtr element(bool parenthesized_allowed, bool& is_comprehension);
  ExpressionPtr comprehension_element(bool& is_comprehension);
  ExpressionPtr expression_or_empty();
  ExpressionPtr with_arguments(ExprKind kind, bool body_optional);
  bool starts_expression(int token) const;

  // parse_statement.cpp
  void statement();
  void child_statement();
  void child_statements_until_brace();
  std::unique_ptr<Instantiation> module_instantiation();
  void assignment();
  void module_definition();
  void function_definition();
  void use_statement(const Lexeme& use);
  void hoist_assignment(Symbol name, ExpressionPtr expr, Location where);
  void warn_reassignment(const Assignment& previous, Location where);

  Session& session_;
  std::string path_, main_path_;
  uint32_t file_;
  Lexer lexer_;
  std::deque<Lexeme> ahead_;
  std::vector<Scope*> scopes_;
  FileModule* module_ = nullptr;
  bool file_ended_ = false;  // after \x03: the command-line assignments
  uint32_t depth_ = 0;       // an estimate of bison's state stack (YYMAXDEPTH 20000)

 public:
  // Nesting deeper than OpenSCAD's parser takes: its "memory exhausted" error.
  class Nesting {
   public:
    Nesting(ProgramParser& p, uint32_t states);
    ~Nesting() { p_.depth_ -= states_; }

   private:
    ProgramParser& p_;
    uint32_t states_;
  };
};

}  // namespace csgeval::scad

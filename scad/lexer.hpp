// The tokens of OpenSCAD 2021.01's language (lexer.l), read the way its flex scanner reads them:
// longest match, a number winning a tie with an identifier, `include <...>` replaced by the
// included file's tokens (a textual inclusion), `use <...>` a token of its own.
//
// Quirks kept on purpose, because they change what programs mean or where messages point:
//  - a number that overflows a double (`1e999`) is dropped, as flex's action returns nothing;
//  - in strings, an unknown escape drops its backslash, a raw newline is dropped, `\x00` and
//    invalid `\u`/`\U` code points become a space;
//  - two line counts: the parser's (bison locations, which count a '\r' outside strings and
//    comments as a line break) for messages, and flex's yylineno for syntax errors;
//  - runs of the bytes 0xC2 and 0xA0 are blanks; other non-ASCII text outside strings is an error.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "scad/syntax.hpp"

namespace csgeval::scad {

enum Token : int {
  // Single characters are their own codes; the rest start here.
  kEnd = 256, kError, kEot, kModule, kFunction, kIf, kElse, kFor, kLet, kAssert, kEcho, kEach,
  kIdentifier, kString, kUse, kNumber, kTrue, kFalse, kUndef, kLessEqual, kGreaterEqual,
  kEqualEqual, kNotEqual, kAndAnd, kOrOr,
};

struct Lexeme {
  int token = kEnd;
  std::string text;      // identifier name, string contents, or used file
  double number = 0;
  Location location;     // where the token starts (parser's line count)
  Location end;          // its last byte
  uint32_t error_line = 0;  // flex's yylineno after the token: the line a syntax error names
};

class SourceFiles;

// Resolves `include <path>` relative to a folder; returns "" when no valid file is found.
// `open` lists the included files being read (a file is not included into itself).
using IncludeResolver = std::function<std::string(const std::string& folder, const std::string& path,
                                                  const std::vector<std::string>& open)>;

struct LexerCallbacks {
  IncludeResolver resolve_include;
  std::function<std::string(const std::string& path)> read_file;  // throws when unreadable
  // "Can't open include file '...'.": the lexer reports, the parser logs.
  std::function<void(const std::string& local_path)> include_not_found;
  // Lexical errors ("Unterminated string"), then a kError token follows.
  std::function<void(const std::string& what, uint32_t file, uint32_t error_line)> error;
};

class Lexer {
 public:
  Lexer(SourceFiles& files, uint32_t main_file, std::string text, LexerCallbacks callbacks);
  Lexeme next();
  uint32_t current_file() const { return buffers_.back().file; }
  // Is the lexer reading the main file (not an included one)?
  bool in_main_file() const { return buffers_.size() == 1; }

 private:
  struct Buffer {
    uint32_t file;
    std::string text;
    std::size_t pos = 0;
    uint32_t line = 1, column = 1;  // the parser's count
  };

  Buffer& top() { return buffers_.back(); }
  int peek(std::size_t ahead = 0);
  void advance(std::size_t n);
  void newline_outside_strings(char c);
  bool skip_blanks_and_comments(Lexeme& error);
  bool scan_include_or_use(Lexeme& out, std::size_t word_length, bool is_include);
  void include_file(const std::string& local_path);
  void scan_string(Lexeme& out);
  void scan_word_or_number(Lexeme& out);
  bool scan_operator(Lexeme& out);
  Location here() { return {top().file, top().line, top().column}; }

  SourceFiles& files_;
  std::vector<Buffer> buffers_;
  LexerCallbacks callbacks_;
  uint32_t flex_line_ = 1;  // yylineno is global to the scanner
};

}  // namespace csgeval::scad

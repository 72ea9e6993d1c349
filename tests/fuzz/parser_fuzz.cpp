// libFuzzer target: any bytes either parse, and then survive to_csg -> parse unchanged, or give a
// csgeval::Error "fuzz.csg:line:col: message" whose place is inside the text. Anything else (a
// crash, a sanitizer report, another exception, a mismatch) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <string>
#include <string_view>

#include "parser/ast_compare.hpp"
#include "parser/parse.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "parser_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

// What a message may say was expected: the grammar's own words, never a parser's type name.
bool is_known_expectation(std::string_view message) {
  static constexpr std::string_view kExpected[] = {
      "a statement", "a statement or '}'", "';', '{' or a module call", "'}'", "'*/'", "'\"'", "'('",
      "an argument or ')'", "',' or ')'", "an argument", "a value", "a value or ']'", "',' or ']'",
      "':' or ']'", "']'", "a number", "a number after the sign", "a number (the start of a range)",
      "a module name", "text"};
  if (message.starts_with("statements nested deeper") || message.starts_with("vectors nested deeper"))
    return true;
  if (!message.starts_with("expected ")) return false;
  message.remove_prefix(9);
  message = message.substr(0, std::min(message.find(" to close the "), message.find(", found ")));
  for (std::string_view e : kExpected)
    if (message == e) return true;
  return false;
}

// The error's line and column name a byte of `text` (or its end), and the message is ours.
void check_error(const csgeval::Error& e, std::string_view text) {
  std::string what = e.what();
  if (e.file() != "fuzz.csg" || what.rfind("fuzz.csg:", 0) != 0) finding("error without the file", what);
  if (!is_known_expectation(e.message())) finding("unknown message", what);
  const csgeval::parser::SourceLocation where{e.line(), e.column()};
  std::size_t line_start = 0;
  for (uint32_t line = 1; line < where.line; ++line) {
    line_start = text.find('\n', line_start);
    if (line_start == std::string_view::npos) finding("error line past the end", what);
    ++line_start;
  }
  if (where.column == 0 || line_start + where.column - 1 > text.size()) finding("error column past the end", what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  csgeval::parser::Ast ast;
  try {
    ast = csgeval::parser::parse(text, "fuzz.csg");
  } catch (const csgeval::Error& e) {
    check_error(e, text);
    return 0;
  }
  std::string written = csgeval::parser::to_csg(ast);  // a parsed Ast is always writable
  csgeval::parser::Ast again = csgeval::parser::parse(written, "fuzz.csg");
  if (!csgeval::parser::equal_ignoring_locations(again, ast)) finding("round trip changed the tree", written);
  if (csgeval::parser::to_csg(again) != written) finding("to_csg is not canonical", written);
  return 0;
}

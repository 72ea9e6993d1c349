// The parser's internal error: a position in the text and what was expected there. parse() turns
// it into a csgeval::Error: "file:line:col: <message>[ to close the <opened> opened at L:C][, found X]".
#pragma once

#include <string>
#include <utility>

namespace csgeval::parser {

struct SyntaxError {
  SyntaxError(const char* where, std::string message) : where(where), message(std::move(message)) {}
  // An unclosed construct: "<message> to close the <opened> opened at L:C".
  SyntaxError(const char* where, std::string message, const char* opener, std::string opened)
      : where(where), message(std::move(message)), opener(opener), opened(std::move(opened)) {}
  // A message that stands alone, without ", found ...".
  static SyntaxError plain(const char* where, std::string message) {
    SyntaxError e(where, std::move(message));
    e.describe_found = false;
    return e;
  }

  const char* where;
  std::string message;           // "expected ')'"
  const char* opener = nullptr;  // where the unclosed construct `opened` began, if any
  std::string opened;            // "string", "comment", "vector", "block of 'group'"
  bool describe_found = true;    // append ", found <what is at `where`>"
};

}  // namespace csgeval::parser

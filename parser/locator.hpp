// Turns positions in a text into 1-based line and byte column. Queries are expected in roughly
// increasing order (the parser asks as it goes), which costs one pass over the text in total;
// a position before the previous query is answered by scanning back from it.
#pragma once

#include <cstddef>

#include "parser/ast.hpp"

namespace csgeval::parser {

class Locator {
 public:
  explicit Locator(const char* begin) : begin_(begin), last_(begin), line_start_(begin) {}

  SourceLocation locate(const char* p);

 private:
  const char* begin_;
  const char* last_;        // the previous query
  const char* line_start_;  // start of the line holding last_
  uint32_t line_ = 1;       // line of last_
};

}  // namespace csgeval::parser

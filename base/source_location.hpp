// A place in the model's text: what every stage's messages point at (parser::SourceLocation).
#pragma once

#include <cstdint>

namespace csgeval {

struct SourceLocation {
  uint32_t line = 0;    // 1-based
  uint32_t column = 0;  // 1-based, in bytes
  uint32_t file = 0;    // 0: the model's file; k > 0: its (k-1)-th other file (parser::Ast::other_files)
  friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

}  // namespace csgeval

// A place in the model's text: what every stage's messages point at (parser::SourceLocation).
#pragma once

#include <cstdint>

namespace csgeval {

struct SourceLocation {
  uint32_t line = 0;    // 1-based
  uint32_t column = 0;  // 1-based, in bytes
  friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

}  // namespace csgeval

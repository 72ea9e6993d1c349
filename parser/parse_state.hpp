// What the grammar's semantic actions build into while one `.csg` text is parsed. One per parse:
// the parser keeps no global state. Scratch buffers are reused so that every vector and argument
// list is allocated once, at its exact size.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "parser/ast.hpp"
#include "parser/locator.hpp"

namespace csgeval::parser {

struct OpenVector {
  const char* opener = nullptr;         // its '['
  const char* first_element = nullptr;  // where its first element starts
  bool is_range = false;
  std::vector<Value> elements;
};

struct ParseState {
  explicit ParseState(const char* text_begin) : locator(text_begin) {}

  Locator locator;

  // The call being read and its arguments so far.
  Node* node = nullptr;
  const char* argument_start = nullptr;
  std::string_view argument_name;
  std::vector<Argument> arguments;

  // Vectors being read, innermost last: open_vectors[0, vector_depth). Entries past the depth
  // stay allocated for the next vector at that depth.
  std::vector<OpenVector> open_vectors;
  std::size_t vector_depth = 0;
  Value finished_vector;  // the vector (or range) just closed, until its rule takes it
};

}  // namespace csgeval::parser

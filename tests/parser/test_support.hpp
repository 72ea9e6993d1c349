// Helpers shared by the parser tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "parser/ast_compare.hpp"
#include "base/diagnostics.hpp"
#include "parser/parse.hpp"

namespace csgeval::parser::testing {

inline Ast parse_text(std::string_view text) { return parse(text, "t.csg"); }

// The message of the csgeval::Error parse() throws for `text` ("" when it parses).
inline std::string parse_error(std::string_view text) {
  try {
    parse(text, "t.csg");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

inline SourceLocation at(uint32_t line, uint32_t column) { return {line, column}; }

inline Value number(double d) { return Value(d); }
inline Value vec(std::initializer_list<Value> elements) { return Value(Value::Vector(elements)); }

// Every node's location points at its name in `text`, every argument's at its name or value.
inline void expect_locations_point_into(const std::string& text, const Ast& ast) {
  std::vector<std::size_t> line_starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts.push_back(i + 1);
  auto text_at = [&](SourceLocation where) {
    return std::string_view(text).substr(line_starts.at(where.line - 1) + where.column - 1);
  };
  std::vector<const Node*> todo;
  for (const Node& n : ast.roots) todo.push_back(&n);
  while (!todo.empty()) {
    const Node* n = todo.back();
    todo.pop_back();
    ASSERT_TRUE(text_at(n->location).starts_with(n->name + "(")) << n->name;
    for (const Argument& a : n->arguments) {
      std::string expected = a.name;
      if (a.name.empty()) {
        Ast one{"", {Node{"f", {Argument{"", a.value, {}}}, {}, 0, {}}}};
        std::string call = to_csg(one);
        expected = call.substr(2, call.size() - 5);  // the value, between "f(" and ");\n"
      }
      ASSERT_TRUE(text_at(a.location).starts_with(expected)) << n->name << " " << expected;
    }
    for (const Node& c : n->children) todo.push_back(&c);
  }
}

}  // namespace csgeval::parser::testing

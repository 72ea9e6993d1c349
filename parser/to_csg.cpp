// Writes an Ast as OpenSCAD's NodeDumper lays out a tree (nodedumper.cc): modifiers first, then one
// tab per level, `name(args);` for a leaf, `name(args) {` ... `}` around children. The statement
// tree is walked with an explicit stack; values recurse, within kMaxVectorDepth.
#include <string>
#include <utility>
#include <vector>

#include "parser/identifier.hpp"
#include "parser/number_literal.hpp"
#include "parser/parse.hpp"
#include "parser/string_literal.hpp"

namespace csgeval::parser {
namespace {

[[noreturn]] void unwritable(const Node& node, const std::string& why) {
  throw Error("to_csg: cannot write '" + node.name + "' (line " + std::to_string(node.location.line) +
              "): " + why);
}

void write_value(std::string& out, const Value& value, const Node& node, std::size_t vector_depth) {
  if (value.is_number()) {
    append_number(out, value.number());
  } else if (value.is_string()) {
    if (value.string().find('\0') != std::string::npos) unwritable(node, "a string holds a NUL byte");
    append_quoted(out, value.string());
  } else if (value.is_bool()) {
    out += value.boolean() ? "true" : "false";
  } else if (value.is_undef()) {
    out += "undef";
  } else if (value.is_range()) {
    const Range& r = value.range();
    out += '[';
    append_number(out, r.begin);
    out += " : ";
    append_number(out, r.step);
    out += " : ";
    append_number(out, r.end);
    out += ']';
  } else {
    if (vector_depth == kMaxVectorDepth) unwritable(node, "vectors nested too deep");
    out += '[';
    const char* separator = "";
    for (const Value& element : value.vector()) {
      out += separator;
      write_value(out, element, node, vector_depth + 1);
      separator = ", ";
    }
    out += ']';
  }
}

void write_call(std::string& out, const Node& node, std::size_t depth) {
  if (!is_valid_name(node.name, NameUse::kModule)) unwritable(node, "the name is not an identifier");
  if (node.modifiers & kBackground) out += '%';
  if (node.modifiers & kHighlight) out += '#';
  if (node.modifiers & kRoot) out += '!';
  if (node.modifiers & kDisable) out += '*';
  out.append(depth, '\t');
  out += node.name;
  out += '(';
  const char* separator = "";
  for (const Argument& argument : node.arguments) {
    out += separator;
    if (!argument.name.empty()) {
      if (!is_valid_name(argument.name, NameUse::kArgument))
        unwritable(node, "argument name '" + argument.name + "' is not an identifier");
      out += argument.name;
      out += " = ";
    }
    write_value(out, argument.value, node, 0);
    separator = ", ";
  }
  out += ')';
}

void write_tree(std::string& out, const Node& root) {
  // (node, index of its next child to write) for every node whose '}' is still to come.
  std::vector<std::pair<const Node*, std::size_t>> open;
  write_call(out, root, 0);
  if (root.children.empty()) {
    out += ";\n";
    return;
  }
  out += " {\n";
  open.emplace_back(&root, 0);
  while (!open.empty()) {
    auto& [parent, next] = open.back();
    if (next == parent->children.size()) {
      open.pop_back();
      out.append(open.size(), '\t');
      out += "}\n";
      continue;
    }
    const Node& child = parent->children[next++];
    write_call(out, child, open.size());
    if (child.children.empty()) {
      out += ";\n";
    } else {
      if (open.size() == kMaxStatementDepth) unwritable(child, "statements nested too deep");
      out += " {\n";
      open.emplace_back(&child, 0);
    }
  }
}

}  // namespace

std::string to_csg(const Ast& ast) {
  std::string out;
  for (const Node& root : ast.roots) write_tree(out, root);
  return out;
}

}  // namespace csgeval::parser

// scad::write_csg: the tree as .csg text. With 6 digits it is what OpenSCAD 2021.01 writes
// (nodedumper.cc and the nodes' toString()): most numbers through an ostream ("%g"), matrices and
// point lists as Values (value.cc's 6-digit format), counts as integers, file names quoted and
// escaped, text() strings as they are, resize()'s vectors without spaces, and a last empty line.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "parser/parse.hpp"
#include "scad/value.hpp"
#include "scad/number_format.hpp"
#include "scad/scad.hpp"

namespace csgeval::scad {

namespace {

enum class Style { kStream, kValue, kInteger, kRawString, kTight };

Style style_of(const std::string& node, const std::string& argument) {
  if (node == "multmatrix") return Style::kValue;
  if ((node == "polyhedron" && (argument == "points" || argument == "faces")) ||
      (node == "polygon" && (argument == "points" || argument == "paths")))
    return Style::kValue;
  if (argument == "convexity" || argument == "slices" || argument == "timestamp") return Style::kInteger;
  if (node == "text") return Style::kRawString;
  if (node == "resize") return Style::kTight;
  return Style::kStream;
}

void write_number(std::string& out, double d, Style style) {
  if (style == Style::kValue) {
    append_number(out, d);
  } else if (style == Style::kInteger && std::isfinite(d) && d == std::trunc(d)) {
    out += std::to_string(int64_t(d));
  } else {
    out += format_stream_number(d);
  }
}

void write_value(std::string& out, const parser::Value& v, Style style) {
  if (v.is_number()) {
    write_number(out, v.number(), style);
  } else if (v.is_bool()) {
    out += v.boolean() ? "true" : "false";
  } else if (v.is_undef()) {
    out += "undef";
  } else if (v.is_string()) {
    if (style == Style::kStream) out += quote_string(v.string());
    else out += '"' + v.string() + '"';
  } else if (v.is_range()) {
    const parser::Range& r = v.range();
    out += '[';
    write_number(out, r.begin, Style::kValue);
    out += " : ";
    write_number(out, r.step, Style::kValue);
    out += " : ";
    write_number(out, r.end, Style::kValue);
    out += ']';
  } else {
    out += '[';
    const char* separator = "";
    for (const parser::Value& item : v.vector()) {
      out += separator;
      write_value(out, item, style);
      separator = style == Style::kTight ? "," : ", ";
    }
    out += ']';
  }
}

void write_call(std::string& out, const parser::Node& node, std::size_t depth) {
  if (node.modifiers & parser::kBackground) out += '%';
  if (node.modifiers & parser::kHighlight) out += '#';
  out.append(depth, '\t');
  out += node.name;
  out += '(';
  const char* separator = "";
  for (const parser::Argument& a : node.arguments) {
    out += separator;
    if (!a.name.empty()) out += a.name + " = ";
    write_value(out, a.value, style_of(node.name, a.name));
    separator = ", ";
  }
  out += ')';
}

void write_tree(std::string& out, const parser::Node& node, std::size_t depth) {
  write_call(out, node, depth);
  if (node.children.empty()) {
    out += ";\n";
    return;
  }
  out += " {\n";
  for (const parser::Node& child : node.children) write_tree(out, child, depth + 1);
  out.append(depth, '\t');
  out += "}\n";
}

}  // namespace

std::string write_csg(const parser::Ast& ast, int digits) {
  if (digits == 0) return parser::to_csg(ast);
  std::string out;
  for (const parser::Node& root : ast.roots) write_tree(out, root, 0);
  return out + "\n";
}

}  // namespace csgeval::scad

// Building .csg nodes by hand in tests, and printing them as .csg text for the real openscad
// (numbers with 17 significant digits, so both sides read the same doubles).
#pragma once

#include <cstdio>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "parser/ast.hpp"

namespace csgeval::geometry::test {

using parser::Argument;
using parser::Node;
using parser::Value;

inline Value num(double d) { return Value(d); }
inline Value vec(std::initializer_list<double> ds) {
  Value::Vector v;
  for (double d : ds) v.push_back(Value(d));
  return Value(std::move(v));
}
inline Value list(std::vector<Value> vs) { return Value(std::move(vs)); }
inline Value str(std::string s) { return Value(std::move(s)); }
inline Value boolean(bool b) { return Value(b); }

inline Argument arg(std::string name, Value v) { return Argument{std::move(name), std::move(v), {1, 1}}; }

inline Node call(std::string name, std::vector<Argument> args, std::vector<Node> children = {}) {
  Node n;
  n.name = std::move(name);
  n.arguments = std::move(args);
  n.children = std::move(children);
  n.location = {1, 1};
  return n;
}

inline std::string to_csg(const Value& v) {
  if (v.is_undef()) return "undef";
  if (v.is_bool()) return v.boolean() ? "true" : "false";
  if (v.is_number()) {
    const double d = v.number();
    if (std::isnan(d)) return "(0/0)";
    if (std::isinf(d)) return d > 0 ? "1e1000" : "-1e1000";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    return buf;
  }
  if (v.is_string()) return "\"" + v.string() + "\"";
  std::string s = "[";
  for (size_t i = 0; i < v.vector().size(); ++i) s += (i ? ", " : "") + to_csg(v.vector()[i]);
  return s + "]";
}

inline std::string to_csg(const Node& n, int depth = 0) {
  std::string s(depth, '\t');
  s += n.name + "(";
  for (size_t i = 0; i < n.arguments.size(); ++i) {
    if (i) s += ", ";
    if (!n.arguments[i].name.empty()) s += n.arguments[i].name + " = ";
    s += to_csg(n.arguments[i].value);
  }
  s += ")";
  if (n.children.empty()) return s + ";\n";
  s += " {\n";
  for (const Node& c : n.children) s += to_csg(c, depth + 1);
  return s + std::string(depth, '\t') + "}\n";
}

}  // namespace csgeval::geometry::test

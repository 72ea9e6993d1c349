// Building result nodes with the arguments OpenSCAD's toString() methods write for them, in
// the same order, with full-precision numbers.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "parser/ast.hpp"
#include "scad/interpreter.hpp"
#include "scad/value.hpp"

namespace csgeval::scad {

// A value as the .csg writes it (a function, which no .csg can hold, becomes undef).
parser::Value to_ast_value(const Value& v);

class NodeBuilder {
 public:
  NodeBuilder(const char* name, const Instantiation& inst) : node_{name, {}, {}, &inst} {}

  NodeBuilder& arg(const char* name, double d) { return add(name, parser::Value(d)); }
  NodeBuilder& arg(const char* name, bool b) { return add(name, parser::Value(b)); }
  NodeBuilder& arg(const char* name, const std::string& s) { return add(name, parser::Value(s)); }
  NodeBuilder& arg(const char* name, std::initializer_list<double> numbers) {
    parser::Value::Vector v;
    for (double d : numbers) v.push_back(parser::Value(d));
    return add(name, parser::Value(std::move(v)));
  }
  NodeBuilder& arg(const char* name, const Value& v) { return add(name, to_ast_value(v)); }
  // $fn, $fa, $fs in this order.
  NodeBuilder& resolution(double fn, double fa, double fs) { return arg("$fn", fn).arg("$fa", fa).arg("$fs", fs); }
  NodeBuilder& add(const char* name, parser::Value v) {
    node_.arguments.push_back(parser::Argument{name, std::move(v), {}});
    return *this;
  }
  NodeBuilder& children(NodeList nodes) {
    node_.children = std::move(nodes);
    return *this;
  }
  Node build() { return std::move(node_); }

 private:
  Node node_;
};

}  // namespace csgeval::scad

#include "engine/geometry/unknown_variables.hpp"

#include <cmath>

namespace csgeval::geometry {

namespace {

struct Undefiner {
  const std::string& file;
  Warnings& warnings;

  void value(parser::Value& v, parser::SourceLocation where) {
    if (v.is_number() && !std::isfinite(v.number())) {
      warnings.add(file, where, std::string("Ignoring unknown variable '") + (std::isnan(v.number()) ? "nan" : "inf") + "'");
      // `-inf` is the negation of undef: OpenSCAD's second warning.
      if (std::signbit(v.number())) warnings.add(file, where, "undefined operation (-undefined)");
      v = parser::Value();
    } else if (v.is_vector()) {
      for (parser::Value& e : v.vector()) value(e, where);
    }
  }

  void node(parser::Node& n) {
    for (parser::Argument& a : n.arguments) value(a.value, a.location);
    for (parser::Node& c : n.children) node(c);
  }
};

}  // namespace

void undefine_unknown_variables(parser::Ast& ast, Warnings& warnings) {
  Undefiner u{ast.file, warnings};
  for (parser::Node& n : ast.roots) u.node(n);
}

}  // namespace csgeval::geometry

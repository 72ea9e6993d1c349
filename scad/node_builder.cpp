#include "scad/node_builder.hpp"

namespace csgeval::scad {

parser::Value to_ast_value(const Value& v) {
  switch (v.type()) {
    case ValueType::kUndef:
    case ValueType::kFunction: return parser::Value();
    case ValueType::kBool: return parser::Value(v.boolean());
    case ValueType::kNumber: return parser::Value(v.number());
    case ValueType::kString: return parser::Value(v.string());
    case ValueType::kRange: return parser::Value(parser::Range{v.range().begin, v.range().step, v.range().end});
    case ValueType::kVector: {
      parser::Value::Vector items;
      items.reserve(v.vector().size());
      for (const Value& item : v.vector()) items.push_back(to_ast_value(item));
      return parser::Value(std::move(items));
    }
  }
  return parser::Value();
}

}  // namespace csgeval::scad

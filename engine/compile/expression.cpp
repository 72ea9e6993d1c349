#include "engine/compile/expression.hpp"

namespace csgeval::compile {

namespace {

using Kind = Expression::Kind;

Expression simplify(const Expression& e, const std::vector<bool>& absent) {
  switch (e.kind) {
    case Kind::kEmpty: return Expression::empty();
    case Kind::kLeaf: return e.leaf < absent.size() && absent[e.leaf] ? Expression::empty() : e;
    case Kind::kUnion:
    case Kind::kIntersection: {
      std::vector<Expression> kept;
      for (const Expression& o : e.operands) {
        Expression s = simplify(o, absent);
        if (s.kind == Kind::kEmpty) {
          if (e.kind == Kind::kIntersection) return Expression::empty();
          continue;
        }
        if (s.kind == e.kind) {  // (a | b) | c = a | b | c, likewise for &
          for (Expression& inner : s.operands) kept.push_back(std::move(inner));
        } else {
          kept.push_back(std::move(s));
        }
      }
      if (kept.empty()) return Expression::empty();
      if (kept.size() == 1) return std::move(kept[0]);
      return Expression::operation(e.kind, std::move(kept));
    }
    case Kind::kDifference: {
      if (e.operands.empty()) return Expression::empty();
      Expression first = simplify(e.operands[0], absent);
      if (first.kind == Kind::kEmpty) return first;
      std::vector<Expression> kept;
      if (first.kind == Kind::kDifference) kept = std::move(first.operands);  // (a - b) - c = a - b - c
      else kept.push_back(std::move(first));
      for (size_t i = 1; i < e.operands.size(); ++i) {
        Expression s = simplify(e.operands[i], absent);
        if (s.kind != Kind::kEmpty) kept.push_back(std::move(s));
      }
      if (kept.size() == 1) return std::move(kept[0]);
      return Expression::operation(Kind::kDifference, std::move(kept));
    }
  }
  return Expression::empty();
}

Op op_of(Kind k) {
  switch (k) {
    case Kind::kUnion: return Op::kUnion;
    case Kind::kIntersection: return Op::kIntersection;
    case Kind::kDifference: return Op::kDifference;
    default: return Op::kLeaf;
  }
}

uint32_t emit(const Expression& e, Program& p, std::vector<uint32_t>& operand_leaf) {
  if (e.kind == Kind::kLeaf) {
    operand_leaf.push_back(e.leaf);
    return p.add_leaf(uint32_t(operand_leaf.size() - 1));
  }
  std::vector<uint32_t> operands;
  operands.reserve(e.operands.size());
  for (const Expression& o : e.operands) operands.push_back(emit(o, p, operand_leaf));
  return p.add_operation(op_of(e.kind), operands);
}

}  // namespace

Program build_program(const Expression& e, const std::vector<bool>& absent, std::vector<uint32_t>& operand_leaf) {
  operand_leaf.clear();
  Program p;
  const Expression s = simplify(e, absent);
  if (s.kind != Kind::kEmpty) emit(s, p, operand_leaf);
  return p;
}

}  // namespace csgeval::compile

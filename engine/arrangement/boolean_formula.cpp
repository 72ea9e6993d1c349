#include "engine/arrangement/boolean_formula.hpp"

#include <stdexcept>

namespace csgeval::arrangement {

using Op = BooleanFormula::Op;

BooleanFormula BooleanFormula::constant(bool value) {
  BooleanFormula f;
  f.nodes_[0].op = value ? Op::kTrue : Op::kFalse;
  return f;
}

BooleanFormula BooleanFormula::flat(Op op, uint32_t n) {
  std::vector<Node> nodes;
  for (uint32_t i = 0; i < n; ++i) nodes.push_back({Op::kLeaf, 0, i});
  nodes.push_back({op, n, 0});
  return BooleanFormula(std::move(nodes));
}

BooleanFormula::BooleanFormula(std::vector<Node> postfix) : nodes_(std::move(postfix)) {
  if (nodes_.empty()) nodes_ = {Node{}};
}

std::vector<uint32_t> BooleanFormula::operands() const {
  std::vector<uint32_t> out;
  for (const Node& n : nodes_)
    if (n.op == Op::kLeaf) out.push_back(n.operand);
  return out;
}

namespace {

// A folded child: a constant, or a subformula occupying a range at the end of the output.
struct Folded {
  int8_t constant;  // -1: not constant
  size_t begin;     // its first node in the output
};

}  // namespace

BooleanFormula BooleanFormula::fold_flags(const std::vector<int8_t>& leaf_flags) const {
  std::vector<Node> out;
  out.reserve(nodes_.size());
  std::vector<Folded> stack;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.op == Op::kFalse || n.op == Op::kTrue) {
      stack.push_back({int8_t(n.op == Op::kTrue), out.size()});
      continue;
    }
    if (n.op == Op::kLeaf) {
      stack.push_back({leaf_flags[i], out.size()});
      if (leaf_flags[i] < 0) out.push_back(n);
      continue;
    }
    if (n.arity == 0 || stack.size() < n.arity) throw std::logic_error("BooleanFormula: malformed postfix");
    const size_t first = stack.size() - n.arity;
    // The variable children's subformulas lie contiguously at the end of `out`, from here.
    const size_t begin = stack[first].begin;
    const int8_t head = stack[first].constant;  // the first child (a difference's minuend)
    uint32_t variables = 0, rest_variables = 0;
    bool any_true = false, any_false = false, rest_true = false;
    for (size_t k = first; k < stack.size(); ++k) {
      const int8_t c = stack[k].constant;
      if (c < 0) ++variables;
      else (c ? any_true : any_false) = true;
      if (k > first) {
        rest_variables += c < 0;
        rest_true |= c == 1;
      }
    }
    stack.resize(first);
    auto constant = [&](bool v) {
      out.resize(begin);
      stack.push_back({int8_t(v), begin});
    };
    auto emit = [&](Op op, uint32_t arity) { out.push_back({op, arity, 0}); };
    switch (n.op) {
      case Op::kUnion:
      case Op::kIntersection: {
        const bool absorbing = n.op == Op::kUnion;  // true absorbs a union, false an intersection
        if (absorbing ? any_true : any_false) constant(absorbing);
        else if (variables == 0) constant(!absorbing);
        else {
          if (variables > 1) emit(n.op, variables);
          stack.push_back({-1, begin});
        }
        break;
      }
      case Op::kDifference:
        if (head == 0 || rest_true) constant(false);
        else if (rest_variables == 0) {
          if (head == 1) constant(true);
          else stack.push_back({-1, begin});  // the minuend alone
        } else if (head == 1) {
          // Nothing but the complement of the subtrahends' union.
          if (rest_variables > 1) emit(Op::kUnion, rest_variables);
          emit(Op::kComplement, 1);
          stack.push_back({-1, begin});
        } else {
          emit(Op::kDifference, 1 + rest_variables);
          stack.push_back({-1, begin});
        }
        break;
      case Op::kComplement:
        if (n.arity != 1) throw std::logic_error("BooleanFormula: a complement of several operands");
        if (head >= 0) constant(head == 0);
        else {
          if (out.back().op == Op::kComplement) out.pop_back();  // double complement
          else emit(Op::kComplement, 1);
          stack.push_back({-1, begin});
        }
        break;
      default: throw std::logic_error("BooleanFormula: unknown operation");
    }
  }
  if (stack.size() != 1) throw std::logic_error("BooleanFormula: malformed postfix");
  if (stack[0].constant >= 0) return constant(stack[0].constant == 1);
  return BooleanFormula(std::move(out));
}

bool BooleanFormula::evaluate(const WindingVector& w) const {
  std::vector<char> stack;
  stack.reserve(16);
  for (const Node& n : nodes_) {
    switch (n.op) {
      case Op::kFalse: stack.push_back(0); break;
      case Op::kTrue: stack.push_back(1); break;
      case Op::kLeaf: stack.push_back(w[n.operand] != 0); break;
      default: {
        const size_t first = stack.size() - n.arity;
        bool v;
        if (n.op == Op::kUnion) {
          v = false;
          for (size_t k = first; k < stack.size(); ++k) v |= stack[k] != 0;
        } else if (n.op == Op::kIntersection) {
          v = true;
          for (size_t k = first; k < stack.size(); ++k) v &= stack[k] != 0;
        } else if (n.op == Op::kDifference) {
          v = stack[first] != 0;
          for (size_t k = first + 1; k < stack.size(); ++k) v &= stack[k] == 0;
        } else {
          v = stack[first] == 0;
        }
        stack.resize(first);
        stack.push_back(v);
      }
    }
  }
  return stack.back() != 0;
}

}  // namespace csgeval::arrangement

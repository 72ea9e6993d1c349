#include "engine/compile/program.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace csgeval::compile {

namespace {

// An operation's value from its operands' values (first: the minuend of a difference; true_count:
// how many of the other operands are true).
bool combine(Op op, uint32_t arity, bool first, uint32_t true_count) {
  switch (op) {
    case Op::kUnion: return true_count > 0;
    case Op::kIntersection: return true_count == arity;
    case Op::kDifference: return first && true_count == 0;
    case Op::kLeaf: break;
  }
  return false;
}

// Per-thread scratch of evaluate(): the dirty nodes (ancestors of the leaves a cell is inside)
// and what changed below each of them.
struct Scratch {
  std::vector<uint32_t> dirty;
  std::vector<int32_t> delta;      // change of the operands' true count
  std::vector<int8_t> first;       // the minuend's value, -1 = as outside
  std::vector<char> value;
};

}  // namespace

uint32_t Program::add_leaf(uint32_t operand) {
  if (operand >= leaf_of_operand_.size()) leaf_of_operand_.resize(operand + 1, kNone);
  if (leaf_of_operand_[operand] != kNone) throw std::logic_error("Program: operand used twice");
  Node n;
  n.op = Op::kLeaf;
  n.operand = operand;
  leaf_of_operand_[operand] = uint32_t(nodes_.size());
  nodes_.push_back(n);
  return leaf_of_operand_[operand];
}

uint32_t Program::add_operation(Op op, std::span<const uint32_t> operands) {
  if (op == Op::kLeaf || operands.empty()) throw std::logic_error("Program: an operation needs operands");
  const uint32_t self = uint32_t(nodes_.size());
  Node n;
  n.op = op;
  n.arity = uint32_t(operands.size());
  for (size_t k = 0; k < operands.size(); ++k) {
    Node& child = nodes_.at(operands[k]);
    if (child.parent != kNone) throw std::logic_error("Program: a node has two parents");
    child.parent = self;
    if (op == Op::kDifference && k == 0) {
      child.first_operand = true;
      n.first_true_outside = child.value_outside;
    } else {
      n.true_outside += child.value_outside;
    }
  }
  // A difference counts subtrahends only: its arity for combine() is irrelevant.
  n.value_outside = combine(op, op == Op::kDifference ? n.arity - 1 : n.arity, n.first_true_outside, n.true_outside);
  nodes_.push_back(n);
  return self;
}

bool Program::evaluate(const arrangement::WindingVector& w) const {
  if (nodes_.empty()) return false;
  thread_local Scratch s;
  s.dirty.clear();
  for (const auto& [operand, value] : w.entries())
    if (value != 0 && operand < leaf_of_operand_.size() && leaf_of_operand_[operand] != kNone)
      s.dirty.push_back(leaf_of_operand_[operand]);
  if (s.dirty.empty()) return nodes_.back().value_outside;
  // Close the set under parents; postfix order makes ascending indices a valid evaluation order.
  for (size_t i = 0; i < s.dirty.size(); ++i)
    if (const uint32_t p = nodes_[s.dirty[i]].parent; p != kNone) s.dirty.push_back(p);
  std::sort(s.dirty.begin(), s.dirty.end());
  s.dirty.erase(std::unique(s.dirty.begin(), s.dirty.end()), s.dirty.end());
  const size_t d = s.dirty.size();
  s.delta.assign(d, 0);
  s.first.assign(d, -1);
  s.value.assign(d, 0);
  for (size_t i = 0; i < d; ++i) {
    const Node& n = nodes_[s.dirty[i]];
    bool v;
    if (n.op == Op::kLeaf) {
      v = true;  // only leaves the cell is inside of are dirty
    } else {
      const bool first = s.first[i] < 0 ? n.first_true_outside : s.first[i] > 0;
      const uint32_t count = uint32_t(int64_t(n.true_outside) + s.delta[i]);
      v = combine(n.op, n.op == Op::kDifference ? n.arity - 1 : n.arity, first, count);
    }
    s.value[i] = v;
    if (v == n.value_outside || n.parent == kNone) continue;
    const size_t j = size_t(std::lower_bound(s.dirty.begin() + i + 1, s.dirty.end(), n.parent) - s.dirty.begin());
    assert(j < d && s.dirty[j] == n.parent);
    if (n.first_operand) s.first[j] = v ? 1 : 0;
    else s.delta[j] += v ? 1 : -1;
  }
  assert(s.dirty.back() == nodes_.size() - 1);
  return s.value[d - 1];
}

bool Program::evaluate_dense(const std::vector<bool>& inside) const {
  if (nodes_.empty()) return false;
  std::vector<char> value(nodes_.size());
  // Operands of a node precede it; gather each node's operand values by scanning its children.
  std::vector<uint32_t> true_count(nodes_.size(), 0);
  std::vector<char> first(nodes_.size(), 0);
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    bool v;
    if (n.op == Op::kLeaf) v = n.operand < inside.size() && inside[n.operand];
    else v = combine(n.op, n.op == Op::kDifference ? n.arity - 1 : n.arity, first[i], true_count[i]);
    value[i] = v;
    if (n.parent == kNone) continue;
    if (n.first_operand) first[n.parent] = v;
    else true_count[n.parent] += v;
  }
  return value.back();
}

extract::InsideFunction Program::inside_function() const {
  return [this](const arrangement::WindingVector& w) { return evaluate(w); };
}

arrangement::BooleanFormula Program::formula() const {
  using F = arrangement::BooleanFormula;
  if (nodes_.empty()) return F::constant(false);
  std::vector<F::Node> out;
  out.reserve(nodes_.size());
  for (const Node& n : nodes_) {
    switch (n.op) {
      case Op::kLeaf: out.push_back({F::Op::kLeaf, 0, n.operand}); break;
      case Op::kUnion: out.push_back({F::Op::kUnion, n.arity, 0}); break;
      case Op::kIntersection: out.push_back({F::Op::kIntersection, n.arity, 0}); break;
      case Op::kDifference: out.push_back({F::Op::kDifference, n.arity, 0}); break;
    }
  }
  return F(std::move(out));
}

}  // namespace csgeval::compile

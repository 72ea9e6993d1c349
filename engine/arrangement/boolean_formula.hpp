// A read-once boolean formula over the operands' inside flags (an operand is inside where its
// winding number is not zero), in postfix order: what the culling folds. Substituting the
// constant flags of the operands whose surfaces do not enter a region and folding constants
// leaves exactly the operands the restricted function depends on: a read-once formula without
// constants depends on every variable it contains.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/arrangement/winding_vector.hpp"

namespace csgeval::arrangement {

class BooleanFormula {
 public:
  enum class Op : uint8_t {
    kLeaf,          // operand: inside
    kUnion,         // any child
    kIntersection,  // every child
    kDifference,    // the first child and none of the others
    kComplement,    // not the one child
    kFalse,         // constants: only as the whole formula
    kTrue,
  };
  struct Node {
    Op op = Op::kFalse;
    uint32_t arity = 0;    // children (the nodes before it, in postfix)
    uint32_t operand = 0;  // kLeaf
  };

  BooleanFormula() = default;  // false
  static BooleanFormula constant(bool value);
  // One operation over operands 0 .. n-1 (n >= 1).
  static BooleanFormula flat(Op op, uint32_t n);
  // Precondition: postfix, each operand at most once, operations of arity >= 1.
  explicit BooleanFormula(std::vector<Node> postfix);

  bool is_constant() const { return nodes_.size() == 1 && (nodes_[0].op == Op::kFalse || nodes_[0].op == Op::kTrue); }
  bool constant_value() const { return nodes_[0].op == Op::kTrue; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // The operands it depends on, in postfix order.
  std::vector<uint32_t> operands() const;

  // The formula with the operands for which `flag` is 0 or 1 replaced by that constant (-1:
  // still a variable), constants folded.
  template <class Flag>
  BooleanFormula fold(Flag flag) const {
    std::vector<int8_t> flags(nodes_.size(), -1);
    for (size_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].op == Op::kLeaf) flags[i] = int8_t(flag(nodes_[i].operand));
    return fold_flags(flags);
  }

  // Value for the winding numbers w (entries of the operands it depends on).
  bool evaluate(const WindingVector& w) const;

 private:
  BooleanFormula fold_flags(const std::vector<int8_t>& leaf_flags) const;
  std::vector<Node> nodes_{Node{}};
};

}  // namespace csgeval::arrangement

// The compiled model: one variadic boolean expression E(w_0 .. w_N-1) over the N operand meshes
// handed to the arrangement (docs/ARCHITECTURE.md, compile). It is evaluated once per cell of the
// arrangement, so it is stored flat: nodes in postfix order (operands before the operation),
// each knowing its parent, with its value and its operands' values precomputed for the cell
// outside everything. A cell inside k operands then costs O(k * depth) (only the ancestors of
// those k leaves are re-evaluated), not O(size of the expression).
#pragma once

#include <cstdint>
#include <span>
#include <vector>


namespace csgeval::compile {

enum class Op : uint8_t {
  // Operand i: true where the point is inside it (what inside means is the arrangement's:
  // engine/arrangement/inside.hpp; engine/extract evaluates a Program on winding numbers).
  kLeaf,
  kUnion,         // any operand
  kIntersection,  // every operand
  kDifference,    // the first operand and none of the others
};

class Program {
 public:
  static constexpr uint32_t kNone = UINT32_MAX;

  struct Node {
    Op op = Op::kLeaf;
    uint32_t parent = kNone;
    bool first_operand = false;   // the minuend when the parent is a difference
    uint32_t operand = kNone;     // kLeaf: the operand index
    uint32_t arity = 0;           // operations: number of operands
    // At the cell outside every operand: this node's value, and how many of its operands are
    // true there (a difference counts its subtrahends only, its minuend is first_true_outside).
    bool value_outside = false;
    bool first_true_outside = false;
    uint32_t true_outside = 0;
  };

  // The constant-false program (nothing is inside).
  Program() = default;

  // Postfix construction: a leaf, then an operation over nodes returned earlier (each used once),
  // the last node built is the root.
  uint32_t add_leaf(uint32_t operand);
  uint32_t add_operation(Op op, std::span<const uint32_t> operands);

  bool is_false() const { return nodes_.empty(); }
  uint32_t operand_count() const { return uint32_t(leaf_of_operand_.size()); }
  const std::vector<Node>& nodes() const { return nodes_; }

  // E, sparse: `inside` lists the operands the point is inside of (any order; operands the
  // program does not use are ignored), and only they and their ancestors are visited.
  bool evaluate(std::span<const uint32_t> inside) const;
  // E for a dense inside flag per operand (the reference evaluation: a stack machine over the
  // postfix nodes), for tests and checks.
  bool evaluate_dense(const std::vector<bool>& inside) const;

 private:
  std::vector<Node> nodes_;
  std::vector<uint32_t> leaf_of_operand_;
};

}  // namespace csgeval::compile

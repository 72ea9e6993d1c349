// The compiled model: one variadic boolean expression E(w_0 .. w_N-1) over the N operand meshes
// handed to the arrangement (DESIGN.md, compile). It is evaluated once per cell of the
// arrangement, so it is stored flat: nodes in postfix order (operands before the operation),
// each knowing its parent, with its value and its operands' values precomputed for the cell
// outside everything. A cell inside k operands then costs O(k * depth) (only the ancestors of
// those k leaves are re-evaluated), not O(size of the expression).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/arrangement/winding_vector.hpp"
#include "engine/extract/extract.hpp"

namespace csgeval::compile {

enum class Op : uint8_t {
  // Operand i: inside where its winding number is not 0. OpenSCAD's CGAL path builds a Nef
  // polyhedron from a closed mesh whatever its orientation (an inside-out polyhedron() is still a
  // solid there), so the nonzero rule, not w > 0; for outward-oriented meshes they agree.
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

  // E(w), sparse: only operands with w[i] != 0 are visited.
  bool evaluate(const arrangement::WindingVector& w) const;
  // E for a dense inside flag per operand (the reference evaluation: a stack machine over the
  // postfix nodes), for tests and checks.
  bool evaluate_dense(const std::vector<bool>& inside) const;

  // Binds evaluate() (the Program must outlive the function).
  extract::InsideFunction inside_function() const;
  // The same function as a formula the arrangement can fold (culling).
  arrangement::BooleanFormula formula() const;

 private:
  std::vector<Node> nodes_;
  std::vector<uint32_t> leaf_of_operand_;
};

}  // namespace csgeval::compile

// The boolean expression as the tree walk builds it (one node per OpenSCAD boolean), before it
// is flattened into a Program: constants folded (an empty or dropped leaf is the empty set),
// nested unions / intersections merged into one variadic operation, a difference whose minuend is
// a difference merged into it, and only the leaves that remain numbered as operands.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/compile/program.hpp"

namespace csgeval::compile {

struct Expression {
  enum class Kind : uint8_t { kEmpty, kLeaf, kUnion, kIntersection, kDifference };
  Kind kind = Kind::kEmpty;
  uint32_t leaf = 0;  // kLeaf: index into the compiled leaves
  std::vector<Expression> operands;

  static Expression empty() { return {}; }
  static Expression of_leaf(uint32_t leaf) { return {Kind::kLeaf, leaf, {}}; }
  static Expression operation(Kind kind, std::vector<Expression> operands) { return {kind, 0, std::move(operands)}; }
};

// The Program of `e` where the leaves with `absent[leaf]` set are the empty set; `operand_leaf`
// receives the leaf of each operand of the program, in operand order. With `same`, the first
// leaf that is the same solid as each leaf (same_solid.hpp): a leaf that repeats a sibling is
// dropped, as the operation's meaning allows (`same_dropped` counts them).
Program build_program(const Expression& e, const std::vector<bool>& absent, std::vector<uint32_t>& operand_leaf,
                      const std::vector<uint32_t>* same = nullptr, size_t* same_dropped = nullptr);

}  // namespace csgeval::compile

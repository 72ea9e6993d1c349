#include "engine/arrangement/program_formula.hpp"

#include <vector>

namespace csgeval::arrangement {

BooleanFormula formula_of(const compile::Program& program) {
  using F = BooleanFormula;
  if (program.is_false()) return F::constant(false);
  std::vector<F::Node> out;
  out.reserve(program.nodes().size());
  for (const compile::Program::Node& n : program.nodes()) {
    switch (n.op) {
      case compile::Op::kLeaf: out.push_back({F::Op::kLeaf, 0, n.operand}); break;
      case compile::Op::kUnion: out.push_back({F::Op::kUnion, n.arity, 0}); break;
      case compile::Op::kIntersection: out.push_back({F::Op::kIntersection, n.arity, 0}); break;
      case compile::Op::kDifference: out.push_back({F::Op::kDifference, n.arity, 0}); break;
    }
  }
  return F(std::move(out));
}

}  // namespace csgeval::arrangement

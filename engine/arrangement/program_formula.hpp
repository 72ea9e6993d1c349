// The compiled model's Program (engine/compile) as a BooleanFormula, the form culling folds.
#pragma once

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/compile/program.hpp"

namespace csgeval::arrangement {

// The same function of the operands' insides as `program` (constant false for the empty one).
BooleanFormula formula_of(const compile::Program& program);

}  // namespace csgeval::arrangement

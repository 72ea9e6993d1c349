#include "engine/round/self_union.hpp"

#include "engine/extract/boolean_functions.hpp"

namespace csgeval::round {

TriangleMesh self_union(TriangleMesh mesh, const EvaluateOptions& options, EvaluateStats* stats) {
  const TriangleMesh operands[1] = {std::move(mesh)};
  return evaluate_boolean(operands, extract::union_of(), options, stats);
}

}  // namespace csgeval::round

#include "engine/extract/boolean_functions.hpp"

namespace csgeval::extract {

bool evaluate(const compile::Program& program, const arrangement::WindingVector& w) {
  thread_local std::vector<uint32_t> inside;
  arrangement::operands_inside(w, inside);
  return program.evaluate(inside);
}

InsideFunction inside_function(const compile::Program& program) {
  return [&program](const arrangement::WindingVector& w) { return evaluate(program, w); };
}

}  // namespace csgeval::extract

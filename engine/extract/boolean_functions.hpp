// Common boolean functions of the winding-number vector, and the model's Program as one. An
// operand is inside where its winding number is not 0 (engine/arrangement/inside.hpp).
#pragma once

#include <cstdint>

#include "engine/arrangement/inside.hpp"
#include "engine/compile/program.hpp"
#include "engine/extract/extract.hpp"

namespace csgeval::extract {

using arrangement::inside_operand;

// Number of operands the point is inside of.
inline uint32_t inside_count(const arrangement::WindingVector& w) {
  uint32_t n = 0;
  for (const auto& [operand, value] : w.entries()) n += arrangement::inside(value);
  return n;
}

inline InsideFunction union_of() {
  return [](const arrangement::WindingVector& w) { return inside_count(w) > 0; };
}
inline InsideFunction intersection_of(uint32_t n) {
  return [n](const arrangement::WindingVector& w) { return inside_count(w) == n; };
}
// Operand 0 minus all others.
inline InsideFunction difference_of() {
  return [](const arrangement::WindingVector& w) { return inside_operand(w, 0) && inside_count(w) == 1; };
}
// Inside at least k of the operands.
inline InsideFunction at_least(uint32_t k) {
  return [k](const arrangement::WindingVector& w) { return inside_count(w) >= k; };
}

// The Program's value for a cell's winding numbers.
bool evaluate(const compile::Program& program, const arrangement::WindingVector& w);
// Binds evaluate() (the Program must outlive the function).
InsideFunction inside_function(const compile::Program& program);

}  // namespace csgeval::extract

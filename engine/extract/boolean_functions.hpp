// Common boolean functions of the winding-number vector (an operand is "inside" where its
// winding number is positive, Zhou 3.2).
#pragma once

#include <cstdint>

#include "engine/extract/extract.hpp"

namespace csgeval::extract {

inline bool inside_operand(const arrangement::WindingVector& w, uint32_t i) { return w[i] > 0; }

// Number of operands the point is inside of.
inline uint32_t inside_count(const arrangement::WindingVector& w) {
  uint32_t n = 0;
  for (const auto& [operand, value] : w.entries()) n += value > 0;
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
  return [](const arrangement::WindingVector& w) { return w[0] > 0 && inside_count(w) == 1; };
}
// Inside at least k of the operands.
inline InsideFunction at_least(uint32_t k) {
  return [k](const arrangement::WindingVector& w) { return inside_count(w) >= k; };
}

}  // namespace csgeval::extract

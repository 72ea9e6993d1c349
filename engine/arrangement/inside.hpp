// What "inside an operand" means, for every boolean function of the winding numbers (the model's
// Program, the named functions of engine/extract/boolean_functions.hpp, the self-union repair):
// a point is inside operand i where its winding number w_i is not 0 (the nonzero rule). OpenSCAD
// 2021.01's CGAL path builds a Nef polyhedron from a closed mesh whatever its orientation (an
// inside-out polyhedron() is still a solid there), so the nonzero rule, not w_i > 0; for
// outward-oriented meshes they agree (docs/ARCHITECTURE.md, "Inside").
#pragma once

#include <cstdint>
#include <vector>

#include "engine/arrangement/winding_vector.hpp"

namespace csgeval::arrangement {

constexpr bool inside(int32_t winding_number) { return winding_number != 0; }

inline bool inside_operand(const WindingVector& w, uint32_t operand) { return inside(w[operand]); }

// The operands w is inside of, ascending, in `out` (cleared first).
inline void operands_inside(const WindingVector& w, std::vector<uint32_t>& out) {
  out.clear();
  for (const auto& [operand, value] : w.entries())
    if (inside(value)) out.push_back(operand);
}

}  // namespace csgeval::arrangement

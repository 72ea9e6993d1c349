// Extraction (Zhou 3.2, Lévy 2.2.3): a face belongs to the result when the boolean function
// differs on its two sides; it is oriented with the inside behind it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/arrangement/arrangement.hpp"

namespace csgeval::extract {

// Inside(w) for a cell's winding-number vector w.
using InsideFunction = std::function<bool(const arrangement::WindingVector&)>;

// Triangles over arr.vertices, outward oriented; `faces` (when given) is set to the arrangement
// face of each (what it held is dropped).
std::vector<std::array<uint32_t, 3>> extract_boundary(const arrangement::Arrangement& arr, const InsideFunction& inside,
                                                      std::vector<uint32_t>* faces = nullptr);

}  // namespace csgeval::extract

#pragma once

#include <span>

#include "engine/mesh/vec.hpp"

namespace csgeval::geometry {

// True when all points lie exactly in one plane (or all on one line).
bool is_exactly_planar(std::span<const Vec3> poly);

}  // namespace csgeval::geometry

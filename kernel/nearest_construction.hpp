// The nearest doubles of a constructed point without rational arithmetic: its homogeneous
// coordinates as short floating-point expansions, a quotient estimate, and an exact sign test
// that the estimate lies within half a gap of the true value on either side. Rounding an
// arrangement needs this for every constructed vertex it writes; GMP's construction and
// division cost about twice as much.
#pragma once

#include <optional>

#include "kernel/vec.hpp"

namespace csgeval::kernel {

// The point where the line p q meets the plane of a, b, c, each coordinate rounded to
// nearest. nullopt when the quick path cannot tell (coordinates outside [2^-100, 2^100],
// long expansions, a coordinate at or near a tie, or parallel input): then round the exact
// point.
std::optional<Vec3> segment_plane_nearest(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c);

}  // namespace csgeval::kernel

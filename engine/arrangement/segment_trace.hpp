// Winding numbers by tracing (Jacobson et al. 2013; Trettner et al., EMBER, 4.4): along a
// segment from x to y, every crossing of an operand's triangle changes that operand's winding
// number by one, down when the segment leaves through the triangle's front (its normal side).
// Exact: a segment that meets an edge or a vertex of a triangle, or lies in a triangle's plane,
// or an end on a triangle it is not allowed on, is reported degenerate (the caller then picks
// other points), so no perturbation ever decides a winding number.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>

#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"
#include "kernel/exact_point.hpp"

namespace csgeval::arrangement {

enum class Trace { Counted, Degenerate };

// A segment end: double coordinates, or a constructed point (an interval box, and its exact
// coordinates, used only when the box cannot decide).
struct TracePoint {
  Vec3 input{};
  const kernel::IntervalPoint3* box = nullptr;  // null: `input` is the point
  const std::function<const kernel::ExactPoint3&()>* exact = nullptr;  // computed when asked
};

struct TraceOptions {
  // y may lie on triangles coplanar with this soup triangle (the face being classified): they
  // are not crossed, so the result is the winding number just off y on x's side of that plane.
  uint32_t end_plane = std::numeric_limits<uint32_t>::max();
};

// Adds w(y) - w(x) over the soup triangles `triangles` to `change`; every triangle the segment
// meets must be among them. x must not lie on any of them.
Trace trace_segment(const Soup& soup, std::span<const uint32_t> triangles, const TracePoint& x, const TracePoint& y,
                    WindingVector& change, const TraceOptions& options = {});

}  // namespace csgeval::arrangement

// Exact clipping for the culled co-refinement: segments of the arrangement (an intersection of
// two triangles, a triangle's edge, a triangle's cut by a box face) restricted to the closed
// boxes of the culling tree. A box face lies in a wall plane, an axis-aligned plane the soup
// holds as a triangle, so that a segment's crossing with it is an ordinary exact construction
// (an edge crossing a plane, or three planes meeting) with a recipe like any other point.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/lazy_point.hpp"
#include "engine/arrangement/point_key.hpp"
#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

// Axis-aligned planes appended to a soup as triangles (of no operand: never faces, only
// supports of constructions).
class WallPlanes {
 public:
  static constexpr uint32_t kWallOperand = UINT32_MAX;
  // The soup triangle of plane x_axis = c, appended on first use.
  uint32_t get(Soup& soup, int axis, double c);
  // The one registered (precondition: get was called for it).
  uint32_t at(int axis, double c) const { return planes_.at({axis, c}); }

 private:
  std::map<std::pair<int, double>, uint32_t> planes_;
};

// sign(p_k - c), exactly.
kernel::Sign compare_coordinate(const LazyPoint& p, int k, double c);
bool in_box(const LazyPoint& p, const Box3& box);

// A segment from `from` to `to` (distinct points), and how to construct its point on a wall.
struct ClipSegment {
  PointKey from, to;
  std::function<PointKey(uint32_t wall)> at_wall;
};

struct Clipped {
  enum class Kind { Empty, Point, Segment } kind = Kind::Empty;
  PointKey from, to;  // ordered like the segment
  kernel::Interval t_from, t_to;  // their parameters along the segment (0 at its start, 1 at its end)
  bool in_face = false;  // the segment lies in a face plane of the box
};

// The part of the segment inside the closed box. `a` and `b` are the segment's end points.
Clipped clip_to_box(const Soup& soup, const WallPlanes& walls, const ClipSegment& s, const LazyPoint& a,
                    const LazyPoint& b, const Box3& box);

}  // namespace csgeval::arrangement

#include "engine/arrangement/cull_clip.hpp"

#include <vector>

#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

uint32_t WallPlanes::get(Soup& soup, int axis, double c) {
  auto [it, fresh] = planes_.try_emplace({axis, c}, uint32_t(soup.triangles.size()));
  if (!fresh) return it->second;
  // Three points of the plane, off each other's lines: c on `axis`, 0 or 1 on the others.
  const uint32_t base = uint32_t(soup.vertices.size());
  for (int i = 0; i < 3; ++i) {
    Vec3 p{0, 0, 0};
    p[axis] = c;
    if (i > 0) p[(axis + i) % 3] = 1;
    soup.vertices.push_back(p);
  }
  soup.triangles.push_back({{base, base + 1, base + 2}, kWallOperand, 0});
  return it->second;
}

Sign compare_coordinate(const LazyPoint& p, int k, double c) {
  const kernel::Interval& x = p.box().c[k];
  if (x.hi < c) return Sign::Negative;
  if (x.lo > c) return Sign::Positive;
  if (x.lo == c && x.hi == c) return Sign::Zero;
  Vec3 q{0, 0, 0};
  q[k] = c;
  return kernel::compare_coordinate(p.exact(), kernel::exact_point(q), k);
}

bool in_box(const LazyPoint& p, const Box3& box) {
  for (int k = 0; k < 3; ++k)
    if (compare_coordinate(p, k, box.lo[k]) == Sign::Negative || compare_coordinate(p, k, box.hi[k]) == Sign::Positive)
      return false;
  return true;
}

namespace {

// A candidate end of the clipped segment: an end point, or its crossing with a face plane,
// with its parameter along the segment in interval arithmetic; the point itself is made only
// when parameters cannot order it.
struct Crossing {
  PointKey key;
  kernel::Interval t;             // parameter: 0 at a, 1 at b
  const LazyPoint* end = nullptr;  // an end point
  mutable std::optional<LazyPoint> point;
  const LazyPoint& at(const Soup& soup) const {
    if (end) return *end;
    if (!point) point.emplace(key, soup);
    return *point;
  }
};

}  // namespace

Clipped clip_to_box(const Soup& soup, const WallPlanes& walls, const ClipSegment& s, const LazyPoint& a,
                    const LazyPoint& b, const Box3& box) {
  Clipped out;
  // Along the segment from a to b, lexicographic order runs one way.
  std::optional<bool> forward;
  auto is_forward = [&] {
    if (!forward) forward = lexicographic_compare(a, b) == Sign::Negative;
    return *forward;
  };
  // x strictly before y along the segment: by parameters when they are apart, else exactly.
  auto before = [&](const Crossing& x, const Crossing& y) {
    if (x.t.hi < y.t.lo) return true;
    if (y.t.hi < x.t.lo) return false;
    if (x.key == y.key) return false;
    const Sign c = lexicographic_compare(x.at(soup), y.at(soup));
    return is_forward() ? c == Sign::Negative : c == Sign::Positive;
  };
  Crossing start{s.from, kernel::Interval(0.0), &a, {}}, end{s.to, kernel::Interval(1.0), &b, {}};
  for (int k = 0; k < 3; ++k) {
    const kernel::Interval ak = a.box().c[k], dk = b.box().c[k] - a.box().c[k];
    for (int side = 0; side < 2; ++side) {
      const double c = side == 0 ? box.lo[k] : box.hi[k];
      const Sign sa = compare_coordinate(a, k, c), sb = compare_coordinate(b, k, c);
      const Sign outside = side == 0 ? Sign::Negative : Sign::Positive;
      if (sa == outside && sb == outside) return out;  // beyond this face: empty
      if (sa == Sign::Zero && sb == Sign::Zero) out.in_face = true;
      if (sa != outside && sb != outside) continue;
      // Crosses this face's plane: entering when a is outside (at b when b lies on it), else
      // leaving (at a when a lies on it).
      Crossing x;
      if (sa == outside && sb == Sign::Zero) x = {s.to, kernel::Interval(1.0), &b, {}};
      else if (sb == outside && sa == Sign::Zero) x = {s.from, kernel::Interval(0.0), &a, {}};
      else x = {s.at_wall(walls.at(k, c)), (kernel::Interval(c) - ak) / dk, nullptr, {}};
      if (sa == outside) {
        if (before(start, x)) start = std::move(x);
      } else if (before(x, end)) {
        end = std::move(x);
      }
    }
  }
  if (before(end, start)) return out;
  const bool same = start.key == end.key ||
                    (!(start.t.hi < end.t.lo) && lexicographic_compare(start.at(soup), end.at(soup)) == Sign::Zero);
  out.kind = same ? Clipped::Kind::Point : Clipped::Kind::Segment;
  out.from = start.key;
  out.to = same ? start.key : end.key;
  out.t_from = start.t;
  out.t_to = end.t;
  return out;
}

}  // namespace csgeval::arrangement

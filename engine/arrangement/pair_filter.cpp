#include "engine/arrangement/pair_filter.hpp"

#include <optional>

#include "kernel/plane_side.hpp"

namespace csgeval::arrangement {

namespace {

using kernel::Sign;

// The corners of triangle `of` not shared with `plane_of` lie strictly on one side of the plane
// of `plane_of`, certified by the filter (false when it cannot tell, or no corner is left).
bool corners_strictly_one_side(const Soup& soup, const SoupTriangle& plane_of, const SoupTriangle& of) {
  const kernel::PlaneSide plane(soup.point(plane_of.v[0]), soup.point(plane_of.v[1]), soup.point(plane_of.v[2]));
  Sign side = Sign::Zero;
  for (uint32_t v : of.v) {
    if (v == plane_of.v[0] || v == plane_of.v[1] || v == plane_of.v[2]) continue;
    double estimate;
    const std::optional<Sign> s = plane.filtered(soup.point(v), estimate);
    if (!s || *s == Sign::Zero || (side != Sign::Zero && *s != side)) return false;
    side = *s;
  }
  return side != Sign::Zero;
}

}  // namespace

bool certainly_apart(const Soup& soup, uint32_t t, uint32_t u) {
  const SoupTriangle &a = soup.triangles[t], &b = soup.triangles[u];
  return corners_strictly_one_side(soup, a, b) || corners_strictly_one_side(soup, b, a);
}

}  // namespace csgeval::arrangement

#include "engine/arrangement/pair_filter.hpp"

#include <optional>

#include "kernel/plane_side.hpp"

namespace csgeval::arrangement {

namespace {

using kernel::Sign;

// The corners of (p, ip) not shared with (plane, iplane) lie strictly on one side of plane's
// plane, certified by the filter (false when it cannot tell, or no corner is left).
bool corners_strictly_one_side(const Vec3 (&plane)[3], const uint32_t (&iplane)[3], const Vec3 (&p)[3],
                               const uint32_t (&ip)[3]) {
  const kernel::PlaneSide side_of(plane[0], plane[1], plane[2]);
  Sign side = Sign::Zero;
  for (int k = 0; k < 3; ++k) {
    if (ip[k] == iplane[0] || ip[k] == iplane[1] || ip[k] == iplane[2]) continue;
    double estimate;
    const std::optional<Sign> s = side_of.filtered(p[k], estimate);
    if (!s || *s == Sign::Zero || (side != Sign::Zero && *s != side)) return false;
    side = *s;
  }
  return side != Sign::Zero;
}

}  // namespace

bool certainly_apart(const Vec3 (&a)[3], const uint32_t (&ia)[3], const Vec3 (&b)[3], const uint32_t (&ib)[3]) {
  return corners_strictly_one_side(a, ia, b, ib) || corners_strictly_one_side(b, ib, a, ia);
}

bool certainly_apart(const Soup& soup, uint32_t t, uint32_t u) {
  const SoupTriangle &s = soup.triangles[t], &r = soup.triangles[u];
  const uint32_t is[3] = {s.v[0], s.v[1], s.v[2]}, ir[3] = {r.v[0], r.v[1], r.v[2]};
  const Vec3 a[3] = {soup.point(is[0]), soup.point(is[1]), soup.point(is[2])};
  const Vec3 b[3] = {soup.point(ir[0]), soup.point(ir[1]), soup.point(ir[2])};
  return certainly_apart(a, is, b, ir);
}

}  // namespace csgeval::arrangement

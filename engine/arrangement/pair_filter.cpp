#include "engine/arrangement/pair_filter.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <optional>

#include "engine/mesh/block_scan.hpp"

#include "kernel/plane_side.hpp"
#include "kernel/predicates.hpp"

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

// Two triangles sharing exactly one edge (two corner ids) meet only in it unless they are
// coplanar and fold over it: exact, for the pairs the filter left (neighbours in one plane, as
// the fans of a cylinder's cap, are most of what remains of a mesh's own pairs).
bool only_the_shared_edge(const Vec3 (&a)[3], const uint32_t (&ia)[3], const Vec3 (&b)[3], const uint32_t (&ib)[3]) {
  int shared = 0, a_own = -1, b_own = -1;
  for (int i = 0; i < 3; ++i) {
    bool found = false;
    for (int j = 0; j < 3; ++j) found |= ia[i] == ib[j];
    if (found) ++shared;
    else a_own = i;
  }
  if (shared != 2) return false;
  for (int j = 0; j < 3; ++j)
    if (ib[j] != ia[0] && ib[j] != ia[1] && ib[j] != ia[2]) b_own = j;
  const Vec3 e0 = a[(a_own + 1) % 3], e1 = a[(a_own + 2) % 3], p = a[a_own], q = b[b_own];
  if (kernel::orient3d(e0, e1, p, q) != Sign::Zero) return true;
  // Coplanar: apart when p and q lie strictly on opposite sides of the edge, seen along an axis
  // the plane is not parallel to.
  for (int axis = 0; axis < 3; ++axis) {
    const Sign sp = kernel::orient2d(e0, e1, p, axis);
    if (sp == Sign::Zero) continue;
    return kernel::orient2d(e0, e1, q, axis) == -sp;
  }
  return false;
}

}  // namespace

bool certainly_apart(const Vec3 (&a)[3], const uint32_t (&ia)[3], const Vec3 (&b)[3], const uint32_t (&ib)[3]) {
  return corners_strictly_one_side(a, ia, b, ib) || corners_strictly_one_side(b, ib, a, ia) ||
         only_the_shared_edge(a, ia, b, ib);
}

bool certainly_apart(const Soup& soup, uint32_t t, uint32_t u) {
  const SoupTriangle &s = soup.triangles[t], &r = soup.triangles[u];
  const uint32_t is[3] = {s.v[0], s.v[1], s.v[2]}, ir[3] = {r.v[0], r.v[1], r.v[2]};
  const Vec3 a[3] = {soup.point(is[0]), soup.point(is[1]), soup.point(is[2])};
  const Vec3 b[3] = {soup.point(ir[0]), soup.point(ir[1]), soup.point(ir[2])};
  return certainly_apart(a, is, b, ir);
}

std::vector<std::pair<uint32_t, uint32_t>> sieve_pairs(const Soup& soup, std::vector<std::pair<uint32_t, uint32_t>> pairs) {
  if (pairs.size() < kScanBlock) {
    std::erase_if(pairs, [&](const std::pair<uint32_t, uint32_t>& p) { return certainly_apart(soup, p.first, p.second); });
    return pairs;
  }
  std::vector<char> kept(pairs.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pairs.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) kept[i] = !certainly_apart(soup, pairs[i].first, pairs[i].second);
  });
  return pack_flagged(kept, [&](size_t i) { return pairs[i]; });
}

}  // namespace csgeval::arrangement
